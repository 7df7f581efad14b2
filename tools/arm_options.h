#pragma once
// The options every arm verb shares: which embodiment, suite and task.

#include <string>

#include <CLI/CLI.hpp>

#include "core/error.h"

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

inline void CheckImageSize(int size, const char* verb) {
  if (size < 16 || size > 224) {
    throw core::ConfigError(verb, "--size", std::to_string(size),
                            "must be in 16..224 (the models' offscreen buffer)");
  }
}

}  // namespace anyact::tools
