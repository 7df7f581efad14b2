#include "transport/validate.h"

#include <cmath>
#include <string_view>

#include <fmt/format.h>

#include "transport/image_header.h"

namespace anyact::msg {
namespace {

using core::Status;

// Collects the first violation; each check is one line at the call site.
class Checker {
 public:
  explicit Checker(std::string_view type) : type_(type) {}

  void Require(bool ok, std::string_view what) {
    if (!ok && status_.ok()) status_ = Status::Invalid(fmt::format("{}: {}", type_, what));
  }
  void Id(uint64_t value, std::string_view field) {
    Require(value != 0, fmt::format("{} is empty (0)", field));
  }
  void Text(const std::string& s, size_t max_chars, std::string_view field, bool required) {
    if (required) Require(!s.empty(), fmt::format("{} is empty", field));
    Require(s.size() <= max_chars,
            fmt::format("{} has {} characters, at most {} allowed", field, s.size(), max_chars));
    Require(s.find('\0') == std::string::npos, fmt::format("{} contains a NUL character", field));
  }
  template <typename V>
  void Bound(const V& v, size_t max, std::string_view field) {
    Require(v.size() <= max,
            fmt::format("{} has {} elements, at most {} allowed", field, v.size(), max));
  }
  void Finite(const std::vector<float>& v, std::string_view field) {
    for (size_t i = 0; i < v.size(); ++i) {
      if (!std::isfinite(v[i])) {
        Require(false, fmt::format("{}[{}] is not finite ({})", field, i, v[i]));
        return;
      }
    }
  }
  void Finite(float x, std::string_view field) {
    Require(std::isfinite(x), fmt::format("{} is not finite ({})", field, x));
  }
  void TokenRange(const Tokens& t, std::string_view field) {
    for (int i = 0; i < kNumLatentTokens; ++i) {
      Require(t[i] < kNumCodes, fmt::format("{}[{}] = {} is not a token id (0..{})", field, i,
                                            int{t[i]}, kNumCodes - 1));
    }
  }
  template <typename E>
  void Enum(E e, E last, std::string_view field) {
    Require(static_cast<uint8_t>(e) <= static_cast<uint8_t>(last),
            fmt::format("{} = {} is not a known value", field, static_cast<int>(e)));
  }
  Status status() const { return status_; }

