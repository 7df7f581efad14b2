// Throughput of the MuJoCo arm: physics steps, control steps (IK + 25 physics steps at 20 Hz)
// and offscreen frames on the CPU. Run: build/bench/mujoco_arm_bench

#include <benchmark/benchmark.h>

#include "sim_clients/mujoco_arm/arm_robot.h"
#include "sim_clients/mujoco_arm/ik_controller.h"
#include "sim_clients/mujoco_arm/mujoco_model.h"
#include "sim_clients/mujoco_arm/offscreen_renderer.h"

namespace anyact::sim::arm {
namespace {

const std::vector<std::string> kJoints = {"j1", "j2", "j3", "j4", "j5", "j6", "j7"};

struct Scene {
  Scene()
      : robot(ArmDesignByName("arm7"),
              "<body pos='0.05 0.1 0.03'><freejoint/><geom type='box' "
              "size='0.03 0.03 0.03' rgba='0.9 0.1 0.1 1'/></body>"),
        model(robot.model()),
        data(robot.data()) {}
  ArmRobot robot;
  const mjModel* model;
  mjData* data;
};

void BM_PhysicsStep(benchmark::State& state) {
  Scene s;
  for (auto _ : state) mj_step(s.model, s.data);
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_PhysicsStep);

void BM_ControlStep20Hz(benchmark::State& state) {
  Scene s;
  IkController ik(s.model, "grip", kJoints);
  Pose3 target = ik.SitePose(s.data);
  target.position[0] += 0.05;
  for (auto _ : state) {
    ik.Solve(s.data, target, s.data);
    for (int i = 0; i < 25; ++i) mj_step(s.model, s.data);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_ControlStep20Hz);

void BM_Render(benchmark::State& state) {
  Scene s;
  const int size = static_cast<int>(state.range(0));
  OffscreenRenderer renderer(s.model, {size, size, state.range(1) != 0});
  std::vector<uint8_t> rgb;
  for (auto _ : state) {
    renderer.Render(s.model, s.data, "agentview", &rgb);
    benchmark::DoNotOptimize(rgb.data());
  }
  state.SetItemsProcessed(state.iterations());
}
// llvmpipe renders on its own threads: wall time is the cost.
BENCHMARK(BM_Render)->Args({128, 0})->Args({224, 0})->Args({128, 1})->UseRealTime();

}  // namespace
}  // namespace anyact::sim::arm

BENCHMARK_MAIN();
