#include "learning/datasets/env_args.h"

#include <nlohmann/json.hpp>

namespace anyact::learning {

std::string EnvArgsJson(const Demo& d, bool with_task) {
  nlohmann::ordered_json kwargs = {{"embodiment", d.embodiment},
                                   {"embodiment_id", d.embodiment_id}};
  auto copy = [&](const char* key) {
    if (const auto it = d.attributes.find(key); it != d.attributes.end()) kwargs[key] = it->second;
  };
  copy("suite");
  if (with_task) {
    copy("task");
    copy("task_id");
  }
  kwargs["camera"] = d.camera;
  kwargs["camera_height"] = d.height;
  kwargs["camera_width"] = d.width;
  kwargs["control_rate_hz"] = d.control_rate_hz;
  const nlohmann::ordered_json args = {
      {"env_name", "anyact_" + d.embodiment}, {"type", "anyact"}, {"env_kwargs", kwargs}};
  return args.dump();
}

}  // namespace anyact::learning
