#include "tools/dataset_settings.h"

#include <filesystem>

#include "core/error.h"
#include "learning/datasets/hdf5_dataset.h"

namespace anyact::tools {

void CheckSettings(const std::string& verb, const std::string& path, const Settings& settings) {
  if (!std::filesystem::exists(path)) return;
  std::map<std::string, std::string> held;
  try {
    held = learning::DatasetReader::Open(path).attributes();
  } catch (const std::exception& e) {
    throw core::ConfigError(verb, "--out", path,
                            std::string("exists but is not a dataset this verb can resume (") +
                                e.what() + "); give another --out or remove it");
  }
  for (const auto& [key, value] : settings) {
    const auto it = held.find(key);
    const std::string was = it == held.end() ? "(not recorded)" : it->second;
    if (was != value) {
      throw core::ConfigError(verb, "--" + key, value,
                              path + " was made with " + key + " " + was +
                                  "; resuming would mix the two: give another --out, or the same "
                                  "--" +
                                  key);
    }
  }
}

}  // namespace anyact::tools
