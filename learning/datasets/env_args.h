#pragma once
// robomimic's `env_args`: the JSON a reader uses to rebuild the environment a demo came from.

#include <string>

#include "learning/datasets/hdf5_dataset.h"

namespace anyact::learning {

// {"env_name": "anyact_<embodiment>", "type": "anyact", "env_kwargs": {embodiment, embodiment_id,
// suite, camera, camera_height, camera_width, control_rate_hz, and with_task: task and task_id}},
// the suite and task from the demo's attributes when it has them.
std::string EnvArgsJson(const Demo& demo, bool with_task);

}  // namespace anyact::learning
