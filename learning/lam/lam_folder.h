#pragma once
// A `train lam` output folder as one object: the model, its frozen backbone, the vocabulary of a
// language-conditioned stage-1 model, and the frame window it was trained with.
//
//   LamFolder lam = LoadLamFolder("runs/lam2");
//   torch::Tensor f = lam.backbone->Encode(frames);   // then lam.model->forward(...)

#include <memory>
#include <string>
#include <vector>

#include "learning/lam/frame_pairs.h"
#include "learning/lam/latent_action_model.h"
#include "learning/lam/pair_dataset.h"
#include "learning/lam/patch_backbone.h"
#include "learning/lam/token_probe.h"
#include "learning/lam/word_tokenizer.h"

namespace anyact::learning::lam {

struct LamFolder {
  std::string dir;
  LatentActionModel model{nullptr};
  std::unique_ptr<Backbone> backbone;
  WordTokenizer words;    // empty unless the model is conditioned on language
  FramePairParams pairs;  // window_s and the navigation rate of train_config.yaml
  // The codebook whose tokens are the model's labels: "task-centric" (stage 2), "genie" (one
  // stage without language) or "task-irrelevant" (stage 1 of UniVLA).
  std::string codebook() const;
  const WordTokenizer* tokenizer() const {
    return model->options().ReadsWords() ? &words : nullptr;
  }
};

// Throws core::RuntimeError naming a missing or unreadable file, core::ConfigError for a
// malformed train_config.yaml (file, key, value). A folder without one gets the default window.
LamFolder LoadLamFolder(const std::string& dir);

// Every frame pair of the datasets (pairs every `stride` frames) with the folder's tokens, in
// eval mode, with progress bars; frames are kept for pictures when keep_frames.
struct LabelledPairs {
  PairDataset data;
  PairLabels labels;
  const torch::Tensor& tokens() const { return labels.tc.defined() ? labels.tc : labels.ti; }
};
LabelledPairs LabelDatasets(LamFolder& lam, const std::vector<std::string>& files, int stride,
                            bool keep_frames, int threads);

// The window a folder was trained with; the defaults when it has no train_config.yaml.
FramePairParams ReadPairParams(const std::string& dir);

// The folder a stage 2 started from (train_config.yaml's `init`, an absolute path); empty for a
// stage 1 or a folder written before the key existed.
std::string ReadInitFolder(const std::string& dir);

}  // namespace anyact::learning::lam
