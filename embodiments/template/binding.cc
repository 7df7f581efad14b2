// This robot's binding (copied from embodiments/template): what a robot's own code is. Replace
// the environment below with your simulator's (or your robot driver's) calls; keep the rules of
// sim_clients/environment.h: Apply clips into the spec's ranges and returns what it executed, Hold
// keeps the robot still, and nothing here uses DDS, threads, locks or clocks.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <random>
#include <span>
#include <string>
#include <vector>

#include "core/error.h"
#include "embodiments/robot_binding.h"

namespace anyact::embodiments::template_robot {
namespace {

struct Marker {
  const char* colour;
  uint8_t r, g, b;
};
constexpr Marker kMarkers[] = {
    {"red", 220, 40, 40}, {"green", 40, 190, 60}, {"blue", 50, 80, 230}, {"yellow", 230, 210, 40}};
constexpr int kTasks = 4;          // task i: reach marker i
constexpr double kHalfSize = 1.0;  // the canvas spans [-1, 1] m on both axes
constexpr double kReached = 0.08;  // metres: success

// The dot's top speed is a norm, which the spec's per-axis ranges cannot state: a command beyond
// it is scaled down, keeping its direction. Apply and the decoded chunks (adapt_chunk) share it.
void LimitSpeed(float& vx, float& vy, double top) {
  const double speed = std::hypot(vx, vy);
  if (speed <= top) return;
  const float scale = static_cast<float>(top / speed);
  vx *= scale, vy *= scale;
}

class DotEnvironment : public sim::Environment {
 public:
  DotEnvironment(const sdk::EmbodimentSpec& spec, int max_steps)
      : spec_(spec), max_steps_(max_steps) {}

  int NumTasks() const override { return kTasks; }

  void Reset(const sim::EpisodeSpec& e) override {
    if (e.task < 0 || e.task >= kTasks)
      throw core::ConfigError(spec_.name, "task", std::to_string(e.task), "must be in 0..3");
    // Every trial >= 0 is its own seeded layout: evaluations use 0..49, demos 1000 on.
    if (e.trial < 0)
      throw core::ConfigError(spec_.name, "trial", std::to_string(e.trial), "must be >= 0");
    std::mt19937 rng(static_cast<uint32_t>(e.trial) * 7919u + 17u);  // the layout of this trial
    std::uniform_real_distribution<double> u(-0.8, 0.8);
    dot_ = {u(rng), u(rng)};
    task_ = e.task;
    steps_ = 0;
    done_ = false;
  }

  void Observe(sim::EnvObservation* out) override {
    const int w = spec_.camera.width, h = spec_.camera.height;
    out->width = w;
    out->height = h;
    out->rgb.assign(size_t(w) * h * 3, 90);  // a grey canvas
    for (int i = 0; i < kTasks; ++i)
      Draw(out, markers_[i], 8, kMarkers[i].r, kMarkers[i].g, kMarkers[i].b);
    Draw(out, dot_, 5, 255, 255, 255);
    out->proprio = {float(dot_[0]), float(dot_[1])};
    out->instruction = std::string("move the dot to the ") + kMarkers[task_].colour + " marker";
  }

  sim::StepResult Apply(std::span<const float> action) override {
    if (done_) return {{}, true};
    if (action.size() != 2 || !std::isfinite(action[0]) || !std::isfinite(action[1])) return Hold();
    std::vector<float> applied(2);
    for (int i = 0; i < 2; ++i)
      applied[i] = std::clamp(action[i], float(spec_.actions[i].low), float(spec_.actions[i].high));
    LimitSpeed(applied[0], applied[1], spec_.actions[0].high);
    for (int i = 0; i < 2; ++i)
      dot_[i] = std::clamp(dot_[i] + applied[i] / spec_.control_rate_hz, -kHalfSize, kHalfSize);
    return Finish(std::move(applied));
  }

  sim::StepResult Hold() override {
    if (done_) return {{}, true};
    return Finish({0, 0});  // standing still is an action of this space
  }

  bool Done() const override { return done_; }

  sim::EpisodeOutcome Outcome() const override {
    return {.success = Distance() < kReached,
            .steps = steps_,
            .task = std::string("reach the ") + kMarkers[task_].colour + " marker",
            .metrics = {{"distance", Distance()}}};
  }

  uint64_t StateHash() const override {
    uint64_t h = 1469598103934665603ull;
    for (double v : dot_) {
      uint64_t bits;
      std::memcpy(&bits, &v, sizeof bits);
      h = (h ^ bits) * 1099511628211ull;
    }
    return h;
  }

  bool ExpertAction(std::vector<float>* action) override {
    // Head for the target at full speed, easing in so as not to overshoot within a step.
    const double dx = markers_[task_][0] - dot_[0], dy = markers_[task_][1] - dot_[1];
    const double top = spec_.actions[0].high;  // m/s
    const double speed =
        std::min(top, Distance() * spec_.control_rate_hz) / std::max(Distance(), 1e-9);
    *action = {float(dx * speed), float(dy * speed)};
    return true;
  }

 private:
  double Distance() const {
    return std::hypot(markers_[task_][0] - dot_[0], markers_[task_][1] - dot_[1]);
  }
  sim::StepResult Finish(std::vector<float> applied) {
    ++steps_;
    done_ = Distance() < kReached || steps_ >= max_steps_;
    return {std::move(applied), done_};
  }
  // A filled square of half-width `r` pixels at position p (metres).
  void Draw(sim::EnvObservation* o, const std::array<double, 2>& p, int r, uint8_t red,
            uint8_t green, uint8_t blue) const {
    const int cx = int((p[0] / kHalfSize * 0.5 + 0.5) * (o->width - 1));
    const int cy = int((0.5 - p[1] / kHalfSize * 0.5) * (o->height - 1));
    for (int y = std::max(0, cy - r); y <= std::min(o->height - 1, cy + r); ++y) {
      for (int x = std::max(0, cx - r); x <= std::min(o->width - 1, cx + r); ++x) {
        uint8_t* px = &o->rgb[(size_t(y) * o->width + x) * 3];
        px[0] = red, px[1] = green, px[2] = blue;
      }
    }
  }

  sdk::EmbodimentSpec spec_;
  int max_steps_;
  // Each colour in its own corner: where to go follows from the instruction alone.
  const std::array<std::array<double, 2>, kTasks> markers_{
      {{-0.6, 0.6}, {0.6, 0.6}, {0.6, -0.6}, {-0.6, -0.6}}};
  std::array<double, 2> dot_{};
  int task_ = 0, steps_ = 0;
  bool done_ = true;
};

}  // namespace
}  // namespace anyact::embodiments::template_robot

ANYACT_ROBOT_BINDING(template) {
  return {.environment = [](const sdk::EmbodimentSpec& spec,
                            const RobotOptions& options) -> std::unique_ptr<sim::Environment> {
            if (!options.suite.empty() && options.suite != "reach")
              throw core::ConfigError("command line", "--suite", options.suite,
                                      spec.name + " has one suite: reach");
            const int max_steps = options.max_steps > 0 ? options.max_steps : spec.sim.max_steps;
            return std::make_unique<template_robot::DotEnvironment>(spec, max_steps);
          },
          // Optional: what the robot does to each decoded chunk before it is ensembled.
          .adapt_chunk =
              [](const sdk::EmbodimentSpec& spec, sdk::ActionChunk& chunk) {
                for (int i = 0; i < chunk.chunk_size; ++i)
                  template_robot::LimitSpeed(chunk.values[size_t(i) * 2],
                                             chunk.values[size_t(i) * 2 + 1], spec.actions[0].high);
              }};
}
