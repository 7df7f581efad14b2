// LIBERO-Spatial: the same black bowl picked from ten different places and put on the plate; a
// second identical bowl elsewhere makes the place the only cue.

#include "sim_clients/mujoco_arm/catalogue.h"
#include "sim_clients/mujoco_arm/suites.h"

namespace anyact::sim::arm {

using namespace catalogue;

std::vector<TaskSpec> SpatialSuite() {
  // Named places on the table (LIBERO's main_table_*_region), metres.
  const Placement between = At(-0.06, -0.035), next_to_ramekin = At(0.04, -0.06),
                  center = At(-0.07, 0.04), next_to_box = At(-0.18, 0.17),
                  next_to_plate = At(-0.26, -0.1);
  // On the cabinet: its front half, within every arm's reach.
  Placement on_cabinet = InRegion("wooden_cabinet_1_top_side", 0.01);
  on_cabinet.x0 = -0.07, on_cabinet.x1 = -0.05;
  const Placement on_stove = InRegion("flat_stove_1_cook_region", 0.01);
  struct Variant {
    const char* name;
    const char* where;  // the instruction's words for bowl_1's place
    Placement bowl1, bowl2;
    bool top_drawer_open = false;
  };
  const Variant variants[10] = {
      {"between_the_plate_and_the_ramekin", "between the plate and the ramekin", between,
       next_to_ramekin},
      {"next_to_the_ramekin", "next to the ramekin", next_to_ramekin, next_to_box},
      {"from_table_center", "from table center", center, next_to_plate},
      {"on_the_cookie_box", "on the cookie box", OnObject("cookies_1"), on_cabinet},
      {"in_the_top_drawer_of_the_wooden_cabinet", "in the top drawer of the wooden cabinet",
       InRegion("wooden_cabinet_1_top_region"), on_cabinet, true},
      {"on_the_ramekin", "on the ramekin", OnObject("glazed_rim_porcelain_ramekin_1"),
       OnObject("cookies_1")},
      {"next_to_the_cookie_box", "next to the cookie box", next_to_box, on_stove},
      {"on_the_stove", "on the stove", on_stove, on_cabinet},
      {"next_to_the_plate", "next to the plate", next_to_plate, next_to_ramekin},
      {"on_the_wooden_cabinet", "on the wooden cabinet", on_cabinet, on_stove},
  };
  std::vector<TaskSpec> tasks;
  for (int i = 0; i < 10; ++i) {
    const Variant& v = variants[i];
    TaskSpec t;
    t.suite = "spatial";
    t.id = i;
    t.name = std::string("pick_up_the_black_bowl_") + v.name + "_and_place_it_on_the_plate";
    t.instruction = std::string("pick up the black bowl ") + v.where + " and place it on the plate";
    // Supports first: the placement sampler puts objects in this order.
    t.objects = {Cabinet(0.12, 0.2),
                 Stove(0.06, -0.24),
                 Plate("plate_1", At(-0.15, -0.1)),
                 CookieBox(At(-0.2, 0.05, 0.01, -0.15, 0.15)),
                 Ramekin(At(0.02, 0.03)),
                 Bowl("akita_black_bowl_1", v.bowl1),
                 Bowl("akita_black_bowl_2", v.bowl2)};
    if (v.top_drawer_open) t.initial_joints = {{"wooden_cabinet_1_top_slide", kDrawerOpen}};
    t.goal = {{Predicate::kOn, "akita_black_bowl_1", "plate_1"}};
    t.plan = {{Skill::kPickPlace, "akita_black_bowl_1", "plate_1"}};
    tasks.push_back(t);
  }
  return tasks;
}

}  // namespace anyact::sim::arm
