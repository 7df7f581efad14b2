#include "transport/fastdds/convert.h"

#include "transport/embedding_codec.h"

namespace anyact::transport::fast {
namespace {

namespace w = ::anyact::wire;

static_assert(w::kMaxImageBytes == msg::kMaxImageBytes);
static_assert(w::kMaxProprio == msg::kMaxProprio);
static_assert(w::kMaxInstructionChars == msg::kMaxInstructionChars);
static_assert(w::kMaxEmbeddingBytes == msg::kMaxEmbeddingBytes);
static_assert(w::kMaxActionValues == msg::kMaxActionValues);
static_assert(w::kMaxMetrics == msg::kMaxMetrics);
static_assert(w::kMaxPingBytes == msg::kMaxPingBytes);

// fixed_string would truncate silently; strings were validated to fit before this point.
template <size_t N>
void PutString(const std::string& s, eprosima::fastrtps::fixed_string<N>& dst) {
  dst.assign(s.data(), s.size());
}

template <size_t N>
std::string GetString(const eprosima::fastrtps::fixed_string<N>& src) {
  return std::string(src.c_str(), src.size());
}

void Encode(const std::vector<float>& values, msg::Precision p, std::vector<uint8_t>& out) {
  out.resize(msg::EncodedEmbeddingBytes(values.size(), p));
  msg::EncodeEmbeddings(values, p, out.data());
}

}  // namespace

void ToWire(const msg::Observation& in, w::Observation* out) {
  out->embodiment_id(in.embodiment_id);
  out->episode_id(in.episode_id);
  out->step(in.step);
  out->request_id(in.request_id);
  out->stamp_ns(in.stamp_ns);
  PutString(in.instruction, out->instruction());
  out->image_width(in.image_width);
  out->image_height(in.image_height);
  out->image_channels(in.image_channels);
  out->image_encoding(static_cast<uint8_t>(in.image_encoding));
  out->image() = in.image;
  out->proprio() = in.proprio;
  out->has_history(in.has_history);
  out->history_tokens() = in.history_tokens;
}

bool FromWire(const w::Observation& in, msg::Observation* out, std::string*) {
  out->embodiment_id = in.embodiment_id();
  out->episode_id = in.episode_id();
  out->step = in.step();
  out->request_id = in.request_id();
  out->stamp_ns = in.stamp_ns();
  out->instruction = GetString(in.instruction());
  out->image_width = in.image_width();
  out->image_height = in.image_height();
  out->image_channels = in.image_channels();
  out->image_encoding = static_cast<msg::ImageEncoding>(in.image_encoding());
  out->image = in.image();
  out->proprio = in.proprio();
  out->has_history = in.has_history();
  out->history_tokens = in.history_tokens();
  return true;
}

void ToWire(const msg::LatentAction& in, w::LatentAction* out) {
  out->embodiment_id(in.embodiment_id);
  out->episode_id(in.episode_id);
  out->step(in.step);
  out->request_id(in.request_id);
  out->tokens() = in.tokens;
  out->embed_dim(in.embed_dim);
  out->num_visual(in.num_visual);
  out->precision(static_cast<uint8_t>(in.precision));
  Encode(in.action_embeddings, in.precision, out->action_embeddings());
  Encode(in.visual_embeddings, in.precision, out->visual_embeddings());
  PutString(in.model_version, out->model_version());
  out->server_stamp_ns(in.server_stamp_ns);
  out->queue_us(in.queue_us);
  out->model_us(in.model_us);
}

bool FromWire(const w::LatentAction& in, msg::LatentAction* out, std::string* why) {
  out->embodiment_id = in.embodiment_id();
  out->episode_id = in.episode_id();
  out->step = in.step();
  out->request_id = in.request_id();
  out->tokens = in.tokens();
  out->embed_dim = in.embed_dim();
  out->num_visual = in.num_visual();
  out->precision = static_cast<msg::Precision>(in.precision());
  out->model_version = GetString(in.model_version());
  out->server_stamp_ns = in.server_stamp_ns();
  out->queue_us = in.queue_us();
  out->model_us = in.model_us();
  const auto& a = in.action_embeddings();
  const auto& v = in.visual_embeddings();
  return msg::DecodeEmbeddings(a.data(), a.size(), out->precision, &out->action_embeddings, why) &&
         msg::DecodeEmbeddings(v.data(), v.size(), out->precision, &out->visual_embeddings, why);
}

void ToWire(const msg::EmbodimentInfo& in, w::EmbodimentInfo* out) {
  out->embodiment_id(in.embodiment_id);
  PutString(in.name, out->name());
  out->kind(static_cast<uint8_t>(in.kind));
  out->action_dim(in.action_dim);
  out->chunk_size(in.chunk_size);
  out->control_rate_hz(in.control_rate_hz);
  PutString(in.camera, out->camera());
  out->image_width(in.image_width);
  out->image_height(in.image_height);
  PutString(in.decoder_version, out->decoder_version());
  out->stamp_ns(in.stamp_ns);
}

bool FromWire(const w::EmbodimentInfo& in, msg::EmbodimentInfo* out, std::string*) {
  out->embodiment_id = in.embodiment_id();
  out->name = GetString(in.name());
  out->kind = static_cast<msg::EmbodimentKind>(in.kind());
  out->action_dim = in.action_dim();
  out->chunk_size = in.chunk_size();
  out->control_rate_hz = in.control_rate_hz();
  out->camera = GetString(in.camera());
  out->image_width = in.image_width();
  out->image_height = in.image_height();
  out->decoder_version = GetString(in.decoder_version());
  out->stamp_ns = in.stamp_ns();
  return true;
}

void ToWire(const msg::ServerStatus& in, w::ServerStatus* out) {
  out->server_id(in.server_id);
  PutString(in.model_version, out->model_version());
  out->state(static_cast<uint8_t>(in.state));
  out->queue_depth(in.queue_depth);
  out->requests_served(in.requests_served);
  out->requests_rejected(in.requests_rejected);
  out->batches(in.batches);
  out->mean_batch_size(in.mean_batch_size);
  out->latency_p50_ms(in.latency_p50_ms);
  out->latency_p99_ms(in.latency_p99_ms);
  out->stamp_ns(in.stamp_ns);
}

bool FromWire(const w::ServerStatus& in, msg::ServerStatus* out, std::string*) {
  out->server_id = in.server_id();
  out->model_version = GetString(in.model_version());
  out->state = static_cast<msg::ServerState>(in.state());
  out->queue_depth = in.queue_depth();
  out->requests_served = in.requests_served();
  out->requests_rejected = in.requests_rejected();
  out->batches = in.batches();
  out->mean_batch_size = in.mean_batch_size();
  out->latency_p50_ms = in.latency_p50_ms();
  out->latency_p99_ms = in.latency_p99_ms();
  out->stamp_ns = in.stamp_ns();
  return true;
}

void ToWire(const msg::EpisodeEvent& in, w::EpisodeEvent* out) {
  out->embodiment_id(in.embodiment_id);
  out->episode_id(in.episode_id);
  out->event(static_cast<uint8_t>(in.event));
  PutString(in.suite, out->suite());
  PutString(in.task, out->task());
  out->trial(in.trial);
  out->success(in.success);
  out->steps(in.steps);
  out->metrics().resize(in.metrics.size());
  for (size_t i = 0; i < in.metrics.size(); ++i) {
    PutString(in.metrics[i].name, out->metrics()[i].name());
    out->metrics()[i].value(in.metrics[i].value);
  }
  out->stamp_ns(in.stamp_ns);
}

bool FromWire(const w::EpisodeEvent& in, msg::EpisodeEvent* out, std::string*) {
  out->embodiment_id = in.embodiment_id();
  out->episode_id = in.episode_id();
  out->event = static_cast<msg::EpisodeEventKind>(in.event());
  out->suite = GetString(in.suite());
  out->task = GetString(in.task());
  out->trial = in.trial();
  out->success = in.success();
  out->steps = in.steps();
  out->metrics.clear();
  for (const auto& m : in.metrics()) out->metrics.push_back({GetString(m.name()), m.value()});
  out->stamp_ns = in.stamp_ns();
  return true;
}

void ToWire(const msg::ActionChunk& in, w::ActionChunk* out) {
  out->embodiment_id(in.embodiment_id);
  out->episode_id(in.episode_id);
  out->step(in.step);
  out->request_id(in.request_id);
  out->action_dim(in.action_dim);
  out->chunk_size(in.chunk_size);
  out->actions() = in.actions;
  out->stamp_ns(in.stamp_ns);
}

bool FromWire(const w::ActionChunk& in, msg::ActionChunk* out, std::string*) {
  out->embodiment_id = in.embodiment_id();
  out->episode_id = in.episode_id();
  out->step = in.step();
  out->request_id = in.request_id();
  out->action_dim = in.action_dim();
  out->chunk_size = in.chunk_size();
  out->actions = in.actions();
  out->stamp_ns = in.stamp_ns();
  return true;
}

void ToWire(const msg::Ping& in, w::Ping* out) {
  out->sender_id(in.sender_id);
  out->seq(in.seq);
  out->stamp_ns(in.stamp_ns);
  out->payload() = in.payload;
}

bool FromWire(const w::Ping& in, msg::Ping* out, std::string*) {
  out->sender_id = in.sender_id();
  out->seq = in.seq();
  out->stamp_ns = in.stamp_ns();
  out->payload = in.payload();
  return true;
}

}  // namespace anyact::transport::fast
