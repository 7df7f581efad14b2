// Throughput of the navigation simulator: physics steps, camera frames (with and without
// walkers), geodesic queries, expert episodes and episode generation.
// Run: build/bench/planar_nav_bench

#include <random>

#include <benchmark/benchmark.h>

#include "sim_clients/planar_nav/camera.h"
#include "sim_clients/planar_nav/episodes.h"
#include "sim_clients/planar_nav/expert.h"

namespace anyact::sim::nav {
namespace {

const FloorPlan& Plan() {
  static const FloorPlan plan = GenerateFloorPlan(1003);
  return plan;
}

void BM_PhysicsStep(benchmark::State& state) {
  World world(Plan());
  world.Reset({Plan().rooms[0].bounds.Center(), 0});
  std::mt19937_64 rng(1);
  std::discrete_distribution<int> pick({0, 68, 16, 16});
  for (auto _ : state) benchmark::DoNotOptimize(world.Step(static_cast<Action>(pick(rng))));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_PhysicsStep);

// Arguments: image size, walkers drawn (datagen nav --distractors).
void BM_Render(benchmark::State& state) {
  World world(Plan());
  CameraParams cp;
  cp.width = cp.height = static_cast<int>(state.range(0));
  Camera camera(cp);
  Frame frame;
  const Pose pose{Plan().rooms[0].bounds.Center(), 0.3};
  const Walkers walkers(static_cast<int>(state.range(1)), 5);
  double t = 0;
  for (auto _ : state) {
    camera.Render(world, pose, &frame, walkers.At(t, pose));
    t += 0.2;
    benchmark::DoNotOptimize(frame.rgb.data());
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_Render)->Args({128, 0})->Args({224, 0})->Args({128, 3});

// What an episode costs per step: one action and one 128 px frame.
void BM_StepAndRender128(benchmark::State& state) {
  World world(Plan());
  world.Reset({Plan().rooms[0].bounds.Center(), 0});
  Camera camera;
  Frame frame;
  std::mt19937_64 rng(2);
  std::discrete_distribution<int> pick({0, 68, 16, 16});
  for (auto _ : state) {
    world.Step(static_cast<Action>(pick(rng)));
    camera.Render(world, world.pose(), &frame);
    benchmark::DoNotOptimize(frame.rgb.data());
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_StepAndRender128);

void BM_GeodesicQuery(benchmark::State& state) {
  NavGraph graph(Plan());
  GeodesicField field(graph, Plan().rooms.back().bounds.Center());
  std::mt19937_64 rng(3);
  const Rect b = Plan().bounds;
  for (auto _ : state) {
    const Vec2 p{std::uniform_real_distribution<double>(b.min.x, b.max.x)(rng),
                 std::uniform_real_distribution<double>(b.min.y, b.max.y)(rng)};
    benchmark::DoNotOptimize(field.DistanceFrom(p));
  }
}
BENCHMARK(BM_GeodesicQuery);

// Generating a split of 300 episodes (100 paths, expert included), as `datagen nav-episodes` does.
void BM_GenerateSplit300(benchmark::State& state) {
  SplitSpec spec = DefaultSplits()[2];
  spec.episodes = 300;
  for (auto _ : state) benchmark::DoNotOptimize(GenerateSplit(spec).paths);
  state.SetItemsProcessed(state.iterations() * 300);
}
BENCHMARK(BM_GenerateSplit300)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace anyact::sim::nav

BENCHMARK_MAIN();
