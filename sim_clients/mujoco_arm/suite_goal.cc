// LIBERO-Goal: one scene, the same start in every task, ten different goals.

#include "sim_clients/mujoco_arm/catalogue.h"
#include "sim_clients/mujoco_arm/suites.h"

namespace anyact::sim::arm {

using namespace catalogue;

std::vector<TaskSpec> GoalSuite() {
  TaskSpec scene;
  scene.suite = "goal";
  scene.objects = {Cabinet(0.12, 0.2),
                   Stove(0.06, -0.24),
                   Rack(0.12, 0.0),
                   Plate("plate_1", At(-0.2, -0.1, 0.012)),
                   Bowl("akita_black_bowl_1", At(-0.1, 0.0, 0.015)),
                   Grocery("cream_cheese", At(-0.01, -0.05, 0.01, 1.35, 1.8)),
                   WineBottle(At(-0.24, 0.05))};
  scene.regions = {{"main_table_stove_front_region", -0.14, -0.24, 0.05, 0.05}};
  const std::string bowl = "akita_black_bowl_1", cabinet = "wooden_cabinet_1";
  struct Goal {
    const char* name;
    const char* instruction;
    std::vector<Predicate> goal;
    std::vector<Skill> plan;
  };
  const Goal goals[10] = {
      {"open_the_middle_drawer_of_the_cabinet",
       "open the middle drawer of the cabinet",
       {{Predicate::kOpen, cabinet + "_middle"}},
       {{Skill::kOpenDrawer, cabinet + "_middle"}}},
      {"put_the_bowl_on_the_stove",
       "put the bowl on the stove",
       {{Predicate::kOn, bowl, "flat_stove_1_cook_region"}},
       {{Skill::kPickPlace, bowl, "flat_stove_1_cook_region"}}},
      {"put_the_wine_bottle_on_top_of_the_cabinet",
       "put the wine bottle on top of the cabinet",
       {{Predicate::kOn, "wine_bottle_1", cabinet + "_top_side"}},
       {{Skill::kPickPlace, "wine_bottle_1", cabinet + "_top_side", -0.06, 0}}},
      {"open_the_top_drawer_and_put_the_bowl_inside",
       "open the top drawer and put the bowl inside",
       {{Predicate::kIn, bowl, cabinet + "_top_region"}},
       {{Skill::kOpenDrawer, cabinet + "_top"},
        {Skill::kPickPlace, bowl, cabinet + "_top_region", -0.03, 0}}},
      {"put_the_bowl_on_top_of_the_cabinet",
       "put the bowl on top of the cabinet",
       {{Predicate::kOn, bowl, cabinet + "_top_side"}},
       {{Skill::kPickPlace, bowl, cabinet + "_top_side", -0.06, 0}}},
      {"push_the_plate_to_the_front_of_the_stove",
       "push the plate to the front of the stove",
       {{Predicate::kOn, "plate_1", "main_table_stove_front_region"}},
       {{Skill::kPush, "plate_1", "main_table_stove_front_region"}}},
      {"put_the_cream_cheese_in_the_bowl",
       "put the cream cheese in the bowl",
       {{Predicate::kOn, "cream_cheese_1", bowl}},
       {{Skill::kPickPlace, "cream_cheese_1", bowl}}},
      {"turn_on_the_stove",
       "turn on the stove",
       {{Predicate::kTurnOn, "flat_stove_1"}},
       {{Skill::kTurnOnStove, "flat_stove_1"}}},
      {"put_the_bowl_on_the_plate",
       "put the bowl on the plate",
       {{Predicate::kOn, bowl, "plate_1"}},
       {{Skill::kPickPlace, bowl, "plate_1"}}},
      {"put_the_wine_bottle_on_the_rack",
       "put the wine bottle on the rack",
       {{Predicate::kOn, "wine_bottle_1", "wine_rack_1_top_region"}},
       {{Skill::kPickPlace, "wine_bottle_1", "wine_rack_1_top_region"}}},
  };
  std::vector<TaskSpec> tasks;
  for (int i = 0; i < 10; ++i) {
    TaskSpec t = scene;
    t.id = i;
    t.name = goals[i].name;
    t.instruction = goals[i].instruction;
    t.goal = goals[i].goal;
    t.plan = goals[i].plan;
    tasks.push_back(t);
  }
  return tasks;
}

}  // namespace anyact::sim::arm
