// LIBERO-Object: one grocery item picked among six and put in the basket. LIBERO's target starts
// in one of two regions that distractors occupy in other tasks, with +-2.5 cm jitter; here the six
// objects trade the six regions per initial state, so only the instruction tells which to pick
// (LIBERO's two target regions would still let a policy that ignores the words reach 50%).

#include "sim_clients/mujoco_arm/catalogue.h"
#include "sim_clients/mujoco_arm/suites.h"

namespace anyact::sim::arm {

using namespace catalogue;

std::vector<TaskSpec> ObjectSuite() {
  // LIBERO's target, distractors (other_object_region_0..4) in its order.
  const char* tasks_objects[10][6] = {
      {"alphabet_soup", "salad_dressing", "cream_cheese", "milk", "tomato_sauce", "butter"},
      {"cream_cheese", "alphabet_soup", "milk", "tomato_sauce", "butter", "orange_juice"},
      {"salad_dressing", "ketchup", "alphabet_soup", "cream_cheese", "milk", "tomato_sauce"},
      {"bbq_sauce", "chocolate_pudding", "ketchup", "salad_dressing", "alphabet_soup",
       "cream_cheese"},
      {"ketchup", "bbq_sauce", "salad_dressing", "alphabet_soup", "cream_cheese", "milk"},
      {"tomato_sauce", "milk", "butter", "orange_juice", "chocolate_pudding", "bbq_sauce"},
      {"butter", "tomato_sauce", "orange_juice", "chocolate_pudding", "bbq_sauce", "ketchup"},
      {"milk", "cream_cheese", "tomato_sauce", "butter", "orange_juice", "chocolate_pudding"},
      {"chocolate_pudding", "orange_juice", "bbq_sauce", "ketchup", "salad_dressing",
       "alphabet_soup"},
      {"orange_juice", "butter", "chocolate_pudding", "bbq_sauce", "ketchup", "salad_dressing"},
  };
  constexpr double kJitter = 0.025;  // LIBERO's regions are 5 cm squares
  constexpr int kShuffled = 1;
  Placement regions[6] = {At(-0.12, 0.05, kJitter, -0.5, 0.5),
                          At(-0.22, -0.06, kJitter),
                          At(-0.02, 0.15, kJitter),
                          At(-0.23, 0.17, kJitter),
                          At(0.07, 0.06, kJitter),
                          At(-0.12, 0.2, kJitter)};
  for (Placement& p : regions) p.shuffle_group = kShuffled;
  std::vector<TaskSpec> tasks;
  for (int i = 0; i < 10; ++i) {
    TaskSpec t;
    t.suite = "object";
    t.id = i;
    const std::string target = tasks_objects[i][0];
    std::string words = target;
    for (char& c : words) c = c == '_' ? ' ' : c;
    t.name = "pick_up_the_" + target + "_and_place_it_in_the_basket";
    t.instruction = "pick up the " + words + " and place it in the basket";
    t.objects = {Basket(At(0.03, -0.15, 0.01, -0.2, 0.2))};
    for (int k = 0; k < 6; ++k) t.objects.push_back(Grocery(tasks_objects[i][k], regions[k]));
    t.goal = {{Predicate::kIn, target + "_1", "basket_1_contain_region"}};
    t.plan = {{Skill::kPickPlace, target + "_1", "basket_1_contain_region"}};
    tasks.push_back(t);
  }
  return tasks;
}

}  // namespace anyact::sim::arm
