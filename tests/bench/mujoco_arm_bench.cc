// Throughput of the arm simulators per embodiment, in LIBERO-Spatial task 0's scene: physics
// steps, control steps (the action space's controller + one control period of physics), and
// offscreen frames from the embodiment's camera. Run: build/bench/mujoco_arm_bench

#include <memory>

#include <benchmark/benchmark.h>

#include "sim_clients/mujoco_arm/arm_scene.h"
#include "sim_clients/mujoco_arm/offscreen_renderer.h"
#include "sim_clients/mujoco_arm/suites.h"

namespace anyact::sim::arm {
namespace {

const char* kArms[] = {"arm7", "arm6", "arm5", "hand"};

std::unique_ptr<ArmScene> MakeScene(benchmark::State& state) {
  const char* name = kArms[state.range(0)];
  state.SetLabel(name);
  auto scene = std::make_unique<ArmScene>(ArmDesignByName(name), Task("spatial", 0));
  scene->Reset(0);
  for (int i = 0; i < kSettleSteps; ++i) (void)scene->robot().Step(scene->robot().NoOp());
  return scene;
}

void BM_PhysicsStep(benchmark::State& state) {
  auto owned = MakeScene(state);
  ArmScene& scene = *owned;
  for (auto _ : state) mj_step(scene.robot().model(), scene.robot().data());
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_PhysicsStep)->DenseRange(0, 3);

void BM_ControlStep(benchmark::State& state) {
  auto owned = MakeScene(state);
  ArmScene& scene = *owned;
  ArmRobot& robot = scene.robot();
  const Pose3 home = robot.GripperPose();
  int i = 0;
  for (auto _ : state) {
    // Back and forth 10 cm along y, so the controller always has work.
    const double y = (i++ / 20) % 2 ? 0.05 : -0.05;
    auto a = robot.ActionToward({home.position[0], y, home.position[2]}, 0, -1, 0.01);
    benchmark::DoNotOptimize(robot.Step(a));
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["control_hz"] = robot.design().control_rate_hz;
}
BENCHMARK(BM_ControlStep)->DenseRange(0, 3);

void BM_Render(benchmark::State& state) {
  auto owned = MakeScene(state);
  ArmScene& scene = *owned;
  const int size = static_cast<int>(state.range(1));
  OffscreenRenderer renderer(scene.robot().model(), {size, size, state.range(2) != 0});
  std::vector<uint8_t> rgb;
  const std::string camera = scene.robot().design().camera;
  for (auto _ : state) {
    renderer.Render(scene.robot().model(), scene.robot().data(), camera, &rgb);
    benchmark::DoNotOptimize(rgb.data());
  }
  state.SetItemsProcessed(state.iterations());
}
// llvmpipe renders on its own threads: wall time is the cost.
BENCHMARK(BM_Render)
    ->ArgsProduct({{0, 1, 2, 3}, {128}, {0}})
    ->Args({0, 224, 0})
    ->Args({0, 128, 1})
    ->UseRealTime();

}  // namespace
}  // namespace anyact::sim::arm

BENCHMARK_MAIN();
