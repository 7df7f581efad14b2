#pragma once
// The latent/ group of a demo (see hdf5_dataset.h), for learning/datasets' own files only.

#include <hdf5.h>

#include <cstdint>
#include <string>

#include "learning/datasets/hdf5_dataset.h"

namespace anyact::learning::hdf5 {

// Throws std::invalid_argument naming the field when labels do not fit a demo of num_steps.
void ValidateLatent(const LatentLabels& labels, int64_t num_steps, const std::string& where);
// Writes (replacing any earlier) demo_group/latent.
void WriteLatent(hid_t demo_group, const LatentLabels& labels, const std::string& where);
// The labels of a demo; num_tokens = 0 when it has none. Throws core::RuntimeError when malformed.
LatentLabels ReadLatent(hid_t demo_group, int64_t num_steps, const std::string& where);

}  // namespace anyact::learning::hdf5
