#pragma once
// Labels every step of a demonstration with latent actions from its frames alone (UniVLA's
// annotation of action-free videos): the codes of (o_t, o_t+k) and, as history, of (o_t-k, o_t).
//
//   LatentLabeler labeler("runs/lam_stage2");        // a `train lam` output folder
//   LatentLabels l = labeler.Label(demo);            // demo.actions are never read

#include <cstdint>
#include <memory>
#include <string>

#include "learning/datasets/hdf5_dataset.h"
#include "learning/lam/frame_pairs.h"
#include "learning/lam/latent_action_model.h"
#include "learning/lam/patch_backbone.h"
#include "learning/lam/word_tokenizer.h"

namespace anyact::learning::lam {

// The window a `train lam` folder was trained with (train_config.yaml), or the defaults for a
// folder without one. Throws core::ConfigError naming the file, key and value when malformed.
FramePairParams ReadPairParams(const std::string& lam_dir);

class LatentLabeler {
 public:
  // Loads lam.pt, backbone.pt and, for a language-conditioned stage-1 model, vocab.txt.
  explicit LatentLabeler(const std::string& lam_dir);
  LatentLabeler(LatentActionModel model, std::unique_ptr<Backbone> backbone, WordTokenizer words,
                FramePairParams params, std::string name);

  // Throws core::ConfigError naming the demo's field when it has no frames or a bad rate.
  LatentLabels Label(const Demo& demo, int64_t batch = 128);

  // The codebook the labels come from: the task-centric one of a stage-2 model, else stage 1's.
  std::string codebook() const;
  const LamOptions& options() const { return model_->options(); }
  const FramePairParams& pair_params() const { return params_; }

 private:
  LatentActionModel model_{nullptr};
  std::unique_ptr<Backbone> backbone_;
  WordTokenizer words_;
  FramePairParams params_;
  std::string name_;
};

}  // namespace anyact::learning::lam
