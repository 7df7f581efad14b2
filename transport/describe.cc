#include "transport/describe.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

namespace anyact::msg {
namespace {

// The first few values of a vector, then the count: "[0.1, 0.2, 0.3, ...] (64)".
std::string Head(const std::vector<float>& v, size_t n = 4) {
  std::vector<float> head(v.begin(), v.begin() + static_cast<long>(std::min(n, v.size())));
  return fmt::format("{:.3g}{} ({})", fmt::join(head, ", "), v.size() > n ? ", ..." : "", v.size());
}

std::string TokensText(const Tokens& t) {
  return fmt::format("<{}><{}><{}><{}>", int{t[0]}, int{t[1]}, int{t[2]}, int{t[3]});
}

}  // namespace

std::string Describe(const Observation& m) {
  return fmt::format(
      "Observation embodiment={:08x} episode={} step={} request={} image={}x{}x{} ({} B) "
      "proprio={} history={} instruction=\"{}\"",
      m.embodiment_id, m.episode_id, m.step, m.request_id, m.image_width, m.image_height,
      int{m.image_channels}, m.image.size(), Head(m.proprio),
      m.has_history ? TokensText(m.history_tokens) : "none", m.instruction);
}

std::string Describe(const LatentAction& m) {
  return fmt::format(
      "LatentAction embodiment={:08x} episode={} step={} request={} tokens={} d={} P={} {} "
      "model={} queue={}us model={}us",
      m.embodiment_id, m.episode_id, m.step, m.request_id, TokensText(m.tokens), m.embed_dim,
      m.num_visual, m.precision == Precision::kFp16 ? "fp16" : "fp32", m.model_version, m.queue_us,
      m.model_us);
}

std::string Describe(const EmbodimentInfo& m) {
  return fmt::format(
      "EmbodimentInfo embodiment={:08x} name={} kind={} action_dim={} chunk={} rate={}Hz "
      "camera={} image={}x{} decoder={}",
      m.embodiment_id, m.name, static_cast<int>(m.kind), m.action_dim, m.chunk_size,
      m.control_rate_hz, m.camera, m.image_width, m.image_height, m.decoder_version);
}

std::string Describe(const ServerStatus& m) {
  return fmt::format(
      "ServerStatus server={:08x} model={} state={} queue={} served={} rejected={} batches={} "
      "mean_batch={:.2f} p50={:.2f}ms p99={:.2f}ms",
      m.server_id, m.model_version, static_cast<int>(m.state), m.queue_depth, m.requests_served,
      m.requests_rejected, m.batches, m.mean_batch_size, m.latency_p50_ms, m.latency_p99_ms);
}

std::string Describe(const EpisodeEvent& m) {
  std::string metrics;
  for (const auto& x : m.metrics) metrics += fmt::format(" {}={:.3g}", x.name, x.value);
  return fmt::format(
      "EpisodeEvent embodiment={:08x} episode={} {} suite={} task={} trial={} "
      "success={} steps={}{}",
      m.embodiment_id, m.episode_id, m.event == EpisodeEventKind::kStart ? "start" : "end", m.suite,
      m.task, m.trial, m.success, m.steps, metrics);
}

std::string Describe(const ActionChunk& m) {
  return fmt::format("ActionChunk embodiment={:08x} episode={} step={} request={} {}x{} {}",
                     m.embodiment_id, m.episode_id, m.step, m.request_id, m.chunk_size,
                     m.action_dim, Head(m.actions));
}

std::string Describe(const Ping& m) {
  return fmt::format("Ping sender={:08x} seq={} payload={} B", m.sender_id, m.seq,
                     m.payload.size());
}

}  // namespace anyact::msg
