// The embodiment specs: every robot's spec.yaml loads and agrees with its simulator, and a bad
// spec fails naming the file, the key and the value.

#include "embodiments/sdk/embodiment_spec.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <set>
#include <tuple>

#include "core/error.h"
#include "sim_clients/mujoco_arm/arm_design.h"
#include "sim_clients/planar_nav/camera.h"
#include "sim_clients/planar_nav/evaluate.h"
#include "sim_clients/planar_nav/metrics.h"
#include "sim_clients/planar_nav/world.h"
#include "transport/messages.h"

namespace anyact::embodiments::sdk {
namespace {

namespace fs = std::filesystem;

// The message of the core::ConfigError that f throws, or "no error".
std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const core::ConfigError& e) {
    return e.what();
  }
  return "no error";
}

// Each test starts from the source tree's specs, whatever the caller's environment says.
class EmbodimentSpecTest : public ::testing::Test {
 protected:
  void SetUp() override { unsetenv("ANYACT_EMBODIMENTS"); }
  void TearDown() override { unsetenv("ANYACT_EMBODIMENTS"); }
};

TEST_F(EmbodimentSpecTest, EveryRobotLoadsWithItsOwnId) {
  EXPECT_EQ(EmbodimentsDir(), std::string(ANYACT_SOURCE_DIR) + "/embodiments");
  const std::vector<std::string> names = EmbodimentNames();
  for (const char* robot : {"arm5", "arm6", "arm7", "hand", "planar_nav"})
    EXPECT_NE(std::find(names.begin(), names.end(), robot), names.end()) << robot;
  EXPECT_TRUE(std::is_sorted(names.begin(), names.end()));
  EXPECT_EQ(std::find(names.begin(), names.end(), "sdk"), names.end());  // no spec.yaml there
  std::set<uint32_t> ids;
  for (const std::string& name : names) {
    const EmbodimentSpec spec = LoadEmbodimentSpec(name);
    EXPECT_EQ(spec.name, name);
    EXPECT_EQ(spec.id, msg::EmbodimentIdFromName(name)) << name;
    EXPECT_NE(spec.id, 0u) << name;
    ids.insert(spec.id);
  }
  EXPECT_EQ(ids.size(), names.size()) << "two robots share an id";
}

TEST_F(EmbodimentSpecTest, ChunksAndProprioAsUniVla) {
  // About 0.6 s of steps for the arms; UniVLA's R2R head predicts 4 navigation steps.
  const std::vector<std::pair<std::string, int>> chunks = {
      {"arm7", 12}, {"arm6", 6}, {"arm5", 8}, {"hand", 12}, {"planar_nav", 4}};
  for (const auto& [name, chunk] : chunks) {
    const EmbodimentSpec spec = LoadEmbodimentSpec(name);
    EXPECT_EQ(spec.chunk_size, chunk) << name;
    EXPECT_EQ(spec.proprio_dim, spec.discrete() ? 0 : 8) << name;
    EXPECT_EQ(spec.proprio_axis_angle_at, spec.discrete() ? -1 : 3) << name;
    EXPECT_EQ(spec.camera.width, 128) << name;
    EXPECT_EQ(spec.camera.height, 128) << name;
    // The gripper, the arms' last dimension, is two-state; nothing else is.
    for (size_t i = 0; i < spec.actions.size(); ++i)
      EXPECT_EQ(spec.actions[i].binary, !spec.discrete() && i + 1 == spec.actions.size())
          << name << " " << spec.actions[i].name;
  }
}

