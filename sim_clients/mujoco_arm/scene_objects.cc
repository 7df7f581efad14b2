#include "sim_clients/mujoco_arm/scene_objects.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace anyact::sim::arm {
namespace {

constexpr double kPi = 3.14159265358979323846;

std::string Box(double x, double y, double z, double hx, double hy, double hz,
                const std::string& rgba, const std::string& extra = "") {
  // `extra` may set its own rgba (a hidden collision box).
  const std::string colour =
      extra.find("rgba") == std::string::npos ? fmt::format(R"(rgba="{}")", rgba) : "";
  return fmt::format(R"(<geom type="box" pos="{} {} {}" size="{} {} {}" {} {}/>)", x, y, z, hx, hy,
                     hz, colour, extra);
}

// Round things collide as boxes: MuJoCo 2.2's convex collider gives one contact point between
// two cylinders (or a cylinder and a box), and a bowl on a plate rocks; box pairs get a face of
// contacts. The cylinder is drawn; the box, about as wide, is what touches.
constexpr char kHidden[] = R"(rgba="0 0 0 0")";
std::string Visual(const std::string& shape, const std::string& rgba) {
  return fmt::format(R"(<geom {} rgba="{}" contype="0" conaffinity="0" group="1"/>)", shape, rgba);
}
std::string RoundSolid(double r, double hz, double z, const std::string& rgba, int density) {
  return Visual(fmt::format(R"(type="cylinder" pos="0 0 {}" size="{} {}")", z, r, hz), rgba) +
         Box(0, 0, z, 0.75 * r, 0.75 * r, hz, rgba,
             fmt::format(R"(rgba="0 0 0 0" density="{}")", density));
}

std::string Site(const std::string& name, double x, double y, double z, double hx, double hy,
                 double hz) {
  return fmt::format(
      R"(<site name="{}" type="box" pos="{} {} {}" size="{} {} {}" rgba="0 1 0 0"/>)", name, x, y,
      z, hx, hy, hz);
}

// A bowl: a flat base and ten wall segments around it; origin at the bottom centre.
std::string BowlGeoms(const SceneObject& o) {
  const double r = o.half[0], h = o.half[2], t = 0.004;
  std::string g =
      Visual(fmt::format(R"(type="cylinder" pos="0 0 {}" size="{} {}")", t / 2, r - t, t / 2),
             o.rgba) +
      Box(0, 0, t / 2, 0.75 * (r - t), 0.75 * (r - t), t / 2, o.rgba, kHidden);
  const double seg = kPi * r / 10 * 1.1;  // half-width of a segment, overlapping its neighbours
  for (int k = 0; k < 10; ++k) {
    const double a = 2 * kPi * k / 10;
    g += fmt::format(
        R"(<geom type="box" pos="{} {} {}" euler="0 0 {}" size="{} {} {}" rgba="{}"/>)",
        (r - t / 2) * std::cos(a), (r - t / 2) * std::sin(a), h / 2 + 0.002, a, t / 2, seg,
        h / 2 - 0.002, o.rgba);  // the walls stand on the base, clear of the support
  }
  return g;
}

// An open box (basket, caddy compartment): floor and four walls; origin at the bottom centre.
std::string TrayGeoms(double hx, double hy, double h, const std::string& rgba) {
  const double t = 0.006;
  return Box(0, 0, t / 2, hx, hy, t / 2, rgba) + Box(hx - t / 2, 0, h / 2, t / 2, hy, h / 2, rgba) +
         Box(-hx + t / 2, 0, h / 2, t / 2, hy, h / 2, rgba) +
         Box(0, hy - t / 2, h / 2, hx, t / 2, h / 2, rgba) +
         Box(0, -hy + t / 2, h / 2, hx, t / 2, h / 2, rgba);
}

// The frame and its drawers do not touch each other (see scene_xml.cc for the bits): the slide
// joints alone carry the drawers. Both touch objects and the robot.
constexpr char kFrame[] = R"(contype="4" conaffinity="3")";
constexpr char kDrawer[] = R"(contype="8" conaffinity="3")";

std::string Cabinet(const SceneObject& o) {
  const double d = kCabinetHalfDepth, w = kCabinetHalfWidth, top = 3 * kDrawerPitch + 0.01;
  const std::string wood = o.rgba;
  std::string g = Box(d - 0.005, 0, top / 2, 0.005, w, top / 2, wood, kFrame) +
                  Box(0, w - 0.005, top / 2, d, 0.005, top / 2, wood, kFrame) +
                  Box(0, -w + 0.005, top / 2, d, 0.005, top / 2, wood, kFrame) +
                  Box(0, 0, top - 0.005, d, w, 0.005, wood, kFrame);
  g += Site(o.name + "_top_side", 0, 0, top - 0.01, d - 0.01, w - 0.01, 0.01);
  const char* names[3] = {"bottom", "middle", "top"};
  for (int i = 0; i < 3; ++i) {
    const std::string n = o.name + "_" + names[i];
    const double tl = d - 0.012;  // tray half-length
    const double tw = w - 0.012;  // tray half-width
    g += fmt::format(
        R"(<body name="{0}" pos="0 0 {1}">\n  <joint name="{0}_slide" type="slide" axis="1 0 0" range="-0.22 0.008" damping="8"/>)",
        n, i * kDrawerPitch + 0.004);
    g += Box(0, 0, 0.003, tl, tw, 0.003, wood, kDrawer) +
         Box(0, tw - 0.003, 0.028, tl, 0.003, 0.025, wood, kDrawer) +
         Box(0, -tw + 0.003, 0.028, tl, 0.003, 0.025, wood, kDrawer) +
         Box(tl - 0.003, 0, 0.028, 0.003, tw, 0.025, wood, kDrawer) +
         Box(-d + 0.006, 0, 0.042, 0.006, w - 0.004, 0.04, "0.55 0.38 0.22 1", kDrawer);
    // The handle: a bar along y held off the front, so that a finger can hook behind it.
    g += fmt::format(
        R"(<geom type="capsule" fromto="{0} -0.085 {2} {0} 0.085 {2}" size="0.006" rgba="0.7 0.7 0.72 1" {1}/>)",
        -d - kHandleStandoff, kDrawer, kHandleHeight);
    for (double y : {-0.08, 0.08}) {  // outside the palm's 12 cm
      g += Box(-d - kHandleStandoff / 2, y, kHandleHeight, kHandleStandoff / 2, 0.005, 0.005,
               "0.7 0.7 0.72 1", kDrawer);
    }
    g += Site(n + "_region", 0, 0, 0.03, tl - 0.01, tw - 0.01, 0.025);
    g += "</body>\n";
  }
  return g;
}

std::string Stove(const SceneObject& o) {
  // The burner glows when the knob is on (offscreen_renderer.cc finds it by its name).
  std::string g = Box(0, 0, 0.015, 0.1, 0.12, 0.015, "0.15 0.15 0.15 1") +
                  Box(0.01, 0, 0.032, 0.06, 0.06, 0.002, "0.6 0.1 0.1 1",
                      fmt::format(R"(name="{}_burner")", o.name));
  g += Site(o.name + "_cook_region", 0.01, 0, 0.034 - 0.01, 0.07, 0.07, 0.01);
  // The knob at the front edge; its lever points at the robot and turns on towards -y.
  g += fmt::format(
      R"(<body name="{0}_knob_body" pos="-0.085 0.08 0.03">
  <joint name="{0}_knob" type="hinge" axis="0 0 1" range="-0.3 2.1" damping="0.02" frictionloss="0.01"/>
  <geom type="cylinder" pos="0 0 0.008" size="0.014 0.008" rgba="0.8 0.8 0.8 1"/>
  {1}
</body>)",
      o.name,
      Box(-kStoveKnobRadius / 2, 0, 0.012, kStoveKnobRadius / 2, 0.005, 0.008, "0.9 0.9 0.9 1"));
  return g;
}

}  // namespace

