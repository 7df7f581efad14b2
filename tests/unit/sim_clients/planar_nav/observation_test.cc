// What a navigating agent is given holds nothing privileged: no pose, house seed or goal. Two
// episodes from the same start with the same words but another goal (one in plain sight, 1.5 m
// ahead) give the same observation, byte for byte, and no proprioception.

#include <cmath>

#include <gtest/gtest.h>

#include "sim_clients/planar_nav/house.h"
#include "sim_clients/planar_nav/nav_environment.h"

namespace anyact::sim::nav {
namespace {

TEST(NavObservationTest, HoldsNoPoseHouseOrGoal) {
  Split split = LoadOrGenerateSplit("", "val_unseen", 0.002);
  ASSERT_FALSE(split.episodes.empty());
  Episode near_goal = split.episodes[0];
  const House house(near_goal.house_seed);
  const Vec2 ahead = {near_goal.start.position.x + 1.5 * std::cos(near_goal.start.yaw),
                      near_goal.start.position.y + 1.5 * std::sin(near_goal.start.yaw)};
  near_goal.goal = house.world.IsFree(ahead, 0.1) ? ahead : near_goal.start.position;
  ASSERT_NE(near_goal.goal.x, split.episodes[0].goal.x);
  near_goal.episode_id = 999'999;
  split.ground_truth[near_goal.episode_id] = split.ground_truth.at(split.episodes[0].episode_id);
  split.episodes.push_back(near_goal);
  const int other = static_cast<int>(split.episodes.size()) - 1;
  auto env = MakeNavEnvironment(split);
  EnvObservation a, b;
  env->Reset({.task = 0});
  env->Observe(&a);
  env->Reset({.task = other});
  env->Observe(&b);
  EXPECT_TRUE(a.proprio.empty());
  EXPECT_EQ(a.instruction, b.instruction);
  ASSERT_EQ(a.rgb.size(), b.rgb.size());
  EXPECT_TRUE(a.rgb == b.rgb) << "the goal shows in the frame";
  // And the frame does change with the pose (so the comparison above could fail).
  env->Apply(std::vector<float>{2});  // TURN_LEFT
  env->Observe(&b);
  EXPECT_FALSE(a.rgb == b.rgb);
}

}  // namespace
}  // namespace anyact::sim::nav
