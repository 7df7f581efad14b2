#pragma once
// What a robot's decoder implements: the policy server's latent reply in, an action chunk of the
// robot's own action space out. Single-threaded, no DDS, no clocks: the runner owns those.

#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace anyact::embodiments::sdk {

inline constexpr int kNumLatentTokens = 4;

// The server's reply, as the decoder reads it (the wire's LatentAction without correlation ids).
struct LatentReply {
  std::array<uint8_t, kNumLatentTokens> tokens{};
  int embed_dim = 0;                         // d
  int num_visual = 0;                        // P
  std::span<const float> action_embeddings;  // kNumLatentTokens x d
  std::span<const float> visual_embeddings;  // P x d
  // The robot's proprioception when it made the request (its spec's proprio_dim values; empty
  // for robots without): the client's own state, never sent to the server.
  std::span<const float> proprio;
};

// chunk_size x action_dim actions, row-major; row 0 is for the step the request was made at.
struct ActionChunk {
  int chunk_size = 0;
  int action_dim = 0;
  std::vector<float> values;
  std::span<const float> Row(int i) const {
    return std::span<const float>(values).subspan(static_cast<size_t>(i) * action_dim, action_dim);
  }
};

class Decoder {
 public:
  virtual ~Decoder() = default;
  // Throws core::ConfigError when the reply's sizes do not fit the decoder.
  virtual ActionChunk Decode(const LatentReply& reply) = 0;
  virtual void Reset() {}  // a new episode starts
  virtual std::string version() const = 0;
};

}  // namespace anyact::embodiments::sdk
