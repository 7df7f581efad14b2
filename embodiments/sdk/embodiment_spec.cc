#include "embodiments/sdk/embodiment_spec.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <initializer_list>
#include <optional>
#include <set>
#include <string_view>

#include "core/error.h"
#include "transport/messages.h"

namespace anyact::embodiments::sdk {
namespace {

namespace fs = std::filesystem;

std::string Join(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

template <typename Names>
std::string JoinNames(const Names& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + std::string(n);
  return out;
}

// What an error shows of a node: its text, or its shape when it has no text.
std::string Describe(const YAML::Node& node) {
  if (node.IsScalar()) return node.Scalar();
  if (node.IsSequence()) return "[...]";
  if (node.IsMap()) return "{...}";
  return "";
}

template <typename T>
const char* TypeName() {
  if constexpr (std::is_same_v<T, bool>) return "true or false";
  if constexpr (std::is_same_v<T, int>) return "an integer";
  if constexpr (std::is_same_v<T, double>) return "a number";
  return "a string";
}

// Reads one spec file; every error names the file, the key path and the value.
class SpecReader {
 public:
  explicit SpecReader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void Fail(const std::string& path, const std::string& value,
                         const std::string& why) const {
    throw core::ConfigError(file_, path, value, why);
  }

  // A map whose keys are all allowed: a misspelt key is an error, never silently ignored.
  void CheckMap(const YAML::Node& node, const std::string& path,
                std::initializer_list<std::string_view> allowed) const {
    if (!node.IsMap()) Fail(path, Describe(node), "must be a map of keys");
    for (const auto& item : node) {
      const std::string key = item.first.Scalar();
      if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) continue;
      Fail(Join(path, key), Describe(item.second), "unknown key; known: " + JoinNames(allowed));
    }
  }

  // A scalar of type T at node[key]: required.
  template <typename T>
  T Get(const YAML::Node& node, const std::string& path, const char* key) const {
    const YAML::Node value = node[key];
    if (!value) Fail(Join(path, key), "", "missing");
    if (!value.IsScalar())
      Fail(Join(path, key), Describe(value), std::string("must be ") + TypeName<T>());
    try {
      return value.as<T>();
    } catch (const YAML::Exception&) {
      Fail(Join(path, key), value.Scalar(), std::string("must be ") + TypeName<T>());
    }
  }
  // Optional: `fallback` when absent.
  template <typename T>
  T Get(const YAML::Node& node, const std::string& path, const char* key, T fallback) const {
    return node[key] ? Get<T>(node, path, key) : fallback;
  }
  // A finite number above 0 (or at 0 when zero_ok); optional when a fallback is given.
  double Number(const YAML::Node& node, const std::string& path, const char* key, bool zero_ok,
                std::optional<double> fallback = std::nullopt) const {
    const double v = fallback && !node[key] ? *fallback : Get<double>(node, path, key);
    if (!std::isfinite(v) || v < 0 || (v == 0 && !zero_ok))
      Fail(Join(path, key), Describe(node[key]), zero_ok ? "must be >= 0" : "must be > 0");
    return v;
  }
  // An integer at or above min; optional when a fallback is given.
  int Integer(const YAML::Node& node, const std::string& path, const char* key, int min,
              std::optional<int> fallback = std::nullopt) const {
    const int v = fallback && !node[key] ? *fallback : Get<int>(node, path, key);
    if (v < min) Fail(Join(path, key), std::to_string(v), "must be >= " + std::to_string(min));
    return v;
  }
  YAML::Node Child(const YAML::Node& node, const std::string& path, const char* key) const {
    if (!node[key]) Fail(Join(path, key), "", "missing");
    return node[key];
  }

 private:
  std::string file_;
};

EmbodimentKind ParseKind(const SpecReader& r, const std::string& name) {
  constexpr EmbodimentKind kKinds[] = {EmbodimentKind::kArm, EmbodimentKind::kNavigation,
                                       EmbodimentKind::kVideoOnly, EmbodimentKind::kOther};
  for (EmbodimentKind kind : kKinds)
    if (KindName(kind) == name) return kind;
  r.Fail("kind", name, "unknown kind; known: arm, navigation, video_only, other");
}

void ReadDimensions(const SpecReader& r, const YAML::Node& space, EmbodimentSpec& s) {
  const YAML::Node dims = r.Child(space, "action_space", "dimensions");
  if (!dims.IsSequence() || dims.size() == 0)
    r.Fail("action_space.dimensions", Describe(dims), "must be a non-empty list");
  std::set<std::string> names;
  for (std::size_t i = 0; i < dims.size(); ++i) {
    const std::string path = "action_space.dimensions[" + std::to_string(i) + "]";
    r.CheckMap(dims[i], path, {"name", "unit", "low", "high", "scale", "binary"});
    ActionDimension d;
    d.name = r.Get<std::string>(dims[i], path, "name");
    d.unit = r.Get<std::string>(dims[i], path, "unit");
    d.low = r.Get<double>(dims[i], path, "low");
    d.high = r.Get<double>(dims[i], path, "high");
    d.scale = r.Number(dims[i], path, "scale", false, 1.0);
    d.binary = r.Get<bool>(dims[i], path, "binary", false);
    if (d.name.empty() || !names.insert(d.name).second)
      r.Fail(path + ".name", d.name, "must be non-empty and unique");
    if (!std::isfinite(d.low)) r.Fail(path + ".low", Describe(dims[i]["low"]), "must be finite");
    if (!std::isfinite(d.high) || !(d.low < d.high)) {
      r.Fail(path + ".high", Describe(dims[i]["high"]),
             "must be finite and above low=" + Describe(dims[i]["low"]));
    }
    s.actions.push_back(d);
  }
}

void ReadActionSpace(const SpecReader& r, const YAML::Node& space, EmbodimentSpec& s) {
  const std::string path = "action_space";
  r.CheckMap(space, path,
             {"type", "dimensions", "chunk_size", "actions", "forward_step_m", "turn_deg"});
  s.action_type = r.Get<std::string>(space, path, "type");
  const std::set<std::string> types = {"delta_pose", "delta_position_yaw", "joint_delta",
                                       "velocity", "continuous", "discrete"};
  if (!types.contains(s.action_type))
    r.Fail("action_space.type", s.action_type, "unknown type; known: " + JoinNames(types));
  // Discrete ids are VLN-CE's actions, which only navigation episodes score.
  if (s.discrete() && !s.navigates())
    r.Fail("action_space.type", s.action_type, "discrete actions need kind navigation");
  ReadDimensions(r, space, s);
  s.chunk_size = r.Integer(space, path, "chunk_size", 1);
  s.sim.forward_step_m = r.Number(space, path, "forward_step_m", true, 0.0);
  s.sim.turn_deg = r.Number(space, path, "turn_deg", true, 0.0);
  if (!s.discrete()) {
    if (space["actions"]) r.Fail("action_space.actions", "[...]", "only for a discrete type");
    return;
  }
  // A discrete action space: one dimension holding the id, and one name per id.
  const YAML::Node names = r.Child(space, path, "actions");
  if (!names.IsSequence()) r.Fail("action_space.actions", Describe(names), "must be a list");
  for (std::size_t i = 0; i < names.size(); ++i) {
    const std::string name = Describe(names[i]);
    if (!names[i].IsScalar() || name.empty()) {
      r.Fail("action_space.actions[" + std::to_string(i) + "]", name, "must be a name");
    }
    s.discrete_actions.push_back(name);
  }
  if (s.actions.size() != 1)
    r.Fail("action_space.dimensions", std::to_string(s.actions.size()), "must hold one id");
  const std::string last = std::to_string(static_cast<int>(names.size()) - 1);
  const ActionDimension& id = s.actions[0];
  if (id.low != 0 || id.high != static_cast<double>(names.size()) - 1) {
    const char* key = id.low != 0 ? "low" : "high";
    r.Fail(Join("action_space.dimensions[0]", key), Describe(space["dimensions"][0][key]),
           "ids run 0.." + last + ", one per name in action_space.actions");
  }
}

void ReadCamera(const SpecReader& r, const YAML::Node& node, CameraSpec& c) {
  r.CheckMap(node, "camera", {"name", "width", "height", "hfov_deg", "depth"});
  c.name = r.Get<std::string>(node, "camera", "name");
  if (c.name.empty()) r.Fail("camera.name", "", "must be non-empty");
  c.width = r.Integer(node, "camera", "width", 1);
  c.height = r.Integer(node, "camera", "height", 1);
  c.hfov_deg = r.Number(node, "camera", "hfov_deg", true, 0.0);
  if (c.hfov_deg >= 180) r.Fail("camera.hfov_deg", Describe(node["hfov_deg"]), "must be < 180");
  c.depth = r.Get<bool>(node, "camera", "depth", false);
}

}  // namespace

int EmbodimentSpec::FrameInterval(double window_s) const {
  if (!(window_s > 0) || !std::isfinite(window_s))
    throw core::ConfigError(name, "window_s", std::to_string(window_s), "must be > 0");
  // As the LAM's ClockForEmbodiment: a discrete step has no wall clock and counts as 1 s.
  const double rate = discrete() ? 1.0 : control_rate_hz;
  return std::max(1, static_cast<int>(std::lround(rate * window_s)));
}

std::string KindName(EmbodimentKind kind) {
  switch (kind) {
    case EmbodimentKind::kArm:
      return "arm";
    case EmbodimentKind::kNavigation:
      return "navigation";
    case EmbodimentKind::kVideoOnly:
      return "video_only";
    case EmbodimentKind::kOther:
      return "other";
  }
  return "";
}

std::string EmbodimentsDir() {
  const char* dir = std::getenv("ANYACT_EMBODIMENTS");
  return dir != nullptr && *dir != '\0' ? dir : ANYACT_EMBODIMENTS_SOURCE_DIR;
}

std::vector<std::string> EmbodimentNames() {
  const fs::path dir = EmbodimentsDir();
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    throw core::ConfigError("embodiments", "ANYACT_EMBODIMENTS", dir.string(), "not a folder");
  std::vector<std::string> names;
  for (const fs::directory_entry& e : fs::directory_iterator(dir)) {
    if (e.is_directory() && fs::is_regular_file(e.path() / "spec.yaml"))
      names.push_back(e.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

EmbodimentSpec LoadEmbodimentSpecFile(const std::string& path) {
  if (!fs::is_regular_file(path))
    throw core::ConfigError("embodiment spec", "(file)", path, "no such file");
  const SpecReader r(path);
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    r.Fail("(file)", "line " + std::to_string(e.mark.line + 1), e.msg);
  }
  r.CheckMap(root, "",
             {"name", "kind", "pretraining", "actions_recorded", "joints", "action_space",
              "control_rate_hz", "camera", "proprio_dim", "proprio_axis_angle_at", "max_steps",
              "agent", "success_distance_m"});
  EmbodimentSpec s;
  s.name = r.Get<std::string>(root, "", "name");
  if (s.name.empty()) r.Fail("name", "", "must be non-empty");
  s.id = msg::EmbodimentIdFromName(s.name);
  s.kind = ParseKind(r, r.Get<std::string>(root, "", "kind"));
  s.pretraining = r.Get<bool>(root, "", "pretraining", true);
  s.actions_recorded = r.Get<bool>(root, "", "actions_recorded", true);
  ReadActionSpace(r, r.Child(root, "", "action_space"), s);
  s.control_rate_hz = r.Number(root, "", "control_rate_hz", false);
  ReadCamera(r, r.Child(root, "", "camera"), s.camera);
  s.proprio_dim = r.Integer(root, "", "proprio_dim", 0);
  s.proprio_axis_angle_at = r.Integer(root, "", "proprio_axis_angle_at", -1, -1);
  if (s.proprio_axis_angle_at >= 0 && s.proprio_axis_angle_at > s.proprio_dim - 3)
    r.Fail("proprio_axis_angle_at", std::to_string(s.proprio_axis_angle_at),
           "a triple must fit in proprio_dim " + std::to_string(s.proprio_dim));
  // Simulator facts, optional: the simulators' tests compare them with their constants.
  s.sim.joints = r.Integer(root, "", "joints", 0, 0);
  s.sim.max_steps = r.Integer(root, "", "max_steps", 0, 0);
  if (const YAML::Node agent = root["agent"]) {
    r.CheckMap(agent, "agent", {"radius_m", "eye_height_m"});
    s.sim.agent_radius_m = r.Number(agent, "agent", "radius_m", true, 0.0);
    s.sim.eye_height_m = r.Number(agent, "agent", "eye_height_m", true, 0.0);
  }
  s.sim.success_distance_m = r.Number(root, "", "success_distance_m", true, 0.0);
  return s;
}

EmbodimentSpec LoadEmbodimentSpec(const std::string& name, const std::string& key) {
  const std::vector<std::string> names = EmbodimentNames();
  if (std::find(names.begin(), names.end(), name) == names.end()) {
    throw core::ConfigError(EmbodimentsDir(), key, name,
                            "not an embodiment; known: " + JoinNames(names));
  }
  const std::string file = (fs::path(EmbodimentsDir()) / name / "spec.yaml").string();
  EmbodimentSpec s = LoadEmbodimentSpecFile(file);
  if (s.name != name)
    SpecReader(file).Fail("name", s.name, "must equal its folder's name, " + name);
  return s;
}

}  // namespace anyact::embodiments::sdk
