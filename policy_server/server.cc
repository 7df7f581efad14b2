#include "policy_server/server.h"

#include <unistd.h>

#include <condition_variable>
#include <deque>
#include <mutex>

#include "core/clock.h"
#include "core/log.h"
#include "core/stats.h"

namespace anyact::policy_server {
namespace {

uint32_t DefaultServerId() {
  char host[64] = {};
  gethostname(host, sizeof(host) - 1);
  return msg::EmbodimentIdFromName(std::string("server:") + host + ":" + std::to_string(getpid()));
}

// One forward pass for the batch; a request that throws in the model (one the transport's
// checks let through) costs only itself, never the server: alone, each request runs or fails.
std::vector<HostReply> RunBatch(ModelHost& host, const std::vector<const msg::Observation*>& obs) {
  try {
    return host.Run(obs);
  } catch (const std::exception&) {  // which one? each alone, below
  }
  std::vector<HostReply> out(obs.size());
  for (size_t i = 0; i < obs.size(); ++i) {
    try {
      out[i] = host.Run({obs[i]}).at(0);
    } catch (const std::exception& e) {
      const std::string what = e.what();  // libtorch's has its stack trace after the first line
      out[i].ok = false;
      out[i].error = "the model failed: " + what.substr(0, what.find('\n'));
    }
  }
  return out;
}

}  // namespace

struct PolicyServer::State {
  ServerOptions options;
  std::unique_ptr<ModelHost> host;
  std::unique_ptr<transport::Writer<msg::LatentAction>> replies;
  std::unique_ptr<transport::Writer<msg::ServerStatus>> status;
  std::unique_ptr<transport::Reader<msg::Observation>> requests;
  std::mutex mutex;
  std::condition_variable wake;
  Batcher batcher;
  ServerCounts counts;
  uint64_t host_rejected = 0;
  std::deque<double> latencies_ms;  // queue + model of the last requests served
  core::RateLimiter reject_log;
  explicit State(const ServerOptions& o) : options(o), batcher(o.batch) {}
};

PolicyServer::PolicyServer(transport::Participant* participant, const ServerOptions& options)
    : state_(std::make_unique<State>(options)) {
  State& s = *state_;
  if (s.options.server_id == 0) s.options.server_id = DefaultServerId();
  s.host = ModelHost::Load(options.models, options.host);
  s.replies = participant->CreateWriter<msg::LatentAction>(transport::kLatentActionTopic,
                                                           transport::CommandQos());
  s.status = participant->CreateWriter<msg::ServerStatus>(transport::kServerStatusTopic,
                                                          transport::StatusQos());
  transport::ReaderOptions<msg::Observation> ro;
  ro.on_data = [&s](const msg::Observation& o) {
    {
      std::lock_guard lock(s.mutex);
      s.batcher.Push(o, core::SteadyNs());
    }
    s.wake.notify_one();
  };
  s.requests = participant->CreateReader<msg::Observation>(transport::kObservationTopic,
                                                           transport::CommandQos(), std::move(ro));
  core::LogInfo("serving {} (d={}, P={}), max batch {}, max wait {} us", s.host->version(),
                s.host->embed_dim(), s.host->num_visual(), options.batch.max_batch,
                options.batch.max_wait_ns / 1000);
}

PolicyServer::~PolicyServer() { state_->requests.reset(); }

ServerCounts PolicyServer::counts() const {
  std::lock_guard lock(state_->mutex);
  return state_->counts;
}

void PolicyServer::Run(const std::atomic<bool>& stop) {
  State& s = *state_;
  int64_t next_status = 0;
  auto publish_status = [&](msg::ServerState state) {
    msg::ServerStatus st;
    st.server_id = s.options.server_id;
    st.model_version = s.host->version();
    st.state = state;
    std::lock_guard lock(s.mutex);
    st.queue_depth = static_cast<uint32_t>(s.batcher.depth());
    st.requests_served = s.counts.served;
    st.requests_rejected = s.requests->Stats().rejected + s.host_rejected;
    st.batches = s.counts.batches;
    st.mean_batch_size = s.counts.batches ? float(s.counts.batched) / s.counts.batches : 0.f;
    std::vector<double> lat(s.latencies_ms.begin(), s.latencies_ms.end());
    st.latency_p50_ms = lat.empty() ? 0.f : float(core::Percentile(lat, 50));
    st.latency_p99_ms = lat.empty() ? 0.f : float(core::Percentile(lat, 99));
    st.stamp_ns = core::WallNs();
    if (core::Status e = s.status->Write(st); !e.ok()) core::LogWarn("{}", e.message());
  };
  while (!stop.load()) {
    std::vector<QueuedRequest> batch;
    {
      std::unique_lock lock(s.mutex);
      const int64_t now = core::SteadyNs();
      const int64_t due = s.batcher.NextDeadline(now).value_or(now + 50'000'000);
      s.wake.wait_for(lock, std::chrono::nanoseconds(std::max<int64_t>(0, due - now)));
      batch = s.batcher.Pop(core::SteadyNs());
    }
    if (!batch.empty()) {
      std::vector<const msg::Observation*> obs;
      for (const QueuedRequest& q : batch) obs.push_back(&q.observation);
      const int64_t start = core::SteadyNs();
      const std::vector<HostReply> out = RunBatch(*s.host, obs);
      const int64_t end = core::SteadyNs();
      const auto model_us = static_cast<uint32_t>((end - start) / 1000);
      uint64_t served = 0, rejected = 0;
      std::vector<double> lat;
      for (size_t i = 0; i < batch.size(); ++i) {
        const msg::Observation& o = batch[i].observation;
        if (!out[i].ok) {
          ++rejected;
          if (uint64_t suppressed = 0; s.reject_log.Allow(&suppressed))
            core::LogWarn("rejected a request of embodiment {}: {}", o.embodiment_id, out[i].error);
          continue;
        }
        msg::LatentAction a;
        a.embodiment_id = o.embodiment_id;
        a.episode_id = o.episode_id;
        a.step = o.step;
        a.request_id = o.request_id;
        a.tokens = out[i].tokens;
        a.embed_dim = static_cast<uint16_t>(s.host->embed_dim());
        a.num_visual = static_cast<uint16_t>(s.host->num_visual());
        a.precision = msg::Precision::kFp16;
        a.action_embeddings = out[i].action_embeddings;
        a.visual_embeddings = out[i].visual_embeddings;
        a.model_version = s.host->version();
        a.server_stamp_ns = core::WallNs();
        a.queue_us = static_cast<uint32_t>((start - batch[i].arrived_ns) / 1000);
        a.model_us = model_us;
        if (core::Status e = s.replies->Write(a); !e.ok()) {
          core::LogWarn("{}", e.message());
          continue;
        }
        ++served;
        lat.push_back((end - batch[i].arrived_ns) / 1e6);
      }
      std::lock_guard lock(s.mutex);
      s.counts.served += served;
      s.host_rejected += rejected;
      s.counts.rejected = s.host_rejected;
      ++s.counts.batches;
      s.counts.batched += batch.size();
      for (double v : lat) s.latencies_ms.push_back(v);
      while (s.latencies_ms.size() > 2000) s.latencies_ms.pop_front();
    }
    if (const int64_t now = core::SteadyNs(); now >= next_status) {
      publish_status(msg::ServerState::kServing);
      next_status = now + s.options.status_period_ns;
    }
  }
  publish_status(msg::ServerState::kDraining);
  const ServerCounts c = counts();
  core::LogInfo(
      "stopped: {} requests served in {} batches (mean {:.2f}), {} rejected by the "
      "transport, {} by the model host, {} replaced in the queue",
      c.served, c.batches, c.batches ? double(c.batched) / c.batches : 0.0,
      s.requests->Stats().rejected, s.host_rejected, s.batcher.counts().replaced);
}

}  // namespace anyact::policy_server
