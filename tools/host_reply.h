#pragma once
// What `eval offline` and `eval open-loop` share: one request through the model host, returned as
// the client's decoder sees it over the wire (embeddings rounded to fp16, as the server publishes
// them, and the request's own proprioception beside them).

#include <span>
#include <vector>

#include "core/error.h"
#include "embodiments/sdk/decoder.h"
#include "policy_server/model_host.h"
#include "transport/fp16.h"

namespace anyact::tools {

// Owns the reply's buffers that `latent` points into.
struct WireReply {
  policy_server::HostReply host;
  embodiments::sdk::LatentReply latent;
};

// Throws core::RuntimeError when the host rejects the request.
inline void RunThroughHost(policy_server::ModelHost& host, const msg::Observation& request,
                           std::span<const float> proprio, WireReply* out) {
  out->host = std::move(host.Run({&request}).front());
  if (!out->host.ok)
    throw core::RuntimeError("the model host rejected a request: " + out->host.error);
  for (std::vector<float>* v : {&out->host.action_embeddings, &out->host.visual_embeddings})
    for (float& x : *v) x = msg::HalfToFloat(msg::FloatToHalf(x));
  out->latent = {};
  out->latent.tokens = out->host.tokens;
  out->latent.embed_dim = host.embed_dim();
  out->latent.num_visual = host.num_visual();
  out->latent.action_embeddings = out->host.action_embeddings;
  out->latent.visual_embeddings = out->host.visual_embeddings;
  out->latent.proprio = proprio;
}

}  // namespace anyact::tools
