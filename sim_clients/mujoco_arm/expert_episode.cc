#include "sim_clients/mujoco_arm/expert_episode.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "sim_clients/mujoco_arm/scene_xml.h"
#include "sim_clients/mujoco_arm/suites.h"

namespace anyact::sim::arm {
namespace {

void Settle(ArmScene* scene) {
  for (int i = 0; i < kSettleSteps; ++i) {
    (void)scene->robot().Step(scene->robot().NoOp());
  }
}

}  // namespace

EpisodeResult RunExpertEpisode(ArmScene* scene, int index, const ExpertParams& params,
                               const PerturbationParams& perturbation) {
  scene->Reset(index);
  const int limit = StepLimit(scene->task().suite, scene->robot().design().control_rate_hz);
  EpisodeResult r;
  Settle(scene);
  r.steps = kSettleSteps;
  ScriptedExpert expert(scene, params);
  Perturbation perturb(perturbation);
  while (r.steps < limit && !scene->Success()) {
    Action a = expert.Act();
    for (double& v : a) v = std::clamp(v, -1.0, 1.0);  // as Step clips it
    bool perturbed = false;
    const Action executed = perturb.Apply(a, &perturbed);
    std::vector<double> sent;
    if (!scene->robot().Step(executed, &sent).ok()) break;  // an expert bug: stop, count failure
    r.actions.push_back(sent);
    r.labels.push_back(perturbed ? a : sent);
    r.perturbed_steps += perturbed ? 1 : 0;
    ++r.steps;
  }
  r.success = scene->Success();
  r.final_hash = scene->StateHash();
  return r;
}

bool IsNoOp(const Action& a, const Action* previous_kept) {
  double norm = 0;
  for (size_t i = 0; i + 1 < a.size(); ++i) norm += a[i] * a[i];
  if (std::sqrt(norm) >= 1e-4) return false;
  return previous_kept == nullptr || a.back() == previous_kept->back();
}

std::vector<Action> DropNoOps(const std::vector<Action>& actions) {
  std::vector<Action> kept;
  for (const Action& a : actions) {
    if (!IsNoOp(a, kept.empty() ? nullptr : &kept.back())) kept.push_back(a);
  }
  return kept;
}

void DropNoOps(std::vector<Action>* actions, std::vector<Action>* labels) {
  std::vector<Action> kept, kept_labels;
  for (size_t i = 0; i < actions->size(); ++i) {
    if (IsNoOp((*actions)[i], kept.empty() ? nullptr : &kept.back())) continue;
    kept.push_back((*actions)[i]);
    kept_labels.push_back((*labels)[i]);
  }
  *actions = std::move(kept);
  *labels = std::move(kept_labels);
}

learning::Demo ReplayAndRecord(ArmScene* scene, int index, const std::vector<Action>& actions,
                               OffscreenRenderer* renderer, const CameraMotion& camera,
                               const Distractors& distractors, const std::vector<Action>& labels,
                               bool wrist) {
  if (!labels.empty() && labels.size() != actions.size()) {
    throw std::invalid_argument("ReplayAndRecord: one label per action");
  }
  ArmRobot& robot = scene->robot();
  const ArmDesign& design = robot.design();
  scene->Reset(index);
  Settle(scene);
  learning::Demo d;
  d.instruction = scene->task().instruction;
  d.embodiment = design.name;
  d.control_rate_hz = static_cast<float>(design.control_rate_hz);
  d.camera = design.camera;
  d.action_dim = robot.action_dim();
  d.proprio_dim = 8;
  d.attributes = {{"suite", scene->task().suite},
                  {"task_id", std::to_string(scene->task().id)},
                  {"task", scene->task().name},
                  {"init_index", std::to_string(index)},
                  {"actions_used", design.actions_recorded ? "true" : "false"},
                  {"pretraining", design.pretraining ? "true" : "false"},
                  {"camera_motion", std::to_string(camera.amplitude())},
                  {"distractors", std::to_string(distractors.count())},
                  {"distractor_size", std::to_string(distractors.scale())},
                  {"distractor_motion", Distractors::Name(distractors.motion())}};
  std::vector<uint8_t> rgb;
  std::vector<float> previous_ori;
  for (size_t i = 0; i < actions.size(); ++i) {
    const Action& a = actions[i];
    if (renderer) {
      const double t = d.num_steps / static_cast<double>(design.control_rate_hz);
      renderer->Render(robot.model(), robot.data(), design.camera, &rgb, camera.At(t),
                       distractors.At(t));
      d.frames.insert(d.frames.end(), rgb.begin(), rgb.end());
      if (wrist) {  // it rides on the hand: no wandering, the same distractors
        renderer->Render(robot.model(), robot.data(), kWristCamera, &rgb, {}, distractors.At(t));
        std::vector<uint8_t>& view = d.views[kWristCamera];
        view.insert(view.end(), rgb.begin(), rgb.end());
      }
    }
    const std::vector<float> proprio = robot.Proprio();
    d.proprio.insert(d.proprio.end(), proprio.begin(), proprio.end());
    std::map<std::string, std::vector<float>> state = robot.LowDimState();
    KeepQuaternionSide(previous_ori, &state["ee_ori"]);  // nothing to follow at the first step
    previous_ori = state["ee_ori"];
    for (auto& [key, values] : state) {
      learning::LowDimSeries& series = d.low_dim[key];
      series.dim = static_cast<int>(values.size());
      series.values.insert(series.values.end(), values.begin(), values.end());
    }
    for (double v : labels.empty() ? a : labels[i]) d.actions.push_back(static_cast<float>(v));
    ++d.num_steps;
    (void)robot.Step(a);
    if (scene->Success()) break;
  }
  if (renderer) {
    d.height = renderer->height();
    d.width = renderer->width();
  }
  d.success = scene->Success();
  return d;
}

}  // namespace anyact::sim::arm
