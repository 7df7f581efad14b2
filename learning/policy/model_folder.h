#pragma once
// A models folder as the server and the clients load it: manifest.yaml names the frozen backbone,
// the policy, the word vocabulary and one decoder per embodiment, and says whether and how they
// were trained. No libtorch here.
//
//   ModelManifest m = ReadManifest("models/default");
//   m.DecoderPath("arm7");   // "models/default/decoders/arm7.pt"

#include <cstdint>
#include <map>
#include <string>

namespace anyact::learning::policy {

struct ModelManifest {
  std::string dir;
  std::string version;   // travels in every LatentAction as model_version
  bool trained = false;  // false: seeded initial weights (for plumbing, not for success)
  uint64_t seed = 0;
  std::string backbone = "backbone.pt";
  std::string policy = "policy.pt";
  std::string words = "words.txt";
  std::map<std::string, std::string> decoders;  // embodiment -> file, relative to dir
  std::string note;                             // how the weights were made (command, data)
  // The LAM's window: a request's history is the policy's tokens for the observation this long
  // ago (k = the robot's FrameInterval of it), as `anyact label` wrote history for training.
  double history_window_s = 1.0;
  std::string Path(const std::string& file) const { return dir + "/" + file; }
  // Throws core::ConfigError naming the manifest and `embodiment` when it has no decoder.
  std::string DecoderPath(const std::string& embodiment) const;
};

// Throws core::ConfigError naming the file, key and value for a missing or malformed manifest.
ModelManifest ReadManifest(const std::string& dir);
void WriteManifest(const ModelManifest& manifest);

}  // namespace anyact::learning::policy
