// anyact label: writes the latent actions of every step of every demo into the dataset itself
// (data/demo_n/latent), from the frames alone: the actions of a demo are never read, so
// action-free videos (the hand, or any embodiment) are labelled the same way.

#include <cmath>
#include <cstdio>
#include <map>
#include <memory>

#include "core/error.h"
#include "core/log.h"
#include "core/progress.h"
#include "learning/datasets/hdf5_dataset.h"
#include "learning/lam/code_usage.h"
#include "learning/lam/latent_labeler.h"
#include "learning/lam/torch_threads.h"
#include "tools/verbs.h"

namespace anyact::tools {
namespace {

using namespace anyact::learning;

struct LabelOptions {
  std::string lam;
  std::vector<std::string> data;
  int64_t batch = 128;
  int threads = 2;
};

struct CodeStats {
  int demos = 0;
  int64_t steps = 0;
  lam::CodeUsage usage;
  void Add(const LatentLabels& l) {
    if (usage.counts().empty()) usage = lam::CodeUsage(l.num_codes);
    for (int32_t c : l.tokens) usage.Add(c);
    ++demos, steps += static_cast<int64_t>(l.tokens.size()) / l.num_tokens;
  }
};

int Run(const LabelOptions& o) {
  if (o.batch < 1) throw core::ConfigError("label", "--batch", std::to_string(o.batch), ">= 1");
  lam::UseThreadsFor(lam::ComputePhase::kConvolution, o.threads);
  lam::LatentLabeler labeler(lam::LoadLamFolder(o.lam));
  const lam::LamOptions& mo = labeler.lam().model->options();
  core::LogInfo("labelling with the {} codebook of {} ({} tokens of {} codes per step)",
                labeler.lam().codebook(), o.lam, mo.LabelQueries(), mo.LabelCodes());
  std::map<std::pair<std::string, std::string>, CodeStats> stats;  // (file, embodiment)
  for (const std::string& file : o.data) {
    // Every demo is labelled before the file is opened for writing: a failure leaves it as it was.
    std::vector<LatentLabels> labels;
    int cached = 0;
    {
      const DatasetReader reader = DatasetReader::Open(file);
      core::Progress progress("label " + file, reader.size());
      for (int i = 0; i < reader.size(); ++i) {
        // Frames are decoded only when the demo has no cache of the LAM backbone's features.
        Demo demo =
            reader.Read(i, {.frames = false, .features = true, .actions = false, .low_dim = false});
        if (labeler.UsesCache(demo))
          ++cached;
        else
          demo = reader.Read(i, {.frames = true,
                                 .features = false,
                                 .actions = false,
                                 .low_dim = false,
                                 .views = false});
        labels.push_back(labeler.Label(demo, o.batch));
        stats[{file, demo.embodiment}].Add(labels.back());
        progress.Update(i + 1);
      }
    }
    DatasetWriter writer = DatasetWriter::Append(file);
    for (int i = 0; i < static_cast<int>(labels.size()); ++i) writer.WriteLatent(i, labels[i]);
    writer.Close();
    core::LogInfo("{}: {} of {} demos labelled from the feature cache, the rest from frames", file,
                  cached, labels.size());
  }
  std::printf("\n| file | embodiment | demos | steps | codes used | perplexity |\n");
  std::printf("|---|---|---|---|---|---|\n");
  for (const auto& [key, s] : stats) {
    std::printf("| %s | %s | %d | %lld | %lld/%zu | %.2f |\n", key.first.c_str(),
                key.second.c_str(), s.demos, static_cast<long long>(s.steps),
                static_cast<long long>(s.usage.InUse()), s.usage.counts().size(),
                s.usage.Perplexity());
  }
  return 0;
}

}  // namespace

void RegisterLabel(CLI::App& app) {
  auto o = std::make_shared<LabelOptions>();
  auto* sub = app.add_subcommand(
      "label", "Write latent action tokens (and history tokens) into datasets, from frames only");
  sub->add_option("--lam", o->lam, "a `train lam` output folder (stage 2 for task-centric tokens)")
      ->required()
      ->check(CLI::ExistingDirectory);
  sub->add_option("--data", o->data, "HDF5 datasets, labelled in place")
      ->required()
      ->check(CLI::ExistingFile);
  sub->add_option("--batch", o->batch, "frame pairs per forward pass")
      ->capture_default_str()
      ->check(CLI::Range(1, 100000));
  sub->add_option("--threads", o->threads, "compute threads")
      ->capture_default_str()
      ->check(CLI::Range(1, 256));
  SetAction(sub, [o] { return Run(*o); });
}

}  // namespace anyact::tools
