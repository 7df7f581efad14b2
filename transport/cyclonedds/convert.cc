#include "transport/cyclonedds/convert.h"

#include <cstring>

#include "transport/embedding_codec.h"
#include "transport/wire_fields.h"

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

// Outgoing sequences borrow the message's buffer: no copy before serialisation.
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

// The fields outside the one-to-one lists; nothing for most types.
template <typename M, typename W>
void PutRest(const M&, W*, Scratch*) {}
template <typename W, typename M>
bool GetRest(const W&, M*, std::string*) {
  return true;
}

void PutRest(const msg::LatentAction& in, anyact_wire_LatentAction* out, Scratch* scratch) {
  EncodeInto(in.action_embeddings, in.precision, &scratch->first, &out->action_embeddings);
  EncodeInto(in.visual_embeddings, in.precision, &scratch->second, &out->visual_embeddings);
}

bool GetRest(const anyact_wire_LatentAction& in, msg::LatentAction* out, std::string* why) {
  return msg::DecodeEmbeddings(in.action_embeddings._buffer, in.action_embeddings._length,
                               out->precision, &out->action_embeddings, why) &&
         msg::DecodeEmbeddings(in.visual_embeddings._buffer, in.visual_embeddings._length,
                               out->precision, &out->visual_embeddings, why);
}

void PutRest(const msg::EpisodeEvent& in, anyact_wire_EpisodeEvent* out, Scratch* scratch) {
  scratch->metrics.resize(in.metrics.size());
  for (size_t i = 0; i < in.metrics.size(); ++i) {
    PutString(in.metrics[i].name, scratch->metrics[i].name);
    scratch->metrics[i].value = in.metrics[i].value;
  }
  Borrow(scratch->metrics, &out->metrics);
}

bool GetRest(const anyact_wire_EpisodeEvent& in, msg::EpisodeEvent* out, std::string*) {
  out->metrics.clear();
  for (uint32_t i = 0; i < in.metrics._length; ++i) {
    out->metrics.push_back({GetString(in.metrics._buffer[i].name), in.metrics._buffer[i].value});
  }
  return true;
}

}  // namespace

#define PUT_S(f) out->f = in.f;
#define PUT_STR(f) PutString(in.f, out->f);
#define PUT_E(f) out->f = static_cast<uint8_t>(in.f);
#define PUT_SEQ(f) Borrow(in.f, &out->f);
#define PUT_TOK(f) std::copy(in.f.begin(), in.f.end(), out->f);
#define GET_S(f) out->f = in.f;
#define GET_STR(f) out->f = GetString(in.f);
#define GET_E(f) out->f = static_cast<decltype(out->f)>(in.f);
#define GET_SEQ(f) Copy(in.f, &out->f);
#define GET_TOK(f) std::copy(std::begin(in.f), std::end(in.f), out->f.begin());

#define ANYACT_CYCLONE_CONVERT_DEF(T)                                       \
  void ToWire(const msg::T& in, anyact_wire_##T* out, Scratch* scratch) {   \
    ANYACT_FIELDS_##T(PUT_S, PUT_STR, PUT_E, PUT_SEQ, PUT_TOK);             \
    PutRest(in, out, scratch);                                              \
  }                                                                         \
  bool FromWire(const anyact_wire_##T& in, msg::T* out, std::string* why) { \
    ANYACT_FIELDS_##T(GET_S, GET_STR, GET_E, GET_SEQ, GET_TOK);             \
    return GetRest(in, out, why);                                           \
  }
ANYACT_WIRE_TYPES(ANYACT_CYCLONE_CONVERT_DEF)

}  // namespace anyact::transport::cyclone
