#include "learning/policy/model_folder.h"

#include <filesystem>
#include <fstream>
#include <set>

#include <yaml-cpp/yaml.h>

#include "core/error.h"

namespace anyact::learning::policy {

std::string ModelManifest::DecoderPath(const std::string& embodiment) const {
  const auto it = decoders.find(embodiment);
  if (it == decoders.end()) {
    std::string known;
    for (const auto& [name, file] : decoders) known += (known.empty() ? "" : ", ") + name;
    throw core::ConfigError(dir + "/manifest.yaml", "decoders", embodiment,
                            "no decoder for this embodiment (has: " + known + ")");
  }
  return Path(it->second);
}

ModelManifest ReadManifest(const std::string& dir) {
  const std::string file = dir + "/manifest.yaml";
  if (!std::filesystem::exists(file))
    throw core::ConfigError(file, "--models", dir, "no manifest.yaml in this folder");
  YAML::Node root;
  try {
    root = YAML::LoadFile(file);
  } catch (const YAML::Exception& e) {
    throw core::ConfigError(file, "manifest", "", e.what());
  }
  static const std::set<std::string> kKeys = {"version",  "trained", "seed",
                                              "backbone", "policy",  "words",
                                              "decoders", "note",    "history_window_s"};
  for (const auto& kv : root) {
    const std::string key = kv.first.as<std::string>();
    if (!kKeys.count(key)) throw core::ConfigError(file, key, "", "unknown key");
  }
  ModelManifest m;
  m.dir = dir;
  try {
    if (!root["version"]) throw core::ConfigError(file, "version", "", "missing");
    m.version = root["version"].as<std::string>();
    m.trained = root["trained"].as<bool>(false);
    m.seed = root["seed"].as<uint64_t>(0);
    m.backbone = root["backbone"].as<std::string>(m.backbone);
    m.policy = root["policy"].as<std::string>(m.policy);
    m.words = root["words"].as<std::string>(m.words);
    m.note = root["note"].as<std::string>("");
    m.history_window_s = root["history_window_s"].as<double>(m.history_window_s);
    for (const auto& kv : root["decoders"])
      m.decoders[kv.first.as<std::string>()] = kv.second.as<std::string>();
  } catch (const YAML::Exception& e) {
    throw core::ConfigError(file, "manifest", "", e.what());
  }
  if (!(m.history_window_s > 0))
    throw core::ConfigError(file, "history_window_s", std::to_string(m.history_window_s),
                            "must be > 0");
  for (const std::string& f : {m.backbone, m.policy, m.words}) {
    if (!std::filesystem::exists(m.Path(f)))
      throw core::ConfigError(file, "file", f, "missing from " + dir);
  }
  return m;
}

void WriteManifest(const ModelManifest& m) {
  YAML::Emitter out;
  out << YAML::BeginMap << YAML::Key << "version" << YAML::Value << m.version;
  out << YAML::Key << "trained" << YAML::Value << m.trained;
  out << YAML::Key << "seed" << YAML::Value << m.seed;
  out << YAML::Key << "backbone" << YAML::Value << m.backbone;
  out << YAML::Key << "policy" << YAML::Value << m.policy;
  out << YAML::Key << "words" << YAML::Value << m.words;
  out << YAML::Key << "decoders" << YAML::Value << YAML::BeginMap;
  for (const auto& [name, file] : m.decoders) out << YAML::Key << name << YAML::Value << file;
  out << YAML::EndMap;
  out << YAML::Key << "history_window_s" << YAML::Value << m.history_window_s;
  out << YAML::Key << "note" << YAML::Value << m.note << YAML::EndMap;
  std::ofstream f(m.dir + "/manifest.yaml");
  f << out.c_str() << "\n";
  if (!f) throw core::RuntimeError(m.dir + "/manifest.yaml: cannot write");
}

}  // namespace anyact::learning::policy
