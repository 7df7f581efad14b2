// anyact features --backbone FILE --data A.h5 ...: the feature cache. The frozen backbone's patch
// features of every frame go into the dataset beside the frames (obs/features, fp16, tagged with
// the backbone's id), so policy, decoder and BC training read them instead of re-running it.

#include <cstdio>
#include <memory>

#include "core/error.h"
#include "core/log.h"
#include "core/progress.h"
#include "learning/datasets/hdf5_dataset.h"
#include "learning/lam/patch_backbone.h"
#include "learning/lam/torch_threads.h"
#include "tools/verbs.h"

namespace anyact::tools {
namespace {

using namespace anyact::learning;

struct FeaturesOptions {
  std::string backbone;
  std::vector<std::string> data;
  int64_t batch = 64;
  int threads = 2;
  bool force = false;
};

PatchFeatures Compute(lam::Backbone& backbone, const Demo& d, int64_t batch,
                      const std::string& id) {
  PatchFeatures f;
  f.num_patches = int(backbone.num_patches()), f.dim = int(backbone.feature_dim());
  f.backbone = id;
  f.half.reserve(size_t(d.num_steps) * f.num_patches * f.dim);
  const size_t frame = size_t(d.height) * d.width * 3;
  for (int64_t t = 0; t < d.num_steps; t += batch) {
    const int64_t n = std::min<int64_t>(batch, d.num_steps - t);
    const torch::Tensor x = lam::FramesToTensor(d.frames.data() + t * frame, n, d.height, d.width,
                                                backbone.image_size());
    const torch::Tensor h = backbone.Encode(x).to(torch::kHalf).contiguous();
    const auto* p = reinterpret_cast<const uint16_t*>(h.data_ptr<at::Half>());
    f.half.insert(f.half.end(), p, p + h.numel());
  }
  return f;
}

int Run(const FeaturesOptions& o) {
  if (o.batch < 1)
    throw core::ConfigError("features", "--batch", std::to_string(o.batch), "must be >= 1");
  lam::UseThreadsFor(lam::ComputePhase::kConvolution, o.threads);
  const std::unique_ptr<lam::Backbone> backbone = lam::LoadBackbone(o.backbone);
  const std::string id = BackboneId(o.backbone);
  std::printf(
      "| file | demos | computed | kept (same backbone) | steps |\n|---|---|---|---|---|\n");
  for (const std::string& file : o.data) {
    // Every demo is computed before the file is opened for writing: a failure leaves it as it was.
    std::vector<std::pair<int, PatchFeatures>> computed;
    int kept = 0;
    int64_t steps = 0;
    {
      const DatasetReader reader = DatasetReader::Open(file);
      core::Progress progress("features " + file, reader.size());
      for (int i = 0; i < reader.size(); ++i) {
        const Demo head = reader.Read(i, {.frames = false, .features = true, .low_dim = false});
        steps += head.num_steps;
        if (head.features.num_patches > 0 && head.features.backbone != id && !o.force) {
          throw core::ConfigError(
              file, "obs/features backbone", head.features.backbone,
              "differs from " + o.backbone + " (" + id + "); give --force to replace the cache");
        }
        if (head.features.backbone == id) {
          ++kept;
        } else {
          const Demo d = reader.Read(i, {.low_dim = false, .views = false});
          if (d.height == 0)
            throw core::ConfigError(file, "demo " + std::to_string(i), "no frames",
                                    "features are computed from the frames");
          computed.emplace_back(i, Compute(*backbone, d, o.batch, id));
        }
        progress.Update(i + 1);
      }
    }
    if (!computed.empty()) {
      DatasetWriter writer = DatasetWriter::Append(file);
      for (const auto& [i, f] : computed) writer.WriteFeatures(i, f);
      writer.Close();
    }
    std::printf("| %s | %zu | %zu | %d | %lld |\n", file.c_str(), computed.size() + kept,
                computed.size(), kept, static_cast<long long>(steps));
  }
  std::printf("\nbackbone %s (id %s): %lld patches x %lld features per frame, fp16\n",
              o.backbone.c_str(), id.c_str(), static_cast<long long>(backbone->num_patches()),
              static_cast<long long>(backbone->feature_dim()));
  return 0;
}

}  // namespace

void RegisterFeatures(CLI::App& app) {
  auto o = std::make_shared<FeaturesOptions>();
  auto* sub = app.add_subcommand(
      "features", "Cache the frozen backbone's patch features of every frame in datasets");
  sub->add_option("--backbone", o->backbone, "backbone.pt of a models or `train lam` folder")
      ->required()
      ->check(CLI::ExistingFile);
  sub->add_option("--data", o->data, "HDF5 datasets, written in place")
      ->required()
      ->check(CLI::ExistingFile);
  sub->add_option("--batch", o->batch, "frames per forward pass")
      ->capture_default_str()
      ->check(CLI::Range(1, 100000));
  sub->add_option("--threads", o->threads, "compute threads")
      ->capture_default_str()
      ->check(CLI::Range(1, 256));
  sub->add_flag("--force", o->force, "replace a cache made by another backbone");
  SetAction(sub, [o] { return Run(*o); });
}

}  // namespace anyact::tools
