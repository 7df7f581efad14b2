#pragma once
// The feature cache of a demo: the frozen backbone's patch features of every frame, kept beside
// the frames so policy, decoder and BC training never re-run the backbone (hdf5_dataset.h):
//   data/demo_<n>/obs/features   T x P x D IEEE half floats, attr backbone (the backbone's id)

#include <cstdint>
#include <string>
#include <vector>

namespace anyact::learning {

struct PatchFeatures {
  int num_patches = 0;         // P; 0: the demo has no cached features
  int dim = 0;                 // D
  std::string backbone;        // BackboneId of the file that computed them
  std::vector<uint16_t> half;  // T x P x D, IEEE binary16 bit patterns, row-major
};

// The id of a backbone file: FNV-1a 64 of its bytes, as 16 hex digits. A cache made by another
// backbone has another id. Throws core::RuntimeError naming the path when it cannot be read.
std::string BackboneId(const std::string& path);

}  // namespace anyact::learning