TEST_F(EmbodimentSpecTest, ArmSpecsMatchTheirDesigns) {
  for (const sim::arm::ArmDesign& d : sim::arm::ArmDesigns()) {
    const EmbodimentSpec spec = LoadEmbodimentSpec(d.name);
    EXPECT_EQ(spec.kind, d.actions_recorded ? EmbodimentKind::kArm : EmbodimentKind::kVideoOnly)
        << d.name;
    EXPECT_EQ(spec.sim.joints, static_cast<int>(d.joints.size())) << d.name;
    EXPECT_EQ(spec.action_dim(), sim::arm::ActionDim(d)) << d.name;
    EXPECT_DOUBLE_EQ(spec.control_rate_hz, d.control_rate_hz) << d.name;
    EXPECT_EQ(spec.camera.name, d.camera) << d.name;
    EXPECT_EQ(spec.pretraining, d.pretraining) << d.name;
    EXPECT_EQ(spec.actions_recorded, d.actions_recorded) << d.name;
    const bool joints = d.action_space == sim::arm::ActionSpace::kJointDelta;
    EXPECT_EQ(spec.action_type, d.action_space == sim::arm::ActionSpace::kDeltaPose ? "delta_pose"
                                : joints                                            ? "joint_delta"
                                         : "delta_position_yaw")
        << d.name;
    // Every dimension but the gripper (the last) moves by its scale per unit command.
    ASSERT_FALSE(spec.actions.empty()) << d.name;
    EXPECT_EQ(spec.actions.back().name, "gripper") << d.name;
    for (int i = 0; i + 1 < spec.action_dim(); ++i) {
      const ActionDimension& a = spec.actions[i];
      const double scale = joints ? d.joint_scale : i < 3 ? d.position_scale : d.rotation_scale;
      EXPECT_DOUBLE_EQ(a.scale, scale) << d.name << " " << a.name;
      EXPECT_EQ(a.unit, joints || i >= 3 ? "rad" : "m") << d.name << " " << a.name;
      EXPECT_EQ(a.low, -1) << d.name << " " << a.name;  // ArmRobot clips commands to [-1, 1]
      EXPECT_EQ(a.high, 1) << d.name << " " << a.name;
    }
  }
}

TEST_F(EmbodimentSpecTest, PlanarNavMatchesTheSimulator) {
  const EmbodimentSpec spec = LoadEmbodimentSpec("planar_nav");
  EXPECT_EQ(spec.kind, EmbodimentKind::kNavigation);
  EXPECT_TRUE(spec.discrete());
  EXPECT_EQ(spec.action_type, "discrete");
  ASSERT_EQ(spec.action_dim(), 1);
  EXPECT_EQ(spec.actions[0].name, "action");
  EXPECT_EQ(spec.actions[0].unit, "id");
  EXPECT_EQ(spec.actions[0].low, 0);
  const int num_actions = static_cast<int>(sim::nav::Action::kTurnRight) + 1;
  EXPECT_EQ(spec.actions[0].high, num_actions - 1);
  EXPECT_EQ(spec.discrete_actions,
            (std::vector<std::string>{"STOP", "MOVE_FORWARD", "TURN_LEFT", "TURN_RIGHT"}));
  EXPECT_EQ(static_cast<int>(sim::nav::Action::kMoveForward), 1);
  EXPECT_DOUBLE_EQ(spec.control_rate_hz, sim::nav::kControlRateHz);
  const sim::nav::WorldParams world;
  EXPECT_DOUBLE_EQ(spec.sim.forward_step_m, world.forward_step);
  EXPECT_DOUBLE_EQ(spec.sim.turn_deg, world.turn_angle);
  EXPECT_DOUBLE_EQ(spec.sim.agent_radius_m, world.agent_radius);
  const sim::nav::CameraParams camera;
  EXPECT_DOUBLE_EQ(spec.camera.hfov_deg, camera.hfov_deg);
  EXPECT_EQ(spec.camera.width, camera.width);
  EXPECT_EQ(spec.camera.height, camera.height);
  EXPECT_EQ(spec.camera.depth, camera.depth);
  EXPECT_DOUBLE_EQ(spec.sim.eye_height_m, camera.eye_height);
  EXPECT_EQ(spec.sim.max_steps, sim::nav::EvalParams{}.max_steps);
  EXPECT_DOUBLE_EQ(spec.sim.success_distance_m, sim::nav::MetricsParams{}.success_distance);
}

