#pragma once
// LIBERO's episode protocol for the scripted expert and OpenVLA's demonstration filter: 10
// no-op settle steps, the expert until the goal holds or the suite's step limit; then no-op
// actions are dropped and the rest replayed from the same initial state with the camera on, and
// the demo is kept only if the replay succeeds too.

#include <cstdint>
#include <vector>

#include "learning/datasets/hdf5_dataset.h"
#include "sim_clients/mujoco_arm/arm_scene.h"
#include "sim_clients/mujoco_arm/camera_motion.h"
#include "sim_clients/mujoco_arm/offscreen_renderer.h"
#include "sim_clients/mujoco_arm/perturbation.h"
#include "sim_clients/mujoco_arm/scripted_expert.h"

namespace anyact::sim::arm {

using Action = std::vector<double>;

struct EpisodeResult {
  bool success = false;
  int steps = 0;  // including the settle steps
  uint64_t final_hash = 0;
  std::vector<Action> actions;  // the commands executed, after the settle steps
  std::vector<Action> labels;   // the expert's own command at each step (differs when perturbed)
  int perturbed_steps = 0;
};

// Runs the expert from initial state `index`; `perturbation` offsets some executed commands.
EpisodeResult RunExpertEpisode(ArmScene* scene, int index, const ExpertParams& params = {},
                               const PerturbationParams& perturbation = {});

// OpenVLA's is_noop: all but the gripper under 1e-4 in norm, and the gripper as in the last kept
// action (for the first action, the norm alone).
bool IsNoOp(const Action& a, const Action* previous_kept);
std::vector<Action> DropNoOps(const std::vector<Action>& actions);
// The same on executed commands, keeping each kept step's label beside it.
void DropNoOps(std::vector<Action>* actions, std::vector<Action>* labels);

// Replays `actions` from initial state `index` (after the settle steps), recording the frame of
// the embodiment's camera before each action, LIBERO's 8-D proprio and the action. Stops at
// success. `renderer` may be null for action-only demos; `camera` moves the camera over the demo
// (unmoved by default) and `distractors` are drawn into its frames (none by default). The caller
// sets embodiment_id. With `labels` (one per action), the demo records labels[i] as the action of
// step i while actions[i] is executed: the expert's correction beside a perturbed command.
// With `wrist`, the hand's camera (kWristCamera) is recorded too, as one of the demo's views.
learning::Demo ReplayAndRecord(ArmScene* scene, int index, const std::vector<Action>& actions,
                               OffscreenRenderer* renderer, const CameraMotion& camera = {},
                               const Distractors& distractors = {},
                               const std::vector<Action>& labels = {}, bool wrist = false);

}  // namespace anyact::sim::arm
