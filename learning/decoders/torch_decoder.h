#pragma once
// A robot's Decoder (embodiments/sdk/decoder.h) backed by its trained head in a models folder,
// behind a header without libtorch. Continuous outputs in [-1, 1] map onto each action
// dimension's [low, high]; discrete ones take the most likely class per step as the action id.
//
//   std::unique_ptr<sdk::Decoder> d = LoadTorchDecoder("models/default", spec);

#include <memory>
#include <string>

#include "embodiments/sdk/decoder.h"
#include "embodiments/sdk/embodiment_spec.h"

namespace anyact::learning::decoders {

// Throws core::ConfigError when the folder has no decoder for the robot or its shape disagrees
// with the spec (chunk size, action dimension, classes), naming both values.
std::unique_ptr<embodiments::sdk::Decoder> LoadTorchDecoder(
    const std::string& models_dir, const embodiments::sdk::EmbodimentSpec& spec);

}  // namespace anyact::learning::decoders
