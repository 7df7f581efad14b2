#pragma once
// MuJoCo models loaded from MJCF text, with owned model and data. MuJoCo's own error handler
// waits for Enter on stdin; ours logs and aborts (a MuJoCo error mid-simulation is a bug), and
// warnings go to the log. A model that does not compile is a core::ConfigError with MuJoCo's text.

#include <memory>
#include <string>

#include <mujoco/mujoco.h>

namespace anyact::sim::arm {

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

// Installs the error and warning handlers once per process.
void InstallMujocoHandlers();
// Compiles MJCF text; `name` identifies it in error messages.
ModelPtr LoadModelFromXml(const std::string& xml, const std::string& name);
// MuJoCo warnings seen since start, for tests that fail on any.
int MujocoWarningCount();

}  // namespace anyact::sim::arm