TEST_F(EmbodimentSpecTest, FrameIntervalAsTheLam) {
  // learning/lam/frame_pairs.cc: round(window_s * rate), the rate 1 step/s for planar_nav.
  const std::vector<std::pair<std::string, int>> one_second = {
      {"arm7", 20}, {"arm6", 10}, {"arm5", 13}, {"hand", 20}, {"planar_nav", 1}};
  for (const auto& [name, k] : one_second) {
    const EmbodimentSpec spec = LoadEmbodimentSpec(name);
    EXPECT_EQ(spec.FrameInterval(), k) << name;
    EXPECT_EQ(spec.FrameInterval(0.01), 1) << name;  // never 0
  }
  EXPECT_EQ(LoadEmbodimentSpec("arm7").FrameInterval(0.5), 10);
  EXPECT_NE(ErrorOf([] { LoadEmbodimentSpec("arm7").FrameInterval(0); }).find("window_s=0"),
            std::string::npos);
}

// Bad specs, written into a temporary embodiments folder.
constexpr char kArm[] = R"(name: bot
kind: arm
action_space:
  type: delta_position_yaw
  dimensions:
    - {name: dx, unit: m, low: -1, high: 1, scale: 0.05}
    - {name: dy, unit: m, low: -1, high: 1, scale: 0.05}
    - {name: dz, unit: m, low: -1, high: 1, scale: 0.05}
    - {name: dyaw, unit: rad, low: -1, high: 1, scale: 0.5}
    - {name: gripper, unit: "1", low: -1, high: 1}
  chunk_size: 6
control_rate_hz: 10
camera: {name: front, width: 64, height: 48}
proprio_dim: 8
)";
constexpr char kNav[] = R"(name: bot
kind: navigation
action_space:
  type: discrete
  dimensions: [{name: action, unit: id, low: 0, high: 2}]
  actions: [STOP, FORWARD, TURN]
  chunk_size: 4
control_rate_hz: 5
camera: {name: eye, width: 64, height: 64, hfov_deg: 90}
proprio_dim: 0
)";

class BadSpecTest : public EmbodimentSpecTest {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("embodiment_spec_test_" + std::to_string(getpid()));
    fs::create_directories(dir_ / "sdk");  // a folder without spec.yaml is not a robot
    setenv("ANYACT_EMBODIMENTS", dir_.c_str(), 1);
  }
  void TearDown() override {
    EmbodimentSpecTest::TearDown();
    fs::remove_all(dir_);
  }
  // Writes `text` with `from` replaced by `to` as <robot>/spec.yaml; returns the load's error.
  std::string Error(std::string text, const std::string& from, const std::string& to,
                    const std::string& robot = "bot") {
    const size_t at = text.find(from);
    if (at == std::string::npos) return "test bug: no '" + from + "' in the spec";
    text.replace(at, from.size(), to);
    fs::create_directories(dir_ / robot);
    std::ofstream(dir_ / robot / "spec.yaml") << text;
    return ErrorOf([&] { LoadEmbodimentSpec(robot); });
  }
  fs::path dir_;
};

TEST_F(BadSpecTest, GoodSpecsLoad) {
  EXPECT_EQ(Error(kArm, "bot", "bot"), "no error");
  EXPECT_EQ(Error(kNav, "bot", "nav", "nav"), "no error");
  EXPECT_EQ(EmbodimentNames(), (std::vector<std::string>{"bot", "nav"}));
  EXPECT_EQ(LoadEmbodimentSpec("bot").camera.width, 64);
  EXPECT_EQ(LoadEmbodimentSpec("nav").discrete_actions.size(), 3u);
}

