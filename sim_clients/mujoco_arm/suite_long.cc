// LIBERO-Long (LIBERO-10): two-step tasks across kitchen, living-room and study scenes.

#include "sim_clients/mujoco_arm/catalogue.h"
#include "sim_clients/mujoco_arm/suites.h"

namespace anyact::sim::arm {

using namespace catalogue;

namespace {

TaskSpec Make(int id, const char* name, const char* instruction, std::vector<TaskObject> objects,
              std::vector<Predicate> goal, std::vector<Skill> plan) {
  TaskSpec t;
  t.suite = "long";
  t.id = id;
  t.name = name;
  t.instruction = instruction;
  t.objects = std::move(objects);
  t.goal = std::move(goal);
  t.plan = std::move(plan);
  return t;
}

// The living room with the basket: `kinds` in the shared regions.
std::vector<TaskObject> BasketScene(const std::vector<std::string>& kinds) {
  const Placement regions[7] = {At(-0.12, 0.05), At(-0.22, -0.06), At(-0.02, 0.15), At(-0.23, 0.17),
                                At(0.07, 0.06),  At(-0.12, 0.2),   At(0.08, 0.2)};
  std::vector<TaskObject> objects = {Basket(At(0.03, -0.15, 0.01, -0.2, 0.2))};
  for (size_t i = 0; i < kinds.size(); ++i) objects.push_back(Grocery(kinds[i], regions[i]));
  return objects;
}

}  // namespace

std::vector<TaskSpec> LongSuite() {
  const std::string basket = "basket_1_contain_region", cook = "flat_stove_1_cook_region";
  const std::string top = "wooden_cabinet_1_top";
  std::vector<TaskSpec> tasks;
  tasks.push_back(Make(
      0, "LIVING_ROOM_SCENE2_put_both_the_alphabet_soup_and_the_tomato_sauce_in_the_basket",
      "put both the alphabet soup and the tomato sauce in the basket",
      BasketScene({"alphabet_soup", "cream_cheese", "tomato_sauce", "ketchup", "orange_juice",
                   "milk", "butter"}),
      {{Predicate::kIn, "alphabet_soup_1", basket}, {Predicate::kIn, "tomato_sauce_1", basket}},
      {{Skill::kPickPlace, "alphabet_soup_1", basket, 0, 0.04},
       {Skill::kPickPlace, "tomato_sauce_1", basket, 0, -0.04}}));
  tasks.push_back(
      Make(1, "LIVING_ROOM_SCENE2_put_both_the_cream_cheese_box_and_the_butter_in_the_basket",
           "put both the cream cheese box and the butter in the basket",
           BasketScene({"butter", "alphabet_soup", "cream_cheese", "ketchup", "orange_juice",
                        "milk", "tomato_sauce"}),
           {{Predicate::kIn, "cream_cheese_1", basket}, {Predicate::kIn, "butter_1", basket}},
           {{Skill::kPickPlace, "cream_cheese_1", basket, 0, 0.04},
            {Skill::kPickPlace, "butter_1", basket, 0, -0.04}}));
  tasks.push_back(Make(
      2, "KITCHEN_SCENE3_turn_on_the_stove_and_put_the_moka_pot_on_it",
      "turn on the stove and put the moka pot on it",
      {Stove(0.06, -0.24), Plate("plate_1", At(-0.2, 0.12)), MokaPot("moka_pot_1", At(-0.12, 0.0))},
      {{Predicate::kTurnOn, "flat_stove_1"}, {Predicate::kOn, "moka_pot_1", cook}},
      {{Skill::kTurnOnStove, "flat_stove_1"}, {Skill::kPickPlace, "moka_pot_1", cook}}));
  // LIBERO closes the bottom drawer; a top-down gripper cannot push a lower drawer shut here (its
  // wrist meets the handles of the drawers above), so the bowl goes into the top drawer.
  TaskSpec drawer =
      Make(3, "KITCHEN_SCENE4_put_the_black_bowl_in_the_top_drawer_of_the_cabinet_and_close_it",
           "put the black bowl in the top drawer of the cabinet and close it",
           {Cabinet(0.12, 0.2), Bowl("akita_black_bowl_1", At(-0.1, -0.08, 0.015)),
            WineBottle(At(-0.22, -0.15))},
           {{Predicate::kClose, top}, {Predicate::kIn, "akita_black_bowl_1", top + "_region"}},
           {{Skill::kPickPlace, "akita_black_bowl_1", top + "_region", -0.05, 0},
            {Skill::kCloseDrawer, top}});
  drawer.initial_joints = {{top + "_slide", kDrawerOpen}};
  tasks.push_back(drawer);
  tasks.push_back(Make(
      4,
      "LIVING_ROOM_SCENE5_put_the_white_mug_on_the_left_plate_and_put_the_yellow_and_white_mug_on_"
      "the_right_plate",
      "put the white mug on the left plate and put the yellow and white mug on the right plate",
      {Plate("plate_1", At(-0.1, 0.12)), Plate("plate_2", At(-0.1, -0.12)),
       Mug("porcelain_mug_1", "0.97 0.97 0.97 1", At(-0.24, 0.0)),
       Mug("white_yellow_mug_1", "0.95 0.85 0.2 1", At(0.04, 0.0)),
       Mug("red_coffee_mug_1", "0.75 0.1 0.1 1", At(0.05, 0.17))},
      {{Predicate::kOn, "porcelain_mug_1", "plate_1"},
       {Predicate::kOn, "white_yellow_mug_1", "plate_2"}},
      {{Skill::kPickPlace, "porcelain_mug_1", "plate_1"},
       {Skill::kPickPlace, "white_yellow_mug_1", "plate_2"}}));
  tasks.push_back(
      Make(5, "STUDY_SCENE1_pick_up_the_book_and_place_it_in_the_back_compartment_of_the_caddy",
           "pick up the book and place it in the back compartment of the caddy",
           {Caddy(0.05, -0.12), Book(At(-0.15, 0.1, 0.01, -0.15, 0.15)),
            Mug("white_yellow_mug_1", "0.95 0.85 0.2 1", At(-0.04, 0.19))},
           {{Predicate::kIn, "black_book_1", "desk_caddy_1_back_contain_region"}},
           {{Skill::kPickPlace, "black_book_1", "desk_caddy_1_back_contain_region"}}));
  TaskSpec right =
      Make(6,
           "LIVING_ROOM_SCENE6_put_the_white_mug_on_the_plate_and_put_the_chocolate_pudding_to_the_"
           "right_of_the_plate",
           "put the white mug on the plate and put the chocolate pudding to the right of the plate",
           {Plate("plate_1", At(-0.1, 0.08)),
            Mug("porcelain_mug_1", "0.97 0.97 0.97 1", At(-0.22, -0.1)),
            Grocery("chocolate_pudding", At(0.03, 0.14)),
            Mug("red_coffee_mug_1", "0.75 0.1 0.1 1", At(0.05, -0.12))},
           {{Predicate::kOn, "porcelain_mug_1", "plate_1"},
            {Predicate::kOn, "chocolate_pudding_1", "living_room_table_plate_right_region"}},
           {{Skill::kPickPlace, "porcelain_mug_1", "plate_1"},
            {Skill::kPickPlace, "chocolate_pudding_1", "living_room_table_plate_right_region"}});
  right.regions = {{"living_room_table_plate_right_region", -0.1, -0.06, 0.04, 0.03}};
  tasks.push_back(right);
  tasks.push_back(Make(
      7, "LIVING_ROOM_SCENE1_put_both_the_alphabet_soup_and_the_cream_cheese_box_in_the_basket",
      "put both the alphabet soup and the cream cheese box in the basket",
      BasketScene({"cream_cheese", "alphabet_soup", "tomato_sauce", "ketchup"}),
      {{Predicate::kIn, "alphabet_soup_1", basket}, {Predicate::kIn, "cream_cheese_1", basket}},
      {{Skill::kPickPlace, "alphabet_soup_1", basket, 0, 0.04},
       {Skill::kPickPlace, "cream_cheese_1", basket, 0, -0.04}}));
  TaskSpec pots =
      Make(8, "KITCHEN_SCENE8_put_both_moka_pots_on_the_stove", "put both moka pots on the stove",
           {Stove(0.06, -0.24), MokaPot("moka_pot_1", At(-0.15, -0.02)),
            MokaPot("moka_pot_2", At(-0.06, 0.1))},
           {{Predicate::kOn, "moka_pot_1", cook},
            {Predicate::kOn, "moka_pot_2", cook},
            {Predicate::kTurnOn, "flat_stove_1"}},
           {{Skill::kPickPlace, "moka_pot_1", cook, 0.038, 0},
            {Skill::kPickPlace, "moka_pot_2", cook, -0.038, 0}});
  pots.initial_joints = {{"flat_stove_1_knob", 1.0}};
  tasks.push_back(pots);
  // LIBERO puts the mug in a microwave and shuts its door; our kitchen has no microwave, so the
  // same two steps (put inside, then close) go to the cabinet's top drawer.
  TaskSpec mug =
      Make(9, "KITCHEN_SCENE6_put_the_yellow_and_white_mug_in_the_top_drawer_and_close_it",
           "put the yellow and white mug in the top drawer and close it",
           {Cabinet(0.12, 0.2), Mug("white_yellow_mug_1", "0.95 0.85 0.2 1", At(-0.1, -0.08)),
            Mug("porcelain_mug_1", "0.97 0.97 0.97 1", At(-0.22, -0.16))},
           {{Predicate::kIn, "white_yellow_mug_1", top + "_region"}, {Predicate::kClose, top}},
           {{Skill::kPickPlace, "white_yellow_mug_1", top + "_region", -0.05, 0},
            {Skill::kCloseDrawer, top}});
  mug.initial_joints = {{top + "_slide", kDrawerOpen}};
  tasks.push_back(mug);
  return tasks;
}

}  // namespace anyact::sim::arm