 private:
  std::string_view type_;
  Status status_;
};

size_t BytesPerValue(Precision p) { return p == Precision::kFp16 ? 2 : 4; }

}  // namespace

Status Validate(const Observation& m) {
  Checker c("Observation");
  c.Id(m.embodiment_id, "embodiment_id");
  c.Id(m.episode_id, "episode_id");
  c.Id(m.request_id, "request_id");
  c.Text(m.instruction, kMaxInstructionLength, "instruction", false);
  c.Enum(m.image_encoding, ImageEncoding::kJpeg, "image_encoding");
  c.Bound(m.image, kMaxImageBytes, "image");
  c.Require(m.image_channels == 1 || m.image_channels == 3 || m.image_channels == 4,
            fmt::format("image_channels = {} (1, 3 or 4 expected)", int{m.image_channels}));
  c.Require(m.image_width > 0 && m.image_height > 0,
            fmt::format("image is {}x{} (no pixels)", m.image_width, m.image_height));
  const size_t pixels_bytes = size_t{m.image_width} * m.image_height * m.image_channels;
  if (m.image_encoding == ImageEncoding::kRaw) {
    c.Require(m.image.size() == pixels_bytes,
              fmt::format("image has {} bytes, {}x{}x{} = {} expected", m.image.size(),
                          m.image_width, m.image_height, int{m.image_channels}, pixels_bytes));
  } else {
    // An encoded frame must decode within the raw bound and to the size it declares.
    c.Require(pixels_bytes <= kMaxImageBytes,
              fmt::format("image decodes to {}x{}x{} = {} bytes, at most {} allowed", m.image_width,
                          m.image_height, int{m.image_channels}, pixels_bytes, kMaxImageBytes));
    const bool png = m.image_encoding == ImageEncoding::kPng;
    const std::optional<ImageSize> size = png ? PngSize(m.image) : JpegSize(m.image);
    const char* name = png ? "PNG" : "JPEG";
    c.Require(size.has_value(),
              fmt::format("image ({} bytes) has no {} header", m.image.size(), name));
    if (size) {
      c.Require(size->width == m.image_width && size->height == m.image_height,
                fmt::format("image is a {} of {}x{}, {}x{} declared", name, size->width,
                            size->height, m.image_width, m.image_height));
    }
  }
  c.Bound(m.proprio, kMaxProprio, "proprio");
  c.Finite(m.proprio, "proprio");
  c.TokenRange(m.history_tokens, "history_tokens");
  return c.status();
}

Status Validate(const LatentAction& m) {
  Checker c("LatentAction");
  c.Id(m.embodiment_id, "embodiment_id");
  c.Id(m.request_id, "request_id");
  c.TokenRange(m.tokens, "tokens");
  c.Enum(m.precision, Precision::kFp16, "precision");
  const size_t d = m.embed_dim;
  c.Require(m.action_embeddings.size() == kNumLatentTokens * d,
            fmt::format("action_embeddings has {} values, {} x embed_dim {} expected",
                        m.action_embeddings.size(), kNumLatentTokens, d));
  c.Require(m.visual_embeddings.size() == size_t{m.num_visual} * d,
            fmt::format("visual_embeddings has {} values, num_visual {} x embed_dim {} expected",
                        m.visual_embeddings.size(), m.num_visual, d));
  const size_t per = BytesPerValue(m.precision);
  c.Bound(m.action_embeddings, kMaxEmbeddingBytes / per, "action_embeddings");
  c.Bound(m.visual_embeddings, kMaxEmbeddingBytes / per, "visual_embeddings");
  c.Finite(m.action_embeddings, "action_embeddings");
  c.Finite(m.visual_embeddings, "visual_embeddings");
  c.Text(m.model_version, kMaxNameLength, "model_version", false);
  return c.status();
}

Status Validate(const EmbodimentInfo& m) {
  Checker c("EmbodimentInfo");
  c.Id(m.embodiment_id, "embodiment_id");
  c.Text(m.name, kMaxNameLength, "name", true);
  c.Enum(m.kind, EmbodimentKind::kOther, "kind");
  c.Require(m.action_dim > 0, "action_dim is 0");
  c.Require(m.chunk_size > 0, "chunk_size is 0");
  c.Require(size_t{m.action_dim} * m.chunk_size <= kMaxActionValues,
            fmt::format("chunk_size {} x action_dim {} = {} actions, at most {} fit an ActionChunk",
                        m.chunk_size, m.action_dim, size_t{m.action_dim} * m.chunk_size,
                        kMaxActionValues));
  c.Finite(m.control_rate_hz, "control_rate_hz");
  c.Require(m.control_rate_hz > 0,
            fmt::format("control_rate_hz = {} (> 0 expected)", m.control_rate_hz));
  c.Text(m.camera, kMaxNameLength, "camera", false);
  c.Text(m.decoder_version, kMaxNameLength, "decoder_version", false);
  return c.status();
}

Status Validate(const ServerStatus& m) {
  Checker c("ServerStatus");
  c.Id(m.server_id, "server_id");
  c.Text(m.model_version, kMaxNameLength, "model_version", false);
  c.Enum(m.state, ServerState::kDraining, "state");
  c.Finite(m.mean_batch_size, "mean_batch_size");
  c.Finite(m.latency_p50_ms, "latency_p50_ms");
  c.Finite(m.latency_p99_ms, "latency_p99_ms");
  c.Require(m.mean_batch_size >= 0, fmt::format("mean_batch_size = {} (< 0)", m.mean_batch_size));
  c.Require(m.latency_p50_ms >= 0, fmt::format("latency_p50_ms = {} (< 0)", m.latency_p50_ms));
  c.Require(m.latency_p50_ms <= m.latency_p99_ms,
            fmt::format("latency_p50_ms = {} above latency_p99_ms = {}", m.latency_p50_ms,
                        m.latency_p99_ms));
  return c.status();
}

Status Validate(const EpisodeEvent& m) {
  Checker c("EpisodeEvent");
  c.Id(m.embodiment_id, "embodiment_id");
  c.Id(m.episode_id, "episode_id");
  c.Enum(m.event, EpisodeEventKind::kEnd, "event");
  c.Text(m.suite, kMaxNameLength, "suite", false);
  c.Text(m.task, kMaxNameLength, "task", false);
  c.Bound(m.metrics, kMaxMetrics, "metrics");
  for (const Metric& metric : m.metrics) {
    c.Text(metric.name, kMaxNameLength, "metrics.name", true);
    c.Finite(metric.value, fmt::format("metrics[{}]", metric.name));
  }
  return c.status();
}

Status Validate(const ActionChunk& m) {
  Checker c("ActionChunk");
  c.Id(m.embodiment_id, "embodiment_id");
  c.Bound(m.actions, kMaxActionValues, "actions");
  c.Require(m.actions.size() == size_t{m.action_dim} * m.chunk_size,
            fmt::format("actions has {} values, chunk_size {} x action_dim {} expected",
                        m.actions.size(), m.chunk_size, m.action_dim));
  c.Finite(m.actions, "actions");
  return c.status();
}

Status Validate(const Ping& m) {
  Checker c("Ping");
  c.Id(m.sender_id, "sender_id");
  c.Bound(m.payload, kMaxPingBytes, "payload");
  return c.status();
}

uint32_t EmbodimentIdFromName(const std::string& name) {
  uint32_t h = 2166136261u;
  for (unsigned char ch : name) h = (h ^ ch) * 16777619u;
  return h == 0 ? 1 : h;
}

}  // namespace anyact::msg
