#include "transport/cyclonedds/convert.h"

#include <cstring>

#include "transport/embedding_codec.h"

namespace anyact::transport::cyclone {
namespace {

static_assert(anyact_wire_kMaxImageBytes == msg::kMaxImageBytes);
static_assert(anyact_wire_kMaxProprio == msg::kMaxProprio);
static_assert(anyact_wire_kMaxInstructionChars == msg::kMaxInstructionChars);
static_assert(anyact_wire_kMaxEmbeddingBytes == msg::kMaxEmbeddingBytes);
static_assert(anyact_wire_kMaxActionValues == msg::kMaxActionValues);
static_assert(anyact_wire_kMaxMetrics == msg::kMaxMetrics);
static_assert(anyact_wire_kMaxPingBytes == msg::kMaxPingBytes);

// Strings were validated to fit; copy with the terminating NUL.
template <size_t N>
void PutString(const std::string& s, char (&dst)[N]) {
  const size_t n = std::min(s.size(), N - 1);
  std::memcpy(dst, s.data(), n);
  dst[n] = '\0';
}

template <size_t N>
std::string GetString(const char (&src)[N]) {
  return std::string(src, strnlen(src, N));
}

template <typename Seq, typename V>
void Borrow(const std::vector<V>& v, Seq* seq) {
  seq->_buffer = const_cast<V*>(v.data());
  seq->_length = seq->_maximum = static_cast<uint32_t>(v.size());
  seq->_release = false;
}

template <typename V, typename Seq>
void Copy(const Seq& seq, std::vector<V>* v) {
  v->assign(seq._buffer, seq._buffer + seq._length);
}

template <typename Seq>
void EncodeInto(const std::vector<float>& values, msg::Precision p, std::vector<uint8_t>* buf,
                Seq* seq) {
  buf->resize(msg::EncodedEmbeddingBytes(values.size(), p));
  msg::EncodeEmbeddings(values, p, buf->data());
  Borrow(*buf, seq);
}

template <size_t N>
void PutTokens(const msg::Tokens& t, uint8_t (&dst)[N]) {
  std::copy(t.begin(), t.end(), dst);
}

template <size_t N>
msg::Tokens GetTokens(const uint8_t (&src)[N]) {
  msg::Tokens t;
  std::copy(src, src + N, t.begin());
  return t;
}

}  // namespace

void ToWire(const msg::Observation& in, anyact_wire_Observation* out, Scratch*) {
  out->embodiment_id = in.embodiment_id;
  out->episode_id = in.episode_id;
  out->step = in.step;
  out->request_id = in.request_id;
  out->stamp_ns = in.stamp_ns;
  PutString(in.instruction, out->instruction);
  out->image_width = in.image_width;
  out->image_height = in.image_height;
  out->image_channels = in.image_channels;
  out->image_encoding = static_cast<uint8_t>(in.image_encoding);
  Borrow(in.image, &out->image);
  Borrow(in.proprio, &out->proprio);
  out->has_history = in.has_history;
  PutTokens(in.history_tokens, out->history_tokens);
}

bool FromWire(const anyact_wire_Observation& in, msg::Observation* out, std::string*) {
  out->embodiment_id = in.embodiment_id;
  out->episode_id = in.episode_id;
  out->step = in.step;
  out->request_id = in.request_id;
  out->stamp_ns = in.stamp_ns;
  out->instruction = GetString(in.instruction);
  out->image_width = in.image_width;
  out->image_height = in.image_height;
  out->image_channels = in.image_channels;
  out->image_encoding = static_cast<msg::ImageEncoding>(in.image_encoding);
  Copy(in.image, &out->image);
  Copy(in.proprio, &out->proprio);
  out->has_history = in.has_history;
  out->history_tokens = GetTokens(in.history_tokens);
  return true;
}

void ToWire(const msg::LatentAction& in, anyact_wire_LatentAction* out, Scratch* scratch) {
  out->embodiment_id = in.embodiment_id;
  out->episode_id = in.episode_id;
  out->step = in.step;
  out->request_id = in.request_id;
  PutTokens(in.tokens, out->tokens);
  out->embed_dim = in.embed_dim;
  out->num_visual = in.num_visual;
  out->precision = static_cast<uint8_t>(in.precision);
  EncodeInto(in.action_embeddings, in.precision, &scratch->first, &out->action_embeddings);
  EncodeInto(in.visual_embeddings, in.precision, &scratch->second, &out->visual_embeddings);
  PutString(in.model_version, out->model_version);
  out->server_stamp_ns = in.server_stamp_ns;
  out->queue_us = in.queue_us;
  out->model_us = in.model_us;
}

bool FromWire(const anyact_wire_LatentAction& in, msg::LatentAction* out, std::string* why) {
  out->embodiment_id = in.embodiment_id;
  out->episode_id = in.episode_id;
  out->step = in.step;
  out->request_id = in.request_id;
  out->tokens = GetTokens(in.tokens);
  out->embed_dim = in.embed_dim;
  out->num_visual = in.num_visual;
  out->precision = static_cast<msg::Precision>(in.precision);
  out->model_version = GetString(in.model_version);
  out->server_stamp_ns = in.server_stamp_ns;
  out->queue_us = in.queue_us;
  out->model_us = in.model_us;
  return msg::DecodeEmbeddings(in.action_embeddings._buffer, in.action_embeddings._length,
                               out->precision, &out->action_embeddings, why) &&
         msg::DecodeEmbeddings(in.visual_embeddings._buffer, in.visual_embeddings._length,
                               out->precision, &out->visual_embeddings, why);
}

void ToWire(const msg::EmbodimentInfo& in, anyact_wire_EmbodimentInfo* out, Scratch*) {
  out->embodiment_id = in.embodiment_id;
  PutString(in.name, out->name);
  out->kind = static_cast<uint8_t>(in.kind);
  out->action_dim = in.action_dim;
  out->chunk_size = in.chunk_size;
  out->control_rate_hz = in.control_rate_hz;
  PutString(in.camera, out->camera);
  out->image_width = in.image_width;
  out->image_height = in.image_height;
  PutString(in.decoder_version, out->decoder_version);
  out->stamp_ns = in.stamp_ns;
}

bool FromWire(const anyact_wire_EmbodimentInfo& in, msg::EmbodimentInfo* out, std::string*) {
  out->embodiment_id = in.embodiment_id;
  out->name = GetString(in.name);
  out->kind = static_cast<msg::EmbodimentKind>(in.kind);
  out->action_dim = in.action_dim;
  out->chunk_size = in.chunk_size;
  out->control_rate_hz = in.control_rate_hz;
  out->camera = GetString(in.camera);
  out->image_width = in.image_width;
  out->image_height = in.image_height;
  out->decoder_version = GetString(in.decoder_version);
  out->stamp_ns = in.stamp_ns;
  return true;
}

void ToWire(const msg::ServerStatus& in, anyact_wire_ServerStatus* out, Scratch*) {
  out->server_id = in.server_id;
  PutString(in.model_version, out->model_version);
  out->state = static_cast<uint8_t>(in.state);
  out->queue_depth = in.queue_depth;
  out->requests_served = in.requests_served;
  out->requests_rejected = in.requests_rejected;
  out->batches = in.batches;
  out->mean_batch_size = in.mean_batch_size;
  out->latency_p50_ms = in.latency_p50_ms;
  out->latency_p99_ms = in.latency_p99_ms;
  out->stamp_ns = in.stamp_ns;
}

bool FromWire(const anyact_wire_ServerStatus& in, msg::ServerStatus* out, std::string*) {
  out->server_id = in.server_id;
  out->model_version = GetString(in.model_version);
  out->state = static_cast<msg::ServerState>(in.state);
  out->queue_depth = in.queue_depth;
  out->requests_served = in.requests_served;
  out->requests_rejected = in.requests_rejected;
  out->batches = in.batches;
  out->mean_batch_size = in.mean_batch_size;
  out->latency_p50_ms = in.latency_p50_ms;
  out->latency_p99_ms = in.latency_p99_ms;
  out->stamp_ns = in.stamp_ns;
  return true;
}

void ToWire(const msg::EpisodeEvent& in, anyact_wire_EpisodeEvent* out, Scratch* scratch) {
  out->embodiment_id = in.embodiment_id;
  out->episode_id = in.episode_id;
  out->event = static_cast<uint8_t>(in.event);
  PutString(in.suite, out->suite);
  PutString(in.task, out->task);
  out->trial = in.trial;
  out->success = in.success;
  out->steps = in.steps;
  scratch->metrics.resize(in.metrics.size());
  for (size_t i = 0; i < in.metrics.size(); ++i) {
    PutString(in.metrics[i].name, scratch->metrics[i].name);
    scratch->metrics[i].value = in.metrics[i].value;
  }
  Borrow(scratch->metrics, &out->metrics);
  out->stamp_ns = in.stamp_ns;
}

bool FromWire(const anyact_wire_EpisodeEvent& in, msg::EpisodeEvent* out, std::string*) {
  out->embodiment_id = in.embodiment_id;
  out->episode_id = in.episode_id;
  out->event = static_cast<msg::EpisodeEventKind>(in.event);
  out->suite = GetString(in.suite);
  out->task = GetString(in.task);
  out->trial = in.trial;
  out->success = in.success;
  out->steps = in.steps;
  out->metrics.clear();
  for (uint32_t i = 0; i < in.metrics._length; ++i) {
    out->metrics.push_back({GetString(in.metrics._buffer[i].name), in.metrics._buffer[i].value});
  }
  out->stamp_ns = in.stamp_ns;
  return true;
}

void ToWire(const msg::ActionChunk& in, anyact_wire_ActionChunk* out, Scratch*) {
  out->embodiment_id = in.embodiment_id;
  out->episode_id = in.episode_id;
  out->step = in.step;
  out->request_id = in.request_id;
  out->action_dim = in.action_dim;
  out->chunk_size = in.chunk_size;
  Borrow(in.actions, &out->actions);
  out->stamp_ns = in.stamp_ns;
}

bool FromWire(const anyact_wire_ActionChunk& in, msg::ActionChunk* out, std::string*) {
  out->embodiment_id = in.embodiment_id;
  out->episode_id = in.episode_id;
  out->step = in.step;
  out->request_id = in.request_id;
  out->action_dim = in.action_dim;
  out->chunk_size = in.chunk_size;
  Copy(in.actions, &out->actions);
  out->stamp_ns = in.stamp_ns;
  return true;
}

void ToWire(const msg::Ping& in, anyact_wire_Ping* out, Scratch*) {
  out->sender_id = in.sender_id;
  out->seq = in.seq;
  out->stamp_ns = in.stamp_ns;
  Borrow(in.payload, &out->payload);
}

bool FromWire(const anyact_wire_Ping& in, msg::Ping* out, std::string*) {
  out->sender_id = in.sender_id;
  out->seq = in.seq;
  out->stamp_ns = in.stamp_ns;
  Copy(in.payload, &out->payload);
  return true;
}

}  // namespace anyact::transport::cyclone
