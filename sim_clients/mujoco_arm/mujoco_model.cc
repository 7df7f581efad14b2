#include "sim_clients/mujoco_arm/mujoco_model.h"

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>

#include "core/error.h"
#include "core/log.h"

namespace anyact::sim::arm {
namespace {

std::atomic<int> g_warnings{0};

void OnError(const char* msg) {
  std::fprintf(stderr, "MuJoCo error: %s\n", msg);
  std::abort();
}

void OnWarning(const char* msg) {
  g_warnings.fetch_add(1);
  core::LogWarn("MuJoCo: {}", msg);
}

}  // namespace

void InstallMujocoHandlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    mju_user_error = OnError;
    mju_user_warning = OnWarning;
  });
}

int MujocoWarningCount() { return g_warnings.load(); }

ModelPtr LoadModelFromXml(const std::string& xml, const std::string& name) {
  InstallMujocoHandlers();
  // mjVFS is large (thousands of file slots): keep it off the stack.
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const std::string file = name + ".xml";
  if (mj_makeEmptyFileVFS(vfs.get(), file.c_str(), static_cast<int>(xml.size())) != 0) {
    throw core::RuntimeError("MuJoCo: cannot make a VFS file for " + name);
  }
  const int i = mj_findFileVFS(vfs.get(), file.c_str());
  std::memcpy(vfs->filedata[i], xml.data(), xml.size());
  char error[1024] = "";
  mjModel* m = mj_loadXML(file.c_str(), vfs.get(), error, sizeof(error));
  mj_deleteVFS(vfs.get());
  if (!m) throw core::ConfigError(name, "mjcf", file, error);
  return ModelPtr(m);
}

}  // namespace anyact::sim::arm
