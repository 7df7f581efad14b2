#pragma once
// The project's own message structs: plain C++, no vendor types. Each mirrors one @final struct of
// idl/anyact.idl field for field; the backends convert between the two. Bounds match the IDL
// (a static_assert in each backend keeps them equal).

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace anyact::msg {

inline constexpr uint32_t kMaxImageBytes = 1048576;
inline constexpr uint32_t kMaxProprio = 64;
inline constexpr uint32_t kMaxInstructionChars = 512;
inline constexpr uint32_t kMaxEmbeddingBytes = 262144;
inline constexpr uint32_t kMaxActionValues = 4096;
inline constexpr uint32_t kMaxMetrics = 16;
inline constexpr uint32_t kMaxPingBytes = 4194304;
inline constexpr uint32_t kNameChars = 64;
// Fast DDS cuts an over-long string to its bound on arrival, so a string that fills its bound
// cannot be told from a cut one: both vendors refuse it, and the longest string is one shorter.
inline constexpr uint32_t kMaxNameLength = kNameChars - 1;
inline constexpr uint32_t kMaxInstructionLength = kMaxInstructionChars - 1;
inline constexpr int kNumLatentTokens = 4;
// Size of the latent action codebook: a token id is in [0, kNumCodes).
inline constexpr int kNumCodes = 16;

using Tokens = std::array<uint8_t, kNumLatentTokens>;

enum class ImageEncoding : uint8_t { kRaw = 0, kPng = 1, kJpeg = 2 };
enum class Precision : uint8_t { kFp32 = 0, kFp16 = 1 };
enum class EmbodimentKind : uint8_t { kArm = 0, kNavigation = 1, kHand = 2, kOther = 3 };
enum class ServerState : uint8_t { kStarting = 0, kServing = 1, kDraining = 2 };
enum class EpisodeEventKind : uint8_t { kStart = 0, kEnd = 1 };

// One camera frame and proprioception from a robot, with the tokens it last executed.
struct Observation {
  uint32_t embodiment_id = 0;  // key; never 0 on the wire
  uint64_t episode_id = 0;
  uint32_t step = 0;
  uint64_t request_id = 0;  // never 0 on the wire; echoed by the reply
  int64_t stamp_ns = 0;     // wall clock at send
  std::string instruction;
  uint16_t image_width = 0;  // pixels
  uint16_t image_height = 0;
  uint8_t image_channels = 3;
  ImageEncoding image_encoding = ImageEncoding::kRaw;
  std::vector<uint8_t> image;  // row-major HWC when raw
  std::vector<float> proprio;
  bool has_history = false;
  Tokens history_tokens{};
  bool operator==(const Observation&) const = default;
};

// The policy's reply: 4 latent tokens plus the hidden states the decoders attend to.
struct LatentAction {
  uint32_t embodiment_id = 0;
  uint64_t episode_id = 0;
  uint32_t step = 0;
  uint64_t request_id = 0;
  Tokens tokens{};
  uint16_t embed_dim = 0;                  // d
  uint16_t num_visual = 0;                 // P
  Precision precision = Precision::kFp32;  // how the embeddings travel on the wire
  std::vector<float> action_embeddings;    // kNumLatentTokens x d
  std::vector<float> visual_embeddings;    // P x d
  std::string model_version;
  int64_t server_stamp_ns = 0;
  uint32_t queue_us = 0;  // time the request waited for its batch
  uint32_t model_us = 0;  // forward pass
  bool operator==(const LatentAction&) const = default;
};

// A robot announces what it is (transient-local, so late joiners see it).
struct EmbodimentInfo {
  uint32_t embodiment_id = 0;
  std::string name;
  EmbodimentKind kind = EmbodimentKind::kArm;
  uint16_t action_dim = 0;
  uint16_t chunk_size = 0;
  float control_rate_hz = 0;
  std::string camera;
  uint16_t image_width = 0;
  uint16_t image_height = 0;
  std::string decoder_version;
  int64_t stamp_ns = 0;
  bool operator==(const EmbodimentInfo&) const = default;
};

// The policy server's health and load.
struct ServerStatus {
  uint32_t server_id = 0;
  std::string model_version;
  ServerState state = ServerState::kStarting;
  uint32_t queue_depth = 0;
  uint64_t requests_served = 0;
  uint64_t requests_rejected = 0;
  uint64_t batches = 0;
  float mean_batch_size = 0;
  float latency_p50_ms = 0;
  float latency_p99_ms = 0;
  int64_t stamp_ns = 0;
  bool operator==(const ServerStatus&) const = default;
};

struct Metric {
  std::string name;
  float value = 0;
  bool operator==(const Metric&) const = default;
};

// An episode started or ended, with its result and metrics.
struct EpisodeEvent {
  uint32_t embodiment_id = 0;
  uint64_t episode_id = 0;
  EpisodeEventKind event = EpisodeEventKind::kStart;
  std::string suite;
  std::string task;
  uint32_t trial = 0;
  bool success = false;
  uint32_t steps = 0;
  std::vector<Metric> metrics;
  int64_t stamp_ns = 0;
  bool operator==(const EpisodeEvent&) const = default;
};

// Decoded actions of one step, for monitoring and recording.
struct ActionChunk {
  uint32_t embodiment_id = 0;
  uint64_t episode_id = 0;
  uint32_t step = 0;
  uint64_t request_id = 0;
  uint16_t action_dim = 0;
  uint16_t chunk_size = 0;
  std::vector<float> actions;  // chunk_size x action_dim, row-major
  int64_t stamp_ns = 0;
  bool operator==(const ActionChunk&) const = default;
};

// Round-trip probe for `anyact bench transport` and the transport tests.
struct Ping {
  uint32_t sender_id = 0;
  uint64_t seq = 0;
  int64_t stamp_ns = 0;
  std::vector<uint8_t> payload;
  bool operator==(const Ping&) const = default;
};

// Every wire type, for code that must handle each (backends, echo, tests).
#define ANYACT_WIRE_TYPES(X) \
  X(Observation)             \
  X(LatentAction)            \
  X(EmbodimentInfo)          \
  X(ServerStatus)            \
  X(EpisodeEvent)            \
  X(ActionChunk)             \
  X(Ping)

// The DDS type name both generators give each struct ("anyact::wire::Observation").
template <typename T>
const char* WireTypeName();
#define ANYACT_DECLARE_TYPE_NAME(T)      \
  template <>                            \
  inline const char* WireTypeName<T>() { \
    return "anyact::wire::" #T;          \
  }
ANYACT_WIRE_TYPES(ANYACT_DECLARE_TYPE_NAME)
#undef ANYACT_DECLARE_TYPE_NAME

// A stable embodiment id from its name (FNV-1a, never 0), so processes agree without a registry.
uint32_t EmbodimentIdFromName(const std::string& name);

}  // namespace anyact::msg
