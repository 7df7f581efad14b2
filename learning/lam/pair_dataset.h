#pragma once
// Frame pairs from HDF5 demonstration datasets (learning/datasets), for LAM training and
// labelling: frames only, never actions. Features of the frozen backbone are computed once.
//
//   PairDataset data = PairDataset::Load({"nav.hdf5", "arm.hdf5"}, FramePairParams{}, 128);
//   data.ComputeFeatures(*backbone);
//   PairDataset::Batch b = data.Sample(32, &tokenizer, 24);   // o_t, o_tk: 32 x P x D

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include <torch/torch.h>

#include "learning/lam/frame_pairs.h"
#include "learning/lam/patch_backbone.h"
#include "learning/lam/word_tokenizer.h"

namespace anyact::learning::lam {

struct LamEpisode {
  std::string source;  // file and demo index
  std::string embodiment;
  std::string instruction;
  int k = 0;               // frame interval of this episode's embodiment
  torch::Tensor frames;    // T x 3 x S x S uint8 (dropped by ComputeFeatures unless kept)
  torch::Tensor features;  // T x P x D float, after ComputeFeatures
  bool discrete = false;   // a discrete-step agent (its actions are class ids)
  // T x A float: kept only to evaluate tokens with a probe; training and labelling never read it.
  torch::Tensor actions;
};

struct EmbodimentSummary {
  int episodes = 0;
  int64_t frames = 0, pairs = 0;
  int k = 0;
  double rate_hz = 0;
};

class PairDataset {
 public:
  using ProgressFn = std::function<void(int64_t done, int64_t total)>;

  // Reads every demo of every file; frames are resized to image_size. Throws core::RuntimeError
  // for unreadable files and core::ConfigError for a demo without frames or with a bad rate.
  static PairDataset Load(const std::vector<std::string>& files, const FramePairParams& params,
                          int64_t image_size, const ProgressFn& progress = {});

  // Encodes every frame with the frozen backbone; frames are released unless keep_frames.
  void ComputeFeatures(Backbone& backbone, int64_t batch = 64, bool keep_frames = false,
                       const ProgressFn& progress = {});

  // n frames drawn with torch's generator, as float in [0, 1] (backbone pretraining).
  torch::Tensor SampleFrames(int64_t n) const;

  struct Batch {
    torch::Tensor o_t, o_tk;  // B x P x D
    torch::Tensor words;      // B x L word ids (undefined without a tokenizer)
    std::vector<int64_t> pair_ids;
  };
  // A batch of pairs drawn uniformly with torch's generator.
  Batch Sample(int64_t batch, const WordTokenizer* tokenizer, int64_t max_words) const;
  // Every pair id in order, in chunks of at most `batch` (evaluation and labelling passes).
  std::vector<std::vector<int64_t>> InOrder(int64_t batch) const;
  // The given pairs, in order (evaluation and labelling).
  Batch Gather(const std::vector<int64_t>& pair_ids, const WordTokenizer* tokenizer,
               int64_t max_words) const;

  // Pixel targets of the pairs' later frames, B x grid^2 x 3 * patch^2 in [0, 1]; needs the
  // frames kept by ComputeFeatures.
  torch::Tensor PixelTargets(const std::vector<int64_t>& pair_ids, int64_t grid) const;

  // The episode and frames of a pair.
  int EpisodeOf(int64_t pair_id) const { return pairs_.at(static_cast<size_t>(pair_id)).episode; }
  FramePair FramesOf(int64_t pair_id) const {
    return pairs_.at(static_cast<size_t>(pair_id)).frames;
  }
  std::vector<std::string> Instructions() const;
  std::map<std::string, EmbodimentSummary> Summary() const;
  const std::vector<LamEpisode>& episodes() const { return episodes_; }
  int64_t num_pairs() const { return static_cast<int64_t>(pairs_.size()); }
  int64_t num_frames() const;

 private:
  struct Pair {
    int episode;
    FramePair frames;
  };
  std::vector<LamEpisode> episodes_;
  std::vector<Pair> pairs_;
  std::map<std::string, double> rates_;
};

}  // namespace anyact::learning::lam
