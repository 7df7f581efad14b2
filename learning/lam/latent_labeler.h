#pragma once
// Labels every step of a demonstration with latent actions from its frames alone (UniVLA's
// annotation of action-free videos): the codes of (o_t, o_t+k) and, as history, of (o_t-k, o_t).
//
//   LatentLabeler labeler(LoadLamFolder("runs/lam_stage2"));   // a `train lam` output folder
//   LatentLabels l = labeler.Label(demo);            // demo.actions are never read
// A demo whose feature cache (`anyact features`) was made by the LAM's own backbone is labelled
// from it; otherwise from its frames. Both paths round the features to fp16, as the cache keeps
// them, so they give the same tokens.

#include <cstdint>
#include <string>

#include "learning/datasets/hdf5_dataset.h"
#include "learning/lam/lam_folder.h"

namespace anyact::learning::lam {

class LatentLabeler {
 public:
  explicit LatentLabeler(LamFolder lam);

  // Throws core::ConfigError naming the demo's field when it has no frames or a bad rate.
  LatentLabels Label(const Demo& demo, int64_t batch = 128);

  const LamFolder& lam() const { return lam_; }
  // True when the demo's cached features are the LAM backbone's (Label reads no frames then).
  bool UsesCache(const Demo& demo) const;

 private:
  LamFolder lam_;
  std::string backbone_id_;  // BackboneId of the folder's backbone.pt; empty without one
};

}  // namespace anyact::learning::lam
