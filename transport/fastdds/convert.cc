#include "transport/fastdds/convert.h"

#include "transport/embedding_codec.h"
#include "transport/wire_fields.h"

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

// fixed_string would truncate silently; strings were validated to fit, and to hold no NUL, before
// this point. Assigned as a C string: Fast DDS 2.9's assign(data, n) writes no terminator, so a
// reused wire sample kept the tail of a longer earlier string, which c_str() (what CDR sends)
// then carried, or which overflowed the payload sized from size(): the write failed.
template <size_t N>
void PutString(const std::string& s, eprosima::fastrtps::fixed_string<N>& dst) {
  dst = s.c_str();
}

template <size_t N>
std::string GetString(const eprosima::fastrtps::fixed_string<N>& src) {
  return std::string(src.c_str(), src.size());
}

void Encode(const std::vector<float>& values, msg::Precision p, std::vector<uint8_t>& out) {
  out.resize(msg::EncodedEmbeddingBytes(values.size(), p));
  msg::EncodeEmbeddings(values, p, out.data());
}

// The fields outside the one-to-one lists; nothing for most types.
template <typename M, typename W>
void PutRest(const M&, W*) {}
template <typename W, typename M>
bool GetRest(const W&, M*, std::string*) {
  return true;
}

void PutRest(const msg::LatentAction& in, w::LatentAction* out) {
  Encode(in.action_embeddings, in.precision, out->action_embeddings());
  Encode(in.visual_embeddings, in.precision, out->visual_embeddings());
}

bool GetRest(const w::LatentAction& in, msg::LatentAction* out, std::string* why) {
  const auto& a = in.action_embeddings();
  const auto& v = in.visual_embeddings();
  return msg::DecodeEmbeddings(a.data(), a.size(), out->precision, &out->action_embeddings, why) &&
         msg::DecodeEmbeddings(v.data(), v.size(), out->precision, &out->visual_embeddings, why);
}

void PutRest(const msg::EpisodeEvent& in, w::EpisodeEvent* out) {
  out->metrics().resize(in.metrics.size());
  for (size_t i = 0; i < in.metrics.size(); ++i) {
    PutString(in.metrics[i].name, out->metrics()[i].name());
    out->metrics()[i].value(in.metrics[i].value);
  }
}

bool GetRest(const w::EpisodeEvent& in, msg::EpisodeEvent* out, std::string*) {
  out->metrics.clear();
  for (const auto& m : in.metrics()) out->metrics.push_back({GetString(m.name()), m.value()});
  return true;
}

}  // namespace

#define PUT_S(f) out->f(in.f);
#define PUT_STR(f) PutString(in.f, out->f());
#define PUT_E(f) out->f(static_cast<uint8_t>(in.f));
#define PUT_SEQ(f) out->f() = in.f;
#define PUT_TOK(f) out->f() = in.f;
#define GET_S(f) out->f = in.f();
#define GET_STR(f) out->f = GetString(in.f());
#define GET_E(f) out->f = static_cast<decltype(out->f)>(in.f());
#define GET_SEQ(f) out->f = std::move(in.f());
#define GET_TOK(f) out->f = in.f();

#define ANYACT_FAST_CONVERT_DEF(T)                              \
  void ToWire(const msg::T& in, w::T* out) {                    \
    ANYACT_FIELDS_##T(PUT_S, PUT_STR, PUT_E, PUT_SEQ, PUT_TOK); \
    PutRest(in, out);                                           \
  }                                                             \
  bool FromWire(w::T& in, msg::T* out, std::string* why) {      \
    ANYACT_FIELDS_##T(GET_S, GET_STR, GET_E, GET_SEQ, GET_TOK); \
    return GetRest(in, out, why);                               \
  }
ANYACT_WIRE_TYPES(ANYACT_FAST_CONVERT_DEF)

}  // namespace anyact::transport::fast
