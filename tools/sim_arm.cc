// anyact sim arm: one task's scene on one embodiment, as a picture of the initial state or a
// video of the scripted expert's rollout.

#include <cstdio>
#include <memory>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "core/error.h"
#include "sim_clients/mujoco_arm/expert_episode.h"
#include "sim_clients/mujoco_arm/suites.h"
#include "tools/arm_options.h"
#include "tools/output_paths.h"
#include "tools/verbs.h"

namespace anyact::tools {
namespace {

namespace arm = anyact::sim::arm;

struct SimArmOptions {
  ArmTaskOptions task;
  int init = 0;
  std::string render = "arm.png";
  int size = 224;
  bool shadows = true;
  int sheet = 0;              // > 0: a contact sheet of that many frames of the expert's rollout
  bool all_suites = false;    // the task's initial state in every suite, side by side
  FrameMotionOptions motion;  // drawn into the rollout's frames
  uint64_t seed = 1;          // of the motion's draws
  bool wrist = false;         // through the hand's camera instead of the embodiment's
};

cv::Mat ToBgr(const std::vector<uint8_t>& rgb, int size) {
  cv::Mat image(size, size, CV_8UC3, const_cast<uint8_t*>(rgb.data()));
  cv::Mat bgr;
  cv::cvtColor(image, bgr, cv::COLOR_RGB2BGR);
  return bgr;
}

int Run(const SimArmOptions& o) {
  CheckImageSize(o.size, "sim arm");
  CheckOutputFile("sim arm", "--render", o.render, {".png", ".mp4"});
  const arm::ArmDesign& design = arm::ArmDesignByName(o.task.embodiment);
  const std::string view = o.wrist ? arm::kWristCamera : design.camera;
  if (o.all_suites) {
    std::vector<cv::Mat> views;
    std::vector<uint8_t> rgb;
    for (const std::string& suite : arm::SuiteNames()) {
      arm::ArmScene scene(design, arm::Task(suite, o.task.task));
      arm::OffscreenRenderer renderer(scene.robot().model(), {o.size, o.size, o.shadows});
      scene.Reset(o.init);
      for (int i = 0; i < arm::kSettleSteps; ++i) (void)scene.robot().Step(scene.robot().NoOp());
      renderer.Render(scene.robot().model(), scene.robot().data(), view, &rgb);
      views.push_back(ToBgr(rgb, o.size));
    }
    cv::Mat row;
    cv::hconcat(views, row);
    if (!cv::imwrite(o.render, row)) throw core::RuntimeError("cannot write " + o.render);
    std::printf("wrote task %d of spatial, object, goal and long on %s to %s\n", o.task.task,
                design.name.c_str(), o.render.c_str());
    return 0;
  }
  const arm::TaskSpec& task = arm::Task(o.task.suite, o.task.task);
  if (o.init < 0 || o.init >= arm::kInitialStatesPerTask) {
    throw core::ConfigError("sim arm", "--init", std::to_string(o.init), "must be in 0..49");
  }
  arm::ArmScene scene(design, task);
  arm::OffscreenRenderer renderer(scene.robot().model(), {o.size, o.size, o.shadows});
  std::printf("%s %s task %d (%s): %s\n", design.name.c_str(), task.suite.c_str(), task.id,
              task.name.c_str(), task.instruction.c_str());
  std::vector<uint8_t> rgb;
  const bool video = o.render.size() > 4 && o.render.substr(o.render.size() - 4) == ".mp4";
  if (!video && o.sheet == 0) {
    scene.Reset(o.init);
    for (int i = 0; i < arm::kSettleSteps; ++i) (void)scene.robot().Step(scene.robot().NoOp());
    renderer.Render(scene.robot().model(), scene.robot().data(), view, &rgb);
    if (!cv::imwrite(o.render, ToBgr(rgb, o.size))) {
      throw core::RuntimeError("cannot write " + o.render);
    }
    std::printf("wrote the initial state %d to %s\n", o.init, o.render.c_str());
    return 0;
  }
  const arm::EpisodeResult r = arm::RunExpertEpisode(&scene, o.init);
  // Replay the expert's actions with the camera on (the same physics, step for step).
  cv::VideoWriter writer;
  if (video && !writer.open(o.render, cv::VideoWriter::fourcc('m', 'p', '4', 'v'),
                            design.control_rate_hz, cv::Size(o.size, o.size))) {
    throw core::RuntimeError("cannot open video " + o.render);
  }
  std::vector<cv::Mat> frames;
  const arm::CameraMotion camera(o.motion.camera_motion, o.seed);
  const arm::Distractors distractors = MakeDistractors(o.motion, o.seed);
  scene.Reset(o.init);
  for (int i = 0; i < arm::kSettleSteps; ++i) (void)scene.robot().Step(scene.robot().NoOp());
  for (size_t t = 0; t <= r.actions.size(); ++t) {
    const double seconds = static_cast<double>(t) / design.control_rate_hz;
    // The wrist camera rides on the hand: only the embodiment's camera wanders.
    renderer.Render(scene.robot().model(), scene.robot().data(), view, &rgb,
                    o.wrist ? arm::CameraOffset{} : camera.At(seconds), distractors.At(seconds));
    if (video) writer.write(ToBgr(rgb, o.size));
    const size_t n = r.actions.size() + 1;
    if (!video && (t * o.sheet) / n != ((t + 1) * o.sheet) / n)
      frames.push_back(ToBgr(rgb, o.size));
    if (t < r.actions.size()) (void)scene.robot().Step(r.actions[t]);
  }
  if (!video) {
    // Two rows of frames, left to right in time.
    const int cols = (static_cast<int>(frames.size()) + 1) / 2;
    cv::Mat sheet(2 * o.size, cols * o.size, CV_8UC3, cv::Scalar(0, 0, 0));
    for (size_t i = 0; i < frames.size(); ++i) {
      frames[i].copyTo(sheet(cv::Rect((i % cols) * o.size, (i / cols) * o.size, o.size, o.size)));
    }
    if (!cv::imwrite(o.render, sheet)) throw core::RuntimeError("cannot write " + o.render);
  }
  std::printf("expert %s in %d steps (limit %d); wrote %zu frames to %s\n",
              r.success ? "succeeded" : "failed", r.steps,
              arm::StepLimit(task.suite, design.control_rate_hz), r.actions.size() + 1,
              o.render.c_str());
  return r.success ? 0 : 3;
}

}  // namespace

void RegisterSimArm(CLI::App* sim) {
  auto* sub = sim->add_subcommand("arm", "A task's scene on an arm: its start, or the expert");
  auto o = std::make_shared<SimArmOptions>();
  AddArmTaskOptions(sub, &o->task);
  sub->add_option("--init", o->init, "initial state, 0..49")->capture_default_str();
  sub->add_option("--render", o->render, "output .png (initial state) or .mp4 (expert rollout)")
      ->capture_default_str();
  sub->add_option("--size", o->size, "image size in pixels")->capture_default_str();
  sub->add_flag("--shadows,!--no-shadows", o->shadows, "render with shadows (default) or not");
  sub->add_option("--sheet", o->sheet, "with a .png: that many frames of the expert's rollout")
      ->check(CLI::Range(1, 1000));
  sub->add_flag("--wrist", o->wrist, "through the camera on the hand (wristview)");
  sub->add_flag("--all-suites", o->all_suites, "the task's start in all four suites, side by side");
  AddFrameMotionOptions(sub, &o->motion);
  sub->add_option("--seed", o->seed, "seed of the camera's and the distractors' paths")
      ->capture_default_str();
  SetAction(sub, [o] { return Run(*o); });
}

}  // namespace anyact::tools
