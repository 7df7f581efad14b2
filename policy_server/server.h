#pragma once
// The policy server's process loop: every embodiment's Observations in, validated (the transport
// rejects and counts malformed samples), queued one per embodiment, served in batches by the
// model host, and each reply published as that embodiment's LatentAction with the request's ids
// echoed. Stateless per request: history travels in the Observation. ServerStatus about once a
// second.
//
//   PolicyServer server(participant.get(), options);   // loads the models
//   server.Run(stop);                                   // until stop is set (Ctrl-C)

#include <atomic>
#include <cstdint>
#include <memory>
#include <string>

#include "policy_server/batcher.h"
#include "policy_server/model_host.h"
#include "transport/transport.h"

namespace anyact::policy_server {

struct ServerOptions {
  std::string models;
  BatcherParams batch;
  HostOptions host;
  int64_t status_period_ns = 1'000'000'000;
  uint32_t server_id = 0;  // 0: derived from host and pid
};

struct ServerCounts {
  uint64_t served = 0, rejected = 0, batches = 0, batched = 0;
};

class PolicyServer {
 public:
  PolicyServer(transport::Participant* participant, const ServerOptions& options);
  ~PolicyServer();
  // Serves until `stop` is true; then publishes a draining status and returns.
  void Run(const std::atomic<bool>& stop);
  ServerCounts counts() const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace anyact::policy_server
