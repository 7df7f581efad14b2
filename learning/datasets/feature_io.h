#pragma once
// The obs/features dataset of a demo (see patch_features.h), for learning/datasets' own files only.

#include <hdf5.h>

#include <cstdint>
#include <string>

#include "learning/datasets/patch_features.h"

namespace anyact::learning::hdf5 {

// Throws std::invalid_argument naming the field when the cache does not fit a demo of num_steps.
void ValidateFeatures(const PatchFeatures& f, int64_t num_steps, const std::string& where);
// Writes (replacing any earlier) obs_group/features.
void WriteFeatures(hid_t obs_group, const PatchFeatures& f, const std::string& where);
// The cache of a demo; num_patches = 0 when it has none. Throws core::RuntimeError when malformed.
PatchFeatures ReadFeatures(hid_t obs_group, int64_t num_steps, const std::string& where);

}  // namespace anyact::learning::hdf5
