#pragma once
// The arm simulator behind sim::Environment: one embodiment on one suite, LIBERO's episode
// protocol (the 10 no-op settle steps after reset count toward the suite's step limit), the
// embodiment's camera and LIBERO's 8-D proprio, and a safe hold that keeps pose and gripper.
//
//   std::unique_ptr<sim::Environment> env = MakeArmEnvironment("arm7", "spatial");
//   env->Reset({.task = 3, .trial = 0});
//   sim::EnvObservation obs;
//   while (!env->Done()) {
//     env->Observe(&obs);
//     const sim::StepResult r = env->Apply(policy(obs));  // r.applied: clipped to [-1, 1]
//   }
//   const sim::EpisodeOutcome o = env->Outcome();  // o.success: the task's goal holds

#include <memory>
#include <string>

#include "sim_clients/environment.h"

namespace anyact::sim::arm {

struct ArmEnvironmentOptions {
  int image_size = 128;  // pixels, square frames of the embodiment's camera
  // The episode's step limit, settle steps included (as StepLimit counts them); 0: the suite's
  // StepLimit at the embodiment's control rate. Otherwise it must exceed kSettleSteps.
  int max_steps = 0;
};

// Scenes are built on first use of a task and kept (building one compiles MJCF); one renderer is
// alive at a time, rebuilt on the first Observe after a change of task. Outcome().steps counts
// the client's actions and holds; metrics hold "sim_steps", the same plus the settle steps (what
// RunExpertEpisode's steps counts). Once an episode is done, Apply and Hold do nothing and return
// done with an empty `applied`. Throws core::ConfigError naming the key for an unknown
// embodiment ("embodiment") or suite ("suite"), or bad options.
std::unique_ptr<sim::Environment> MakeArmEnvironment(const std::string& embodiment,
                                                     const std::string& suite,
                                                     const ArmEnvironmentOptions& options = {});

}  // namespace anyact::sim::arm
