// Inference cost of the models a server and its clients run, at the shipped sizes (seeded
// weights: the cost does not depend on their values): the backbone on one 128 px frame, the
// policy's greedy generation at batch 1, 4, 8 and 16, and each robot's decoder on one reply.
// One thread, the server's default, and the allocator settings every anyact verb runs with.
// Run: build/bench/policy_bench

#include <benchmark/benchmark.h>

#include "core/allocator.h"
#include "embodiments/sdk/embodiment_spec.h"
#include "learning/decoders/latent_decoder.h"
#include "learning/lam/patch_backbone.h"
#include "learning/lam/torch_threads.h"
#include "learning/policy/latent_policy.h"

namespace anyact::learning {
namespace {

void OneThread() { lam::UseThreadsFor(lam::ComputePhase::kTransformer, 1); }

void BM_Backbone(benchmark::State& state) {
  OneThread();
  torch::manual_seed(1);
  lam::PatchEncoder encoder(lam::PatchBackboneOptions{});
  const std::unique_ptr<lam::Backbone> b = lam::MakeBackbone(encoder);
  const torch::Tensor frames = torch::rand({state.range(0), 3, 128, 128});
  for (auto _ : state) benchmark::DoNotOptimize(b->Encode(frames));
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_Backbone)->Arg(1)->Arg(16)->Unit(benchmark::kMillisecond);

void BM_PolicyGenerate(benchmark::State& state) {
  OneThread();
  torch::manual_seed(1);
  policy::PolicyOptions o;
  o.vocab_size = 324;
  policy::LatentPolicy p(o);
  p->eval();
  const int64_t b = state.range(0);
  const torch::Tensor features = torch::randn({b, o.num_patches, o.feature_dim});
  const torch::Tensor words = torch::randint(3, o.vocab_size, {b, o.max_words});
  const torch::Tensor history = torch::randint(0, o.num_codes, {b, o.num_tokens});
  for (auto _ : state)
    benchmark::DoNotOptimize(p->Generate(features, words, history, {.temperature = 0}));
  state.SetItemsProcessed(state.iterations() * b);
}
BENCHMARK(BM_PolicyGenerate)->Arg(1)->Arg(4)->Arg(8)->Arg(16)->Unit(benchmark::kMillisecond);

const char* kRobots[] = {"arm7", "arm6", "arm5", "planar_nav"};

void BM_Decoder(benchmark::State& state) {
  OneThread();
  const auto spec = embodiments::sdk::LoadEmbodimentSpec(kRobots[state.range(0)]);
  state.SetLabel(spec.name);
  decoders::DecoderOptions o;
  o.chunk_size = spec.chunk_size;
  o.action_dim = spec.discrete() ? 1 : spec.action_dim();
  o.num_classes = spec.discrete() ? int64_t(spec.discrete_actions.size()) : 0;
  torch::manual_seed(1);
  decoders::LatentDecoder d(o);
  d->eval();
  torch::NoGradGuard no_grad;
  const torch::Tensor visual = torch::randn({1, 64, o.embed_dim});
  const torch::Tensor actions = torch::randn({1, 4, o.embed_dim});
  for (auto _ : state) benchmark::DoNotOptimize(d->forward(visual, actions));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_Decoder)->DenseRange(0, 3)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace anyact::learning

int main(int argc, char** argv) {
  anyact::core::KeepFreedMemory();  // as `anyact serve` and `anyact client` run
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
