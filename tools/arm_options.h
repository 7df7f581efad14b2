#pragma once
// The options every arm verb shares: which embodiment, suite and task; and the task-irrelevant
// motion drawn into recorded frames.

#include <cstdint>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include "core/error.h"
#include "sim_clients/mujoco_arm/distractors.h"
#include "sim_clients/mujoco_arm/scene_xml.h"

namespace anyact::tools {

struct ArmTaskOptions {
  std::string embodiment = "arm7";
  std::string suite = "spatial";
  int task = 0;
};

inline void AddArmTaskOptions(CLI::App* sub, ArmTaskOptions* o) {
  sub->add_option("--embodiment", o->embodiment, "arm7, arm6, arm5 or hand")->capture_default_str();
  sub->add_option("--suite", o->suite, "spatial, object, goal or long")->capture_default_str();
  sub->add_option("--task", o->task, "task in the suite, 0..9")->capture_default_str();
}

// Task-irrelevant motion in the frames only: a wandering camera and wandering spheres.
struct FrameMotionOptions {
  double camera_motion = 0;                // CameraMotion amplitude
  int distractors = 0;                     // Distractors count
  double distractor_size = 1;              // Distractors scale
  std::string distractor_motion = "sway";  // Distractors::Motion by name
};

inline sim::arm::Distractors MakeDistractors(const FrameMotionOptions& o, uint64_t seed) {
  return sim::arm::Distractors(
      o.distractors, seed, o.distractor_size,
      sim::arm::Distractors::MotionFromName(o.distractor_motion, "--distractor-motion"));
}

inline void AddFrameMotionOptions(CLI::App* sub, FrameMotionOptions* o) {
  sub->add_option("--camera-motion", o->camera_motion,
                  "a wandering camera, 0 (fixed) to 1 (+-3 cm, +-3 degrees, 0.1-0.6 Hz)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1.0));
  sub->add_option("--distractors", o->distractors,
                  "spheres that wander over the table in the frames only (task-irrelevant motion)")
      ->capture_default_str()
      ->check(CLI::Range(0, sim::arm::Distractors::kMaxCount));
  sub->add_option("--distractor-size", o->distractor_size,
                  "scales the spheres' radius (4-6 cm) and sway (5-15 cm at 0.1-0.4 Hz)")
      ->capture_default_str()
      ->check(CLI::Range(0.25, sim::arm::Distractors::kMaxScale));
  sub->add_option("--distractor-motion", o->distractor_motion,
                  "sway (slow Lissajous paths) or jump (hops between 16 spots every 0.3-0.6 s)")
      ->capture_default_str()
      ->check(CLI::IsMember(std::vector<std::string>(sim::arm::Distractors::kMotionNames.begin(),
                                                     sim::arm::Distractors::kMotionNames.end())));
}

inline void CheckImageSize(int size, const char* verb) {
  if (size < 16 || size > sim::arm::kMaxImageSize) {
    throw core::ConfigError(
        verb, "--size", std::to_string(size),
        fmt::format("must be in 16..{} (the scenes' offscreen buffer)", sim::arm::kMaxImageSize));
  }
}

}  // namespace anyact::tools
