// anyact eval open-loop --models DIR --embodiment E --data D.h5: the serving path (the model host
// and the robot's decoder, fp16 embeddings, the runner's history) on a dataset's recorded frames
// and proprioception, without a simulator: per action dimension, the mean |first predicted action
// - recorded action| beside the mean |recorded| and |predicted|. A dimension whose error is as
// large as its recorded magnitude is one the model has not learned, whatever the success rate.

#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/progress.h"
#include "embodiments/robots.h"
#include "embodiments/sdk/embodiment_spec.h"
#include "embodiments/sdk/runner.h"
#include "embodiments/sdk/token_history.h"
#include "learning/datasets/hdf5_dataset.h"
#include "learning/decoders/torch_decoder.h"
#include "learning/policy/model_folder.h"
#include "policy_server/model_host.h"
#include "tools/host_reply.h"
#include "tools/verbs.h"

namespace anyact::tools {
namespace {

namespace sdk = embodiments::sdk;

struct OpenLoopOptions {
  std::string models = "models/default", embodiment, data;
  int first = 0, demos = 20;
};

int RunOpenLoop(const OpenLoopOptions& o) {
  const sdk::EmbodimentSpec spec = sdk::LoadEmbodimentSpec(o.embodiment);
  if (o.first < 0 || o.demos < 1)
    throw core::ConfigError("eval open-loop", o.first < 0 ? "--first" : "--demos",
                            std::to_string(o.first < 0 ? o.first : o.demos), "out of range");
  auto host = policy_server::ModelHost::Load(o.models, {.temperature = 0, .threads = 1});
  auto decoder =
      embodiments::BindDecoder(spec, learning::decoders::LoadTorchDecoder(o.models, spec));
  const int k = spec.FrameInterval(learning::policy::ReadManifest(o.models).history_window_s);
  const learning::DatasetReader reader = learning::DatasetReader::Open(o.data);
  const int last = std::min(reader.size(), o.first + o.demos);
  const size_t dims = spec.discrete() ? 1 : spec.actions.size();
  std::vector<double> err(dims, 0), rec(dims, 0), pred(dims, 0);
  int64_t steps = 0;
  core::Progress progress("open loop " + spec.name, last - o.first);
  for (int i = o.first; i < last; ++i) {
    const learning::Demo d = reader.Read(i);
    if (d.embodiment != spec.name) continue;
    if (size_t(d.action_dim) != dims)
      throw core::ConfigError(o.data + ": demo " + std::to_string(i), "actions",
                              std::to_string(d.action_dim), "the spec has " + std::to_string(dims));
    decoder->Reset();
    sdk::TokenHistory past(k);
    const size_t frame = size_t(d.width) * d.height * 3;
    for (int t = 0; t < d.num_steps; ++t) {
      sim::EnvObservation obs;
      obs.width = d.width, obs.height = d.height, obs.instruction = d.instruction;
      obs.rgb.assign(d.frames.begin() + t * frame, d.frames.begin() + (t + 1) * frame);
      obs.proprio.assign(d.proprio.begin() + t * d.proprio_dim,
                         d.proprio.begin() + (t + 1) * d.proprio_dim);
      const msg::Observation request =
          sdk::MakeRequest(spec.id, uint64_t(i) + 1, uint32_t(t), obs, past.For(uint32_t(t)));
      WireReply reply;
      RunThroughHost(*host, request, obs.proprio, &reply);
      past.Add(uint32_t(t), reply.host.tokens);
      const sdk::ActionChunk chunk = decoder->Decode(reply.latent);
      for (size_t a = 0; a < dims; ++a) {
        const double y = chunk.values[a], x = d.actions[size_t(t) * dims + a];
        err[a] += spec.discrete() ? double(std::lround(y) != std::lround(x)) : std::abs(y - x);
        rec[a] += std::abs(x), pred[a] += std::abs(y);
      }
      ++steps;
    }
    progress.Update(i + 1 - o.first);
  }
  if (steps == 0)
    throw core::ConfigError("eval open-loop", "--data", o.data, "has no demo of " + spec.name);
  std::printf("\n%lld steps of %s, first predicted action against the recorded one\n",
              static_cast<long long>(steps), o.data.c_str());
  std::printf("| dimension | %s | mean recorded | mean predicted |\n|---|---|---|---|\n",
              spec.discrete() ? "error rate" : "mean error");
  for (size_t a = 0; a < dims; ++a)
    std::printf("| %s | %.4f | %.4f | %.4f |\n",
                spec.discrete() ? "action" : spec.actions[a].name.c_str(), err[a] / double(steps),
                rec[a] / double(steps), pred[a] / double(steps));
  return 0;
}

}  // namespace

void RegisterEvalOpenLoop(CLI::App* eval) {
  auto* sub = eval->add_subcommand(
      "open-loop",
      "The policy and decoder on a dataset's recorded steps: error per action dimension");
  auto o = std::make_shared<OpenLoopOptions>();
  sub->add_option("--models", o->models, "models folder")->capture_default_str();
  sub->add_option("--embodiment", o->embodiment, "the robot whose demos are read")->required();
  sub->add_option("--data", o->data, "an HDF5 dataset with frames")
      ->required()
      ->check(CLI::ExistingFile);
  sub->add_option("--first", o->first, "first demo index")
      ->capture_default_str()
      ->check(CLI::Range(0, 100000000));
  sub->add_option("--demos", o->demos, "demos to read")
      ->capture_default_str()
      ->check(CLI::Range(1, 100000000));
  SetAction(sub, [o] { return RunOpenLoop(*o); });
}

}  // namespace anyact::tools
