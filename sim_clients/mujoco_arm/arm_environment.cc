#include "sim_clients/mujoco_arm/arm_environment.h"

#include <vector>

#include "core/check.h"
#include "core/error.h"
#include "sim_clients/mujoco_arm/arm_scene.h"
#include "sim_clients/mujoco_arm/offscreen_renderer.h"
#include "sim_clients/mujoco_arm/suites.h"

namespace anyact::sim::arm {
namespace {

constexpr char kSource[] = "arm environment";

class ArmEnvironment : public sim::Environment {
 public:
  ArmEnvironment(const ArmDesign& design, const std::string& suite,
                 const ArmEnvironmentOptions& options)
      : design_(design),
        tasks_(Suite(suite, "suite")),
        options_(options),
        limit_(options.max_steps > 0 ? options.max_steps
                                     : StepLimit(suite, design.control_rate_hz)),
        scenes_(tasks_.size()) {}

  int NumTasks() const override { return static_cast<int>(tasks_.size()); }

  void Reset(const EpisodeSpec& episode) override {
    if (episode.task < 0 || episode.task >= NumTasks()) {
      throw core::ConfigError(kSource, "task", std::to_string(episode.task),
                              "the suite has tasks 0.." + std::to_string(NumTasks() - 1));
    }
    if (episode.trial < 0 || episode.trial >= kInitialStatesPerTask) {
      throw core::ConfigError(kSource, "trial", std::to_string(episode.trial),
                              "initial states are 0.." + std::to_string(kInitialStatesPerTask - 1));
    }
    // Scenes compile MJCF: build each task's once, on first use.
    std::unique_ptr<ArmScene>& scene = scenes_[episode.task];
    if (!scene) scene = std::make_unique<ArmScene>(design_, tasks_[episode.task]);
    scene_ = scene.get();
    task_ = episode.task;
    // As RunExpertEpisode: the initial state, then LIBERO's no-op settle steps, which count
    // toward the step limit.
    scene_->Reset(episode.trial);
    ArmRobot& robot = scene_->robot();
    for (int i = 0; i < kSettleSteps; ++i) (void)robot.Step(robot.NoOp());
    steps_ = kSettleSteps;
    grip_ = robot.NoOp().back();
    previous_ori_.clear();
    success_ = false;
    done_ = steps_ >= limit_;
  }

  void Observe(EnvObservation* out) override {
    ANYACT_CHECK(scene_ != nullptr);  // Reset first
    ArmRobot& robot = scene_->robot();
    // A renderer is made for one model: rebuild it when the task (so the scene) changes, with
    // the old GL context gone first.
    if (!renderer_ || renderer_task_ != task_) {
      renderer_.reset();
      renderer_ = std::make_unique<OffscreenRenderer>(
          robot.model(), RenderParams{options_.image_size, options_.image_size, false});
      renderer_task_ = task_;
    }
    renderer_->Render(robot.model(), robot.data(), design_.camera, &out->rgb);
    out->width = renderer_->width();
    out->height = renderer_->height();
    out->proprio = robot.Proprio();
    out->instruction = scene_->task().instruction;
    out->low_dim = robot.LowDimState();
    KeepQuaternionSide(previous_ori_, &out->low_dim["ee_ori"]);
    previous_ori_ = out->low_dim["ee_ori"];
  }

  StepResult Apply(std::span<const float> action) override {
    if (done_) return {{}, true};
    const std::vector<double> a(action.begin(), action.end());
    std::vector<double> sent;
    // ArmRobot::Step rejects a wrong size or a non-finite value before it moves anything.
    if (!scene_->robot().Step(a, &sent).ok()) return Hold();
    return Finish(sent);
  }

  StepResult Hold() override {
    if (done_) return {{}, true};
    // Zero deltas keep the commanded pose (or joint goals) in every action space; the gripper
    // keeps its last command.
    ArmRobot& robot = scene_->robot();
    std::vector<double> hold(robot.action_dim(), 0.0);
    hold.back() = grip_;
    std::vector<double> sent;
    const bool held = robot.Step(hold, &sent).ok();
    ANYACT_CHECK(held);  // the hold is always of the right size and finite
    return Finish(sent);
  }

  bool Done() const override { return done_; }

  EpisodeOutcome Outcome() const override {
    EpisodeOutcome o;
    if (scene_ == nullptr) return o;
    o.success = success_;
    o.steps = steps_ - kSettleSteps;
    o.task = scene_->task().name;
    o.metrics = {{"sim_steps", static_cast<double>(steps_)}};
    return o;
  }

  uint64_t StateHash() const override { return scene_ ? scene_->StateHash() : 0; }

 private:
  // After one executed control period: count it and check LIBERO's end conditions.
  StepResult Finish(const std::vector<double>& sent) {
    grip_ = sent.back();
    ++steps_;
    success_ = scene_->Success();
    done_ = success_ || steps_ >= limit_;
    return {std::vector<float>(sent.begin(), sent.end()), done_};
  }

  ArmDesign design_;
  const std::vector<TaskSpec>& tasks_;  // Suite()'s, alive for the program
  ArmEnvironmentOptions options_;
  int limit_;
  std::vector<std::unique_ptr<ArmScene>> scenes_;  // by task, built on first use
  std::unique_ptr<OffscreenRenderer> renderer_;
  int renderer_task_ = -1;
  ArmScene* scene_ = nullptr;  // the current episode's, in scenes_
  int task_ = -1;
  int steps_ = 0;                    // settle steps included, as StepLimit counts them
  double grip_ = -1;                 // the last gripper command: -1 open
  std::vector<float> previous_ori_;  // the last observed ee_ori, for a continuous series
  bool success_ = false;
  bool done_ = true;  // no episode before the first Reset
};

}  // namespace

std::unique_ptr<sim::Environment> MakeArmEnvironment(const std::string& embodiment,
                                                     const std::string& suite,
                                                     const ArmEnvironmentOptions& options) {
  const ArmDesign& design = ArmDesignByName(embodiment, "embodiment");
  if (options.image_size <= 0) {
    throw core::ConfigError(kSource, "image_size", std::to_string(options.image_size),
                            "must be positive");
  }
  if (options.max_steps < 0 || (options.max_steps > 0 && options.max_steps <= kSettleSteps)) {
    throw core::ConfigError(
        kSource, "max_steps", std::to_string(options.max_steps),
        "0 (the suite's limit) or more than the " + std::to_string(kSettleSteps) + " settle steps");
  }
  return std::make_unique<ArmEnvironment>(design, suite, options);
}

}  // namespace anyact::sim::arm
