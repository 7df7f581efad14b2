#pragma once
// The objects the suites share, in LIBERO's names and our primitives, and placement helpers.

#include <string>

#include "sim_clients/mujoco_arm/task.h"

namespace anyact::sim::arm::catalogue {

// Movable objects, placed on the table around (x, y) within +-jitter and a yaw range.
TaskObject Bowl(const std::string& name, Placement p);  // LIBERO's akita black bowl
TaskObject Plate(const std::string& name, Placement p);
TaskObject Ramekin(Placement p);
TaskObject CookieBox(Placement p);
TaskObject WineBottle(Placement p);
TaskObject Mug(const std::string& name, const std::string& rgba, Placement p);
TaskObject MokaPot(const std::string& name, Placement p);
TaskObject Book(Placement p);
TaskObject Basket(Placement p);
// LIBERO-Object's groceries by name: alphabet_soup, cream_cheese, salad_dressing, bbq_sauce,
// ketchup, tomato_sauce, butter, milk, chocolate_pudding, orange_juice.
TaskObject Grocery(const std::string& kind, Placement p);

// Fixtures at fixed poses.
TaskObject Cabinet(double x, double y);  // wooden_cabinet_1
TaskObject Stove(double x, double y);    // flat_stove_1
TaskObject Rack(double x, double y);     // wine_rack_1
TaskObject Caddy(double x, double y);    // desk_caddy_1

Placement At(double x, double y, double jitter = 0.01, double yaw0 = -0.3, double yaw1 = 0.3);
Placement OnObject(const std::string& object, double jitter = 0.005);
Placement InRegion(const std::string& site, double jitter = 0.005);

}  // namespace anyact::sim::arm::catalogue
