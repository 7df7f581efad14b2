#pragma once
// An embodiment's facts, from its one home: embodiments/<robot>/spec.yaml. Loaded once per process
// and passed down; the simulator bindings, datasets, decoders, the wire and the tools read these
// fields rather than restating them.
//
//   const EmbodimentSpec spec = LoadEmbodimentSpec("arm7");   // embodiments/arm7/spec.yaml
//   spec.id;  spec.action_dim();  spec.chunk_size;  spec.camera.width;

#include <cstdint>
#include <string>
#include <vector>

namespace anyact::embodiments::sdk {

// What a robot is, which decides its episodes: arm suites (tasks x initial states), navigation
// splits (episodes scored by VLN-CE's metrics), video only (nothing to run), or other (a robot of
// its own binding, with tasks x trials as arms have).
enum class EmbodimentKind { kArm, kNavigation, kVideoOnly, kOther };

// One dimension of the action space: its name, unit and the range of its command value.
struct ActionDimension {
  std::string name;           // e.g. "dx", "gripper", "action"
  std::string unit;           // e.g. "m", "rad", "1" (normalised), "id"
  double low = -1, high = 1;  // command range; a discrete action's ids are low..high
  double scale = 1;           // physical units per command unit (m or rad per unit); 1 if none
  bool binary = false;        // two-state (a gripper): executed as low or high, never between
};

struct CameraSpec {
  std::string name;
  int width = 128, height = 128;  // pixels
  double hfov_deg = 0;            // 0 where the simulator's camera sets it (arms)
  bool depth = false;             // also renders depth (navigation's camera can)
};

// Simulator facts the spec also states, 0 where a kind has none; tests hold the simulators to them.
struct SimulatorSpec {
  int joints = 0;                 // arms: joints moved by the action (hand: 3 slides and a hinge)
  int max_steps = 0;              // navigation: an episode ends after this many actions
  double forward_step_m = 0;      // navigation: MOVE_FORWARD's step
  double turn_deg = 0;            // navigation: TURN_LEFT's and TURN_RIGHT's angle
  double agent_radius_m = 0;      // navigation: the agent's disc
  double eye_height_m = 0;        // navigation: the camera above the floor
  double success_distance_m = 0;  // navigation: STOP this close to the goal succeeds
};

struct EmbodimentSpec {
  std::string name;
  uint32_t id = 0;  // on the wire: msg::EmbodimentIdFromName(name), never 0
  EmbodimentKind kind = EmbodimentKind::kArm;
  // "delta_pose", "delta_position_yaw", "joint_delta", "velocity", "continuous" (any other
  // continuous command) or "discrete"
  std::string action_type;
  std::vector<ActionDimension> actions;
  std::vector<std::string> discrete_actions;  // navigation: names of ids 0..n-1
  int chunk_size = 1;                         // actions the decoder predicts per reply
  double control_rate_hz = 0;
  CameraSpec camera;
  int proprio_dim = 0;
  // Where an axis-angle triple starts in the proprioception (-1: none). Near a half turn it flips
  // sign, so decoders read it as a rotation matrix instead.
  int proprio_axis_angle_at = -1;
  bool pretraining = true;       // used to pretrain the generalist (false: held out)
  bool actions_recorded = true;  // false: its demos are videos without usable actions
  SimulatorSpec sim;
  int action_dim() const { return static_cast<int>(actions.size()); }
  // One action id per step (navigation's STOP/FORWARD/TURN), not continuous values.
  bool discrete() const { return action_type == "discrete"; }
  // Runs navigation episodes (a split, `--nav`), whatever its action space.
  bool navigates() const { return kind == EmbodimentKind::kNavigation; }
  // The LAM's frame interval for this robot: about one second of its frames, at least 1 (as
  // learning/lam/frame_pairs.cc: a discrete step counts as 1 s, so 1 at the default window).
  int FrameInterval(double window_s = 1.0) const;
};

// The folder holding one folder per robot: $ANYACT_EMBODIMENTS if set, else the source tree's.
std::string EmbodimentsDir();
// Names of every folder under EmbodimentsDir() with a spec.yaml, sorted.
std::vector<std::string> EmbodimentNames();
// Throws core::ConfigError naming the file, key and value for a missing or malformed spec (also
// when its `name` is not its folder's), and naming `key` and the known names for an unknown robot.
EmbodimentSpec LoadEmbodimentSpec(const std::string& name, const std::string& key = "--embodiment");
// One file, wherever it is: every check of LoadEmbodimentSpec except the folder name.
EmbodimentSpec LoadEmbodimentSpecFile(const std::string& path);
std::string KindName(EmbodimentKind kind);

}  // namespace anyact::embodiments::sdk
