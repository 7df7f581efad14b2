#pragma once
// Labels every step of a demonstration with latent actions from its frames alone (UniVLA's
// annotation of action-free videos): the codes of (o_t, o_t+k) and, as history, of (o_t-k, o_t).
//
//   LatentLabeler labeler(LoadLamFolder("runs/lam_stage2"));   // a `train lam` output folder
//   LatentLabels l = labeler.Label(demo);            // demo.actions are never read

#include <cstdint>

#include "learning/datasets/hdf5_dataset.h"
#include "learning/lam/lam_folder.h"

namespace anyact::learning::lam {

class LatentLabeler {
 public:
  explicit LatentLabeler(LamFolder lam);

  // Throws core::ConfigError naming the demo's field when it has no frames or a bad rate.
  LatentLabels Label(const Demo& demo, int64_t batch = 128);

  const LamFolder& lam() const { return lam_; }

 private:
  LamFolder lam_;
};

}  // namespace anyact::learning::lam