bool IsMovable(ObjectKind kind) {
  switch (kind) {
    case ObjectKind::kCabinet:
    case ObjectKind::kStove:
    case ObjectKind::kRack:
    case ObjectKind::kCaddy:
      return false;
    default:
      return true;
  }
}

std::string ObjectXml(const SceneObject& o) {
  const auto& h = o.half;
  std::string geoms;
  switch (o.kind) {
    case ObjectKind::kBox:
      geoms = Box(0, 0, 0, h[0], h[1], h[2], o.rgba, R"(density="400")");
      break;
    case ObjectKind::kCylinder:
      geoms = RoundSolid(h[0], h[2], 0, o.rgba, 400);
      break;
    case ObjectKind::kBowl:
      geoms = BowlGeoms(o);
      break;
    case ObjectKind::kPlate:
      geoms = RoundSolid(h[0], h[2], 0, o.rgba, 800);
      break;
    case ObjectKind::kMug:
      geoms = RoundSolid(h[0], h[2], 0, o.rgba, 400) +
              Box(h[0] + 0.008, 0, 0, 0.008, 0.005, h[2] * 0.6, o.rgba);
      break;
    case ObjectKind::kBasket:
      geoms = TrayGeoms(h[0], h[1], 2 * h[2], o.rgba) + Site(o.name + "_contain_region", 0, 0,
                                                             h[2] + 0.003, h[0] - 0.008,
                                                             h[1] - 0.008, h[2] - 0.003);
      break;
    case ObjectKind::kCabinet:
      geoms = Cabinet(o);
      break;
    case ObjectKind::kStove:
      geoms = Stove(o);
      break;
    case ObjectKind::kRack:
      geoms = Box(0, 0, h[2], h[0], h[1], h[2], o.rgba) +
              Site(o.name + "_top_region", 0, 0, 2 * h[2] - 0.01, h[0] - 0.01, h[1] - 0.01, 0.01);
      break;
    case ObjectKind::kCaddy:
      // Two compartments along x: front (towards the robot, -x) and back.
      geoms = TrayGeoms(h[0], h[1], 2 * h[2], o.rgba) + Box(0, 0, h[2], 0.003, h[1], h[2], o.rgba) +
              Site(o.name + "_front_contain_region", -h[0] / 2, 0, h[2] + 0.003, h[0] / 2 - 0.008,
                   h[1] - 0.008, h[2] - 0.003) +
              Site(o.name + "_back_contain_region", h[0] / 2, 0, h[2] + 0.003, h[0] / 2 - 0.008,
                   h[1] - 0.008, h[2] - 0.003);
      break;
  }
  if (IsMovable(o.kind)) {
    // Parked off the table until an initial state places it (pos is its parking spot).
    return fmt::format(
        "<body name=\"{0}\" pos=\"{2} {3} {4}\"><freejoint name=\"{0}\"/>{1}</body>\n", o.name,
        geoms, o.pos[0], o.pos[1], o.pos[2]);
  }
  return fmt::format("<body name=\"{}\" pos=\"{} {} {}\" euler=\"0 0 {}\">{}</body>\n", o.name,
                     o.pos[0], o.pos[1], o.pos[2], o.yaw, geoms);
}

