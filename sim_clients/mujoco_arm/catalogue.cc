#include "sim_clients/mujoco_arm/catalogue.h"

#include <map>

#include "core/error.h"

namespace anyact::sim::arm::catalogue {
namespace {

TaskObject Make(const std::string& name, ObjectKind kind, std::array<double, 3> half,
                const std::string& rgba, Placement p) {
  TaskObject t;
  t.object.name = name;
  t.object.kind = kind;
  t.object.half = half;
  t.object.rgba = rgba;
  t.placement = p;
  return t;
}

TaskObject Fixture(const std::string& name, ObjectKind kind, std::array<double, 3> half,
                   const std::string& rgba, double x, double y) {
  TaskObject t = Make(name, kind, half, rgba, {});
  t.object.pos = {x, y, 0};
  return t;
}

}  // namespace

TaskObject Bowl(const std::string& name, Placement p) {
  return Make(name, ObjectKind::kBowl, {0.035, 0.035, 0.04}, "0.08 0.08 0.08 1", p);
}
TaskObject Plate(const std::string& name, Placement p) {
  return Make(name, ObjectKind::kPlate, {0.06, 0.06, 0.006}, "0.95 0.95 0.95 1", p);
}
TaskObject Ramekin(Placement p) {
  return Make("glazed_rim_porcelain_ramekin_1", ObjectKind::kCylinder, {0.036, 0.036, 0.02},
              "0.85 0.75 0.6 1", p);
}
TaskObject CookieBox(Placement p) {
  return Make("cookies_1", ObjectKind::kBox, {0.045, 0.06, 0.015}, "0.85 0.55 0.15 1", p);
}
TaskObject WineBottle(Placement p) {
  return Make("wine_bottle_1", ObjectKind::kCylinder, {0.025, 0.025, 0.07}, "0.2 0.35 0.2 1", p);
}
TaskObject Mug(const std::string& name, const std::string& rgba, Placement p) {
  return Make(name, ObjectKind::kMug, {0.03, 0.03, 0.035}, rgba, p);
}
TaskObject MokaPot(const std::string& name, Placement p) {
  return Make(name, ObjectKind::kMug, {0.032, 0.032, 0.045}, "0.5 0.5 0.55 1", p);
}
TaskObject Book(Placement p) {
  return Make("black_book_1", ObjectKind::kBox, {0.025, 0.045, 0.012}, "0.1 0.1 0.12 1", p);
}
TaskObject Basket(Placement p) {
  return Make("basket_1", ObjectKind::kBasket, {0.09, 0.11, 0.04}, "0.75 0.6 0.35 1", p);
}

TaskObject Grocery(const std::string& kind, Placement p) {
  struct Look {
    ObjectKind kind;
    std::array<double, 3> half;
    const char* rgba;
  };
  static const std::map<std::string, Look> looks = {
      {"alphabet_soup", {ObjectKind::kCylinder, {0.028, 0.028, 0.04}, "0.85 0.2 0.15 1"}},
      {"cream_cheese", {ObjectKind::kBox, {0.025, 0.035, 0.018}, "0.75 0.85 0.95 1"}},
      {"salad_dressing", {ObjectKind::kCylinder, {0.022, 0.022, 0.065}, "0.95 0.9 0.6 1"}},
      {"bbq_sauce", {ObjectKind::kCylinder, {0.022, 0.022, 0.06}, "0.35 0.15 0.08 1"}},
      {"ketchup", {ObjectKind::kBox, {0.02, 0.03, 0.065}, "0.8 0.05 0.05 1"}},
      // A squat pale can: the alphabet soup's red can would look the same to the camera.
      {"tomato_sauce", {ObjectKind::kCylinder, {0.033, 0.033, 0.026}, "0.95 0.78 0.7 1"}},
      {"butter", {ObjectKind::kBox, {0.022, 0.04, 0.016}, "0.95 0.85 0.3 1"}},
      {"milk", {ObjectKind::kBox, {0.03, 0.03, 0.07}, "0.95 0.95 0.98 1"}},
      {"chocolate_pudding", {ObjectKind::kBox, {0.025, 0.03, 0.02}, "0.45 0.25 0.1 1"}},
      {"orange_juice", {ObjectKind::kBox, {0.03, 0.03, 0.07}, "0.98 0.6 0.1 1"}},
  };
  const auto it = looks.find(kind);
  if (it == looks.end()) throw core::ConfigError("catalogue", "grocery", kind, "unknown object");
  return Make(kind + "_1", it->second.kind, it->second.half, it->second.rgba, p);
}

TaskObject Cabinet(double x, double y) {
  return Fixture("wooden_cabinet_1", ObjectKind::kCabinet, {}, "0.62 0.45 0.28 1", x, y);
}
TaskObject Stove(double x, double y) {
  return Fixture("flat_stove_1", ObjectKind::kStove, {}, "", x, y);
}
TaskObject Rack(double x, double y) {
  return Fixture("wine_rack_1", ObjectKind::kRack, {0.045, 0.06, 0.04}, "0.5 0.32 0.18 1", x, y);
}
TaskObject Caddy(double x, double y) {
  return Fixture("desk_caddy_1", ObjectKind::kCaddy, {0.1, 0.1, 0.03}, "0.55 0.55 0.6 1", x, y);
}

Placement At(double x, double y, double jitter, double yaw0, double yaw1) {
  Placement p;
  p.x0 = x - jitter, p.x1 = x + jitter, p.y0 = y - jitter, p.y1 = y + jitter;
  p.yaw0 = yaw0, p.yaw1 = yaw1;
  return p;
}

Placement OnObject(const std::string& object, double jitter) {
  Placement p = At(0, 0, jitter);
  p.kind = Placement::kOnObject;
  p.ref = object;
  return p;
}

Placement InRegion(const std::string& site, double jitter) {
  Placement p = At(0, 0, jitter);
  p.kind = Placement::kInRegion;
  p.ref = site;
  return p;
}

}  // namespace anyact::sim::arm::catalogue
