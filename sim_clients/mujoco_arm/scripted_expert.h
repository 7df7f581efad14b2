#pragma once
// The scripted expert: follows the task's plan with privileged state (object poses, joint
// positions), as waypoints the embodiment reaches through its own action space. Each skill
// re-reads the scene when it starts a phase, checks its effect, and retries a failed grasp,
// pull, push or turn a few times.

#include <array>
#include <cstdint>
#include <deque>
#include <vector>

#include "sim_clients/mujoco_arm/arm_scene.h"

namespace anyact::sim::arm {

struct ExpertParams {
  double fast_speed = 0.35;  // metres per second in free space
  double slow_speed = 0.10;  // near objects
  double work_speed = 0.07;  // pulling, pushing, turning
  int max_retries = 2;       // per skill
  // Demonstrator variation, 0 (the exact plan) to 1: each waypoint's speed is scaled by a draw
  // in [1 - 0.35 v, 1 + 0.5 v], and each crossing bends through a via point up to 6 v cm to the
  // side and 4 v cm higher. Human demos vary like this; without it the next second is a function
  // of the present frame, and a latent action has nothing left to say.
  double variation = 0;
  uint64_t seed = 0;  // of the variation draws (the same seed, the same demo)
};

class ScriptedExpert {
 public:
  explicit ScriptedExpert(ArmScene* scene, const ExpertParams& params = {});
  void Reset();               // back to the start of the plan (after the scene's Reset)
  std::vector<double> Act();  // the next action; no-ops once the plan is done
  bool done() const { return skill_ >= static_cast<int>(scene_->task().plan.size()); }

 private:
  struct Waypoint {
    std::array<double, 3> position;
    double yaw = 0;
    double grip = -1;
    double speed = 0.1;        // metres per second
    double tolerance = 0.006;  // metres
    double hold = 0;           // seconds to stay once reached (gripper motion)
  };
  void PlanPhase();  // fills queue_ for the current skill and phase, or moves to the next skill
  void PlanPickPlace(const Skill& s);
  void PlanDrawer(const Skill& s, bool open);
  void PlanStove(const Skill& s);
  void PlanPush(const Skill& s);
  // Whether the phase just finished did what it should; false starts it again.
  bool PhaseWorked(const Skill& s);
  void NextSkill();
  void Go(const std::array<double, 3>& p, double yaw, double grip, double speed,
          double tolerance = 0.006, double hold = 0);
  // Goes from the last waypoint to `to` over whatever lies on the way: up to a transit height
  // that clears every object and fixture the straight line passes near (with `hang` metres of
  // held object below the grip), across, and down.
  void Travel(const std::array<double, 3>& to, double yaw, double grip, double hang,
              const std::string& held);
  double Uniform(double lo, double hi);  // a variation draw
  double TransitHeight(const std::array<double, 3>& a, const std::array<double, 3>& b, double hang,
                       const std::string& held) const;

  ArmScene* scene_;
  ExpertParams params_;
  std::deque<Waypoint> queue_;
  int skill_ = 0, phase_ = 0, retries_ = 0;
  bool planned_ = false;  // queue_ holds the current phase's waypoints
  int steps_on_waypoint_ = 0, held_steps_ = 0, yaw_wait_steps_ = 0;
  double start_z_ = 0;       // of the object being picked
  double grasp_offset_ = 0;  // grip site above the held object's bottom
  double yaw_offset_ = 0;    // gripper yaw minus the held object's yaw
  double last_yaw_ = 0;
  std::array<double, 3> cursor_{};  // where the last waypoint leaves the gripper
  uint64_t rng_ = 0;                // SplitMix state of the variation draws
};

}  // namespace anyact::sim::arm