double ObjectHeight(const SceneObject& o) {
  switch (o.kind) {
    case ObjectKind::kBowl:
      return o.half[2];
    default:
      return 2 * o.half[2];
  }
}

double OriginAboveBottom(const SceneObject& o) {
  switch (o.kind) {
    case ObjectKind::kBox:
    case ObjectKind::kCylinder:
    case ObjectKind::kPlate:
    case ObjectKind::kMug:
      return o.half[2];
    default:
      return 0;
  }
}

double GraspWidth(const SceneObject& o) {
  if (o.kind == ObjectKind::kBox) return 2 * std::min(o.half[0], o.half[1]);
  return 2 * 0.75 * o.half[0];
}

double GraspYaw(const SceneObject& o) {
  // The gripper closes along its y axis, which points at yaw - pi/2: across the narrow side
  // (round things: across the faces of their collision box).
  if (o.kind == ObjectKind::kBox && o.half[0] <= o.half[1]) return kPi / 2;
  return 0;
}

double FootprintRadius(const SceneObject& o) {
  switch (o.kind) {
    case ObjectKind::kBox:
    case ObjectKind::kBasket:
    case ObjectKind::kCaddy:
      return std::hypot(o.half[0], o.half[1]);
    case ObjectKind::kMug:
      return o.half[0] + 0.016;
    default:
      return o.half[0];
  }
}

std::array<double, 2> FixtureHalfExtent(const SceneObject& o) {
  switch (o.kind) {
    case ObjectKind::kCabinet:
      return {kCabinetHalfDepth, kCabinetHalfWidth};
    case ObjectKind::kStove:
      return {0.1, 0.12};
    default:
      return {o.half[0], o.half[1]};
  }
}

}  // namespace anyact::sim::arm
