#pragma once
// The models a policy server runs, behind a header without libtorch: the frozen backbone, the
// generalist policy and its vocabulary, loaded from a models folder. One call serves one batch.
//
//   auto host = ModelHost::Load("models/default", {.seed = 7});
//   std::vector<HostReply> replies = host->Run(observations);   // one forward for the batch

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "transport/messages.h"

namespace anyact::policy_server {

struct HostOptions {
  double temperature = 0.75;  // UniVLA's sampling; 0 for greedy
  double top_p = 0.9;
  uint64_t seed = 0;  // with a request's ids, seeds its draws (same ids, same tokens)
  int threads = 2;
};

struct HostReply {
  bool ok = false;
  std::string error;  // why a request could not be served (a bad image, say)
  msg::Tokens tokens{};
  std::vector<float> action_embeddings;  // N x d
  std::vector<float> visual_embeddings;  // P x d
};

class ModelHost {
 public:
  virtual ~ModelHost() = default;
  // Throws core::ConfigError for a folder the wire cannot carry (token count or codebook size
  // other than the wire's) and core::RuntimeError for unreadable files.
  static std::unique_ptr<ModelHost> Load(const std::string& dir, const HostOptions& options);
  // One reply per observation, in order.
  virtual std::vector<HostReply> Run(const std::vector<const msg::Observation*>& batch) = 0;
  virtual int embed_dim() const = 0;
  virtual int num_visual() const = 0;
  virtual const std::string& version() const = 0;
};

}  // namespace anyact::policy_server
