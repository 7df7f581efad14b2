#pragma once
// The steps of feature-cached demos as tensors, for policy, decoder and BC training: each step's
// patch features (`anyact features`), instruction words, latent labels (`anyact label`) and the
// action chunk that starts there. Demos, not steps, are held out for validation.
// Include only where libtorch is wanted.

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <torch/torch.h>

#include "learning/lam/word_tokenizer.h"

namespace anyact::learning::policy {

struct StepDataOptions {
  std::string backbone_id;     // features from another backbone are refused
  std::string embodiment;      // only its demos; empty: every demo
  bool labels = true;          // latent tokens and history required
  int64_t chunk_size = 0;      // > 0: action chunks of this many steps, padded with the last
  double fraction = 1.0;       // share of each embodiment's demos used (a seeded pick)
  double val_fraction = 0.05;  // share of those held out for validation (at least one demo)
  uint64_t seed = 1;
  int64_t max_words = 32;
  // > 0: each step's frame instead of its cached features, resized to this square size (for a
  // backbone trained with the head); the features are then not read.
  int64_t frame_size = 0;
};

struct StepBatch {
  torch::Tensor features;  // B x P x D float (undefined when frames are loaded)
  torch::Tensor frames;    // B x 3 x S x S float in [0, 1] (only with frame_size > 0)
  torch::Tensor words;     // B x W int64
  torch::Tensor tokens;    // B x N int64 (when labelled)
  torch::Tensor history;   // B x N int64, policy::kNoHistory at a demo's first step
  torch::Tensor first;     // B bool: a demo's first step (no history at serving time either)
  torch::Tensor step;      // B int64: the step's index in its demo
  torch::Tensor chunk;     // B x C x A float: actions t..t+C-1 (discrete robots: action ids)
  torch::Tensor proprio;   // B x proprio_dim float (empty when the demos have none)
};

struct EmbodimentSummary {
  int demos = 0, val_demos = 0;
  int64_t steps = 0;
};

class StepData {
 public:
  using ProgressFn = std::function<void(int64_t done, int64_t total)>;
  // Throws core::ConfigError naming the file and demo when a demo lacks features (or labels, when
  // asked) or its features come from another backbone, and when no demo is selected.
  static StepData Load(const std::vector<std::string>& files, const StepDataOptions& options,
                       const lam::WordTokenizer& words, const ProgressFn& progress = {});

  StepBatch Gather(const std::vector<int64_t>& step_ids) const;
  // `count` training steps drawn uniformly with torch's generator.
  std::vector<int64_t> SampleTrain(int64_t count) const;
  const std::vector<int64_t>& train_steps() const { return train_; }
  const std::vector<int64_t>& val_steps() const { return val_; }
  int64_t num_steps() const { return demo_of_.size(0); }
  int64_t num_patches() const { return features_.defined() ? features_.size(1) : 0; }
  int64_t feature_dim() const { return features_.defined() ? features_.size(2) : 0; }
  int64_t action_dim() const { return chunk_.defined() ? chunk_.size(2) : 0; }
  int64_t proprio_dim() const { return proprio_.defined() ? proprio_.size(1) : 0; }
  // Per action dimension, the q-quantile of the training steps' actions.
  torch::Tensor ActionQuantile(double q) const;
  // The training steps' proprioception, S_train x proprio_dim.
  torch::Tensor TrainProprio() const;
  const std::map<std::string, EmbodimentSummary>& summary() const { return summary_; }
  // The files' demo paths behind the steps (for manifests): "file#demo_index".
  const std::vector<std::string>& demo_names() const { return demo_names_; }

 private:
  torch::Tensor features_;  // S x P x D half
  torch::Tensor frames_;    // S x 3 x size x size uint8
  torch::Tensor words_;     // demos x W
  torch::Tensor demo_of_;   // S int64
  torch::Tensor tokens_, history_, first_, step_, chunk_, proprio_;
  std::vector<int64_t> train_, val_;
  std::map<std::string, EmbodimentSummary> summary_;
  std::vector<std::string> demo_names_;
};

}  // namespace anyact::learning::policy
