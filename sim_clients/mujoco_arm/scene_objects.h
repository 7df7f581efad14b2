#pragma once
// The suites' objects, built from MuJoCo primitives: movable objects on free joints (bowls,
// plates, boxes, cans, bottles, mugs, a basket) and fixtures welded to the table (a cabinet with
// three sliding drawers, a stove with a knob, a wine rack, a desk caddy). Each fixture carries
// LIBERO's named regions as sites whose size is the half-extent of their box.

#include <array>
#include <string>

namespace anyact::sim::arm {

enum class ObjectKind {
  kBox,       // half = half-extents
  kCylinder,  // half = radius, radius, half-height
  kBowl,      // half = outer radius, -, height; origin at the bottom centre
  kPlate,     // half = radius, -, half-thickness
  kMug,       // a cylinder with a handle on its +x side
  kBasket,    // half = outer half-extents; region <name>_contain_region
  kCabinet,   // drawers <name>_{top,middle,bottom}; regions <name>_{top,middle,bottom}_region,
              // <name>_top_side; joints <name>_{top,middle,bottom}_slide (open < -0.14)
  kStove,     // region <name>_cook_region, knob joint <name>_knob (on >= 0.5)
  kRack,      // region <name>_top_region
  kCaddy,     // regions <name>_front_contain_region, <name>_back_contain_region
};

struct SceneObject {
  std::string name;
  ObjectKind kind = ObjectKind::kBox;
  std::array<double, 3> half{0.02, 0.02, 0.02};
  std::string rgba = "0.8 0.2 0.2 1";
  std::array<double, 3> pos{};  // fixtures; movable objects: a parking spot off the table, as
                                // their initial state places them
  double yaw = 0;               // fixtures only
};

bool IsMovable(ObjectKind kind);
// The MJCF body of the object (movable ones at the origin, with a free joint named <name>).
std::string ObjectXml(const SceneObject& o);
// Height of the object's top above its bottom, and of its origin above its bottom.
double ObjectHeight(const SceneObject& o);
double OriginAboveBottom(const SceneObject& o);
// Width across the gripper's closing axis when grasped at the object's yaw + GraspYaw (round
// things: their collision box, 0.75 of the drawn radius).
double GraspWidth(const SceneObject& o);
double GraspYaw(const SceneObject& o);  // relative to the object's yaw
// Footprint radius, for keeping sampled placements apart.
double FootprintRadius(const SceneObject& o);
// A fixture's footprint on the table: half-extents in x and y about its position (yaw 0).
std::array<double, 2> FixtureHalfExtent(const SceneObject& o);

// Cabinet geometry (its local frame: front face towards -x).
inline constexpr double kCabinetHalfDepth = 0.11;
inline constexpr double kCabinetHalfWidth = 0.13;
inline constexpr double kDrawerPitch = 0.09;     // vertical spacing of the drawers
inline constexpr double kHandleStandoff = 0.10;  // handle bar ahead of the drawer: room for a wrist
inline constexpr double kHandleHeight = 0.045;   // handle bar above the drawer's origin
inline constexpr double kDrawerOpen = -0.17;     // how far the expert opens a drawer, metres
inline constexpr double kStoveKnobRadius = 0.06;  // lever tip from the knob axis

}  // namespace anyact::sim::arm
