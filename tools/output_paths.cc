#include "tools/output_paths.h"

#include <unistd.h>

#include <filesystem>
#include <system_error>

#include "core/error.h"

namespace anyact::tools {

namespace fs = std::filesystem;

void CheckOutputFolder(const std::string& verb, const std::string& option,
                       const std::string& path) {
  if (path.empty()) throw core::ConfigError(verb, option, path, "a path is needed");
  std::error_code ec;
  fs::create_directories(path, ec);
  if (ec) {
    throw core::ConfigError(verb, option, path, "cannot make this folder: " + ec.message());
  }
  if (!fs::is_directory(path)) throw core::ConfigError(verb, option, path, "is not a folder");
  if (::access(path.c_str(), W_OK) != 0) {
    throw core::ConfigError(verb, option, path, "this folder is not writable");
  }
}

void CheckOutputFile(const std::string& verb, const std::string& option, const std::string& path,
                     std::initializer_list<std::string_view> endings) {
  if (path.empty()) throw core::ConfigError(verb, option, path, "a file name is needed");
  if (endings.size() > 0) {
    bool known = false;
    std::string list;
    for (std::string_view e : endings) {
      known |= path.size() > e.size() && path.compare(path.size() - e.size(), e.size(), e) == 0;
      list += (list.empty() ? "" : " or ") + std::string(e);
    }
    if (!known) throw core::ConfigError(verb, option, path, "must end in " + list);
  }
  if (fs::is_directory(path)) throw core::ConfigError(verb, option, path, "is a folder");
  const fs::path parent = fs::path(path).parent_path();
  CheckOutputFolder(verb, option, parent.empty() ? "." : parent.string());
}

}  // namespace anyact::tools