TEST_F(BadSpecTest, ErrorsNameFileKeyAndValue) {
  const std::string file = (dir_ / "bot" / "spec.yaml").string();
  const std::vector<std::tuple<std::string, std::string, std::string>> cases = {
      // {replaced, replacement, expected in the message}
      {"control_rate_hz: 10", "control_rate: 10", "control_rate=10: unknown key"},
      {"width: 64", "widht: 64", "camera.widht=64: unknown key"},
      {"scale: 0.5}", "scale: 0.5, limit: 2}", "action_space.dimensions[3].limit=2: unknown"},
      {"  chunk_size: 6\n", "", "action_space.chunk_size='': missing"},
      {"proprio_dim: 8\n", "", "proprio_dim='': missing"},
      {"proprio_dim: 8\n", "proprio_dim: 8\nproprio_axis_angle_at: 6\n",
       "proprio_axis_angle_at=6: a triple must fit in proprio_dim 8"},
      {"proprio_dim: 8\n", "proprio_dim: 8\nproprio_axis_angle_at: -2\n",
       "proprio_axis_angle_at=-2: must be >= -1"},
      {"unit: rad, ", "", "action_space.dimensions[3].unit='': missing"},
      {"high: 1}\n  chunk", "high: 1, binary: maybe}\n  chunk",
       "action_space.dimensions[4].binary=maybe: must be"},
      {"chunk_size: 6", "chunk_size: six", "action_space.chunk_size=six: must be an integer"},
      {"chunk_size: 6", "chunk_size: 0", "action_space.chunk_size=0: must be >= 1"},
      {"control_rate_hz: 10", "control_rate_hz: 0", "control_rate_hz=0: must be > 0"},
      {"control_rate_hz: 10", "control_rate_hz: fast", "control_rate_hz=fast: must be a number"},
      {"width: 64", "width: 0", "camera.width=0: must be >= 1"},
      {"height: 48", "height: -1", "camera.height=-1: must be >= 1"},
      {"dz, unit: m, low: -1, high: 1", "dz, unit: m, low: 1, high: 1",
       "action_space.dimensions[2].high=1: must be finite and above low=1"},
      {"scale: 0.05}\n    - {name: dz", "scale: 0}\n    - {name: dz",
       "action_space.dimensions[1].scale=0: must be > 0"},
      {"name: dy", "name: dx", "action_space.dimensions[1].name=dx: must be non-empty and unique"},
      {"kind: arm", "kind: humanoid", "kind=humanoid: unknown kind"},
      {"type: delta_position_yaw", "type: discrete",
       "action_space.type=discrete: discrete actions need kind navigation"},
      {"type: delta_position_yaw", "type: delta_yaw", "action_space.type=delta_yaw: unknown type"},
      {"name: bot", "name: robot", "name=robot: must equal its folder's name, bot"},
      {"camera: {name: front, width: 64, height: 48}", "camera: [front, 64, 48]",
       "camera=[...]: must be a map"},
  };
  for (const auto& [from, to, expected] : cases) {
    const std::string error = Error(kArm, from, to);
    EXPECT_NE(error.find(file + ": " + expected), std::string::npos)
        << "'" << from << "' -> '" << to << "' gave: " << error;
  }
}

TEST_F(BadSpecTest, DiscreteIdsMatchTheActionNames) {
  const std::string file = (dir_ / "bot" / "spec.yaml").string();
  EXPECT_NE(Error(kNav, "high: 2", "high: 3").find(file + ": action_space.dimensions[0].high=3"),
            std::string::npos);
  EXPECT_NE(Error(kNav, "  actions: [STOP, FORWARD, TURN]\n", "").find("action_space.actions"),
            std::string::npos);
  EXPECT_NE(Error(kArm, "  chunk_size", "  actions: [A]\n  chunk_size")
                .find("action_space.actions=[...]: only for a discrete type"),
            std::string::npos);
}

TEST_F(BadSpecTest, UnknownRobotListsTheKnownOnes) {
  ASSERT_EQ(Error(kArm, "bot", "bot"), "no error");
  ASSERT_EQ(Error(kNav, "bot", "nav", "nav"), "no error");
  const std::string error = ErrorOf([] { LoadEmbodimentSpec("arm8"); });
  EXPECT_NE(error.find("--embodiment=arm8: not an embodiment; known: bot, nav"), std::string::npos)
      << error;
  EXPECT_NE(ErrorOf([] { LoadEmbodimentSpec("sdk", "embodiment"); }).find("embodiment=sdk"),
            std::string::npos);
}

TEST_F(BadSpecTest, MissingFileAndFolderAreNamed) {
  const std::string missing = (dir_ / "none" / "spec.yaml").string();
  EXPECT_NE(ErrorOf([&] { LoadEmbodimentSpecFile(missing); }).find(missing + ": no such file"),
            std::string::npos);
  setenv("ANYACT_EMBODIMENTS", (dir_ / "none").c_str(), 1);
  EXPECT_NE(
      ErrorOf([] { EmbodimentNames(); }).find("ANYACT_EMBODIMENTS=" + (dir_ / "none").string()),
      std::string::npos);
}

}  // namespace
}  // namespace anyact::embodiments::sdk
