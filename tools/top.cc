// anyact top: a live view of every robot and server on the domain, refreshed once a second.

#include <atomic>
#include <map>
#include <mutex>
#include <thread>

#include "core/clock.h"
#include "tools/dds_options.h"
#include "tools/stop_signals.h"
#include "tools/verbs.h"
#include "transport/transport.h"

namespace anyact::tools {
namespace {

std::atomic<bool>& g_stop = StopFlag();

struct TopOptions {
  DdsOptions dds;
  double duration_s = 0;
  bool plain = false;
};

struct RobotRow {
  std::string name = "?";
  float rate_hz = 0;
  uint64_t episode = 0;
  uint32_t step = 0;
  uint64_t chunks = 0, chunks_last = 0;
  int episodes = 0, successes = 0;
  double held = 0, stale = 0, rtt_p50 = 0, rtt_p99 = 0;
};

int Top(const TopOptions& o) {
  auto participant = transport::Participant::Create(ToConfig(o.dds, "anyact-top"));
  std::mutex mutex;
  std::map<uint32_t, RobotRow> robots;
  std::map<uint32_t, msg::ServerStatus> servers;
  transport::ReaderOptions<msg::EmbodimentInfo> io;
  io.on_data = [&](const msg::EmbodimentInfo& i) {
    std::lock_guard lock(mutex);
    robots[i.embodiment_id].name = i.name;
    robots[i.embodiment_id].rate_hz = i.control_rate_hz;
  };
  transport::ReaderOptions<msg::ActionChunk> co;
  co.on_data = [&](const msg::ActionChunk& c) {
    std::lock_guard lock(mutex);
    RobotRow& r = robots[c.embodiment_id];
    r.episode = c.episode_id, r.step = c.step, ++r.chunks;
  };
  transport::ReaderOptions<msg::EpisodeEvent> eo;
  eo.on_data = [&](const msg::EpisodeEvent& e) {
    if (e.event != msg::EpisodeEventKind::kEnd) return;
    std::lock_guard lock(mutex);
    RobotRow& r = robots[e.embodiment_id];
    ++r.episodes, r.successes += e.success;
    for (const auto& m : e.metrics) {
      if (m.name == "held_steps") r.held += m.value;
      if (m.name == "stale_replies") r.stale += m.value;
      if (m.name == "rtt_p50_ms") r.rtt_p50 = m.value;
      if (m.name == "rtt_p99_ms") r.rtt_p99 = m.value;
    }
  };
  transport::ReaderOptions<msg::ServerStatus> so;
  so.on_data = [&](const msg::ServerStatus& s) {
    std::lock_guard lock(mutex);
    servers[s.server_id] = s;
  };
  auto infos = participant->CreateReader<msg::EmbodimentInfo>(
      transport::kEmbodimentInfoTopic, transport::StatusQos(), std::move(io));
  auto chunks = participant->CreateReader<msg::ActionChunk>(transport::kActionChunkTopic,
                                                            transport::SensorQos(), std::move(co));
  auto events = participant->CreateReader<msg::EpisodeEvent>(transport::kEpisodeEventTopic,
                                                             transport::EventQos(), std::move(eo));
  auto status = participant->CreateReader<msg::ServerStatus>(transport::kServerStatusTopic,
                                                             transport::StatusQos(), std::move(so));
  const int64_t end = o.duration_s > 0 ? core::SteadyNs() + int64_t(o.duration_s * 1e9) : INT64_MAX;
  while (!g_stop && core::SteadyNs() < end) {
    std::this_thread::sleep_for(std::chrono::seconds(1));
    std::lock_guard lock(mutex);
    if (!o.plain) std::printf("\033[2J\033[H");
    std::printf("anyact top: domain %u (%s)\n\n", o.dds.domain, o.dds.vendor.c_str());
    std::printf("%-12s %8s %8s %8s %10s %9s %8s %6s %6s %9s %9s\n", "robot", "rate Hz", "replies/s",
                "step", "episodes", "success", "held", "stale", "", "rtt p50", "rtt p99");
    for (auto& [id, r] : robots) {
      std::printf("%-12s %8.1f %8llu %8u %10d %8.0f%% %8.0f %6.0f %6s %8.1fms %8.1fms\n",
                  r.name.c_str(), r.rate_hz,
                  static_cast<unsigned long long>(r.chunks - r.chunks_last), r.step, r.episodes,
                  r.episodes ? 100.0 * r.successes / r.episodes : 0.0, r.held, r.stale, "",
                  r.rtt_p50, r.rtt_p99);
      r.chunks_last = r.chunks;
    }
    std::printf("\n%-12s %-20s %8s %8s %10s %10s %9s %9s %9s\n", "server", "model", "state",
                "queue", "served", "rejected", "batch", "p50", "p99");
    for (const auto& [id, s] : servers) {
      const char* state = s.state == msg::ServerState::kServing    ? "serving"
                          : s.state == msg::ServerState::kDraining ? "stopped"
                                                                   : "starting";
      std::printf("%-12u %-20s %8s %8u %10llu %10llu %9.2f %7.1fms %7.1fms\n", id,
                  s.model_version.c_str(), state, s.queue_depth,
                  static_cast<unsigned long long>(s.requests_served),
                  static_cast<unsigned long long>(s.requests_rejected), s.mean_batch_size,
                  s.latency_p50_ms, s.latency_p99_ms);
    }
    std::fflush(stdout);
  }
  return 0;
}

}  // namespace

void RegisterTop(CLI::App& app) {
  auto* sub = app.add_subcommand("top", "A live view of the robots and servers on the domain");
  auto o = std::make_shared<TopOptions>();
  sub->add_option("--duration", o->duration_s, "exit after this many seconds (0: until Ctrl-C)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1e9));
  sub->add_flag("--plain", o->plain, "append each refresh instead of redrawing the screen");
  AddDdsOptions(sub, &o->dds);
  SetAction(sub, [o] {
    StopOnSignals();
    return Top(*o);
  });
}

}  // namespace anyact::tools
