#include "tools/launch_file.h"

#include <filesystem>
#include <set>

#include <yaml-cpp/yaml.h>

#include "core/error.h"

namespace anyact::tools {
namespace {

void CheckKeys(const YAML::Node& node, const std::set<std::string>& keys, const std::string& file,
               const std::string& where) {
  for (const auto& kv : node) {
    const std::string key = kv.first.as<std::string>();
    if (!keys.count(key)) throw core::ConfigError(file, where + key, "", "unknown key");
  }
}

std::string Vendor(const std::string& v, const std::string& file, const std::string& key) {
  if (v != "fastdds" && v != "cyclonedds")
    throw core::ConfigError(file, key, v, "must be fastdds or cyclonedds");
  return v;
}

}  // namespace

LaunchFile ReadLaunchFile(const std::string& path) {
  if (!std::filesystem::exists(path))
    throw core::ConfigError("command line", "launch file", path, "no such file");
  LaunchFile f;
  f.path = path;
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw core::ConfigError(path, "yaml", "", e.what());
  }
  if (!root.IsMap()) throw core::ConfigError(path, "file", "", "must be a map with processes");
  CheckKeys(root, {"dds", "on_failure", "processes"}, path, "");
  try {
    if (root["dds"]) f.dds = Vendor(root["dds"].as<std::string>(), path, "dds");
    if (root["on_failure"]) {
      const std::string v = root["on_failure"].as<std::string>();
      if (v != "stop" && v != "continue")
        throw core::ConfigError(path, "on_failure", v, "must be stop or continue");
      f.stop_on_failure = v == "stop";
    }
    const YAML::Node procs = root["processes"];
    if (!procs || !procs.IsSequence() || procs.size() == 0)
      throw core::ConfigError(path, "processes", "", "needs a list of at least one process");
    std::set<std::string> names;
    for (size_t i = 0; i < procs.size(); ++i) {
      const std::string where = "processes[" + std::to_string(i) + "].";
      const YAML::Node p = procs[i];
      if (!p.IsMap()) throw core::ConfigError(path, where, "", "must be a map");
      CheckKeys(p, {"name", "verb", "args", "dds"}, path, where);
      LaunchProcess lp;
      if (!p["name"] || !p["verb"])
        throw core::ConfigError(path, where + (p["name"] ? "verb" : "name"), "", "missing");
      lp.name = p["name"].as<std::string>();
      lp.verb = p["verb"].as<std::string>();
      if (!names.insert(lp.name).second)
        throw core::ConfigError(path, where + "name", lp.name, "used twice");
      if (lp.verb == "launch")
        throw core::ConfigError(path, where + "verb", lp.verb, "a launch cannot start a launch");
      if (p["args"]) {
        if (!p["args"].IsSequence())
          throw core::ConfigError(path, where + "args", "", "must be a list of strings");
        for (const auto& a : p["args"]) lp.args.push_back(a.as<std::string>());
      }
      for (const std::string& a : lp.args) {
        if (a == "--dds" || a == "--domain" || a == "--discovery" || a == "--dds-loss")
          throw core::ConfigError(path, where + "args", a,
                                  "set by the launcher (use the entry's dds key)");
      }
      lp.dds = p["dds"] ? Vendor(p["dds"].as<std::string>(), path, where + "dds") : f.dds;
      lp.server = lp.verb == "serve";
      f.processes.push_back(std::move(lp));
    }
  } catch (const YAML::Exception& e) {
    throw core::ConfigError(path, "yaml", "", e.what());
  }
  return f;
}

}  // namespace anyact::tools
