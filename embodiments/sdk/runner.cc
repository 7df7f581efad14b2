#include "embodiments/sdk/runner.h"

#include <chrono>
#include <optional>
#include <thread>

#include "core/clock.h"
#include "core/error.h"
#include "core/log.h"
#include "core/stats.h"
#include "embodiments/sdk/reply_matcher.h"
#include "embodiments/sdk/token_history.h"

namespace anyact::embodiments::sdk {
namespace {

uint32_t Fnv32(const std::string& s) {
  uint32_t h = 2166136261u;
  for (unsigned char c : s) h = (h ^ c) * 16777619u;
  return h;
}

msg::EmbodimentKind WireKind(EmbodimentKind k) {
  switch (k) {
    case EmbodimentKind::kArm:
      return msg::EmbodimentKind::kArm;
    case EmbodimentKind::kNavigation:
      return msg::EmbodimentKind::kNavigation;
    case EmbodimentKind::kVideoOnly:
      return msg::EmbodimentKind::kHand;
    case EmbodimentKind::kOther:
      return msg::EmbodimentKind::kOther;
  }
  return msg::EmbodimentKind::kOther;
}

}  // namespace

ClockMode ParseClockMode(const std::string& text) {
  if (text == "sim") return ClockMode::kSim;
  if (text == "wall") return ClockMode::kWall;
  throw core::ConfigError("command line", "--clock", text, "must be sim or wall");
}

uint64_t EpisodeId(const std::string& suite, uint64_t episode_base, const sim::EpisodeSpec& e) {
  return episode_base + (uint64_t{Fnv32(suite)} << 32) + (uint64_t(e.task) << 16) +
         uint64_t(e.trial);
}

msg::Observation MakeRequest(uint32_t embodiment_id, uint64_t episode, uint32_t step,
                             const sim::EnvObservation& obs,
                             const std::optional<msg::Tokens>& history) {
  msg::Observation o;
  o.embodiment_id = embodiment_id;
  o.episode_id = episode;
  o.step = step;
  o.instruction = obs.instruction;
  o.image_width = static_cast<uint16_t>(obs.width);
  o.image_height = static_cast<uint16_t>(obs.height);
  o.image = obs.rgb;
  o.proprio = obs.proprio;
  o.has_history = history.has_value();
  if (history) o.history_tokens = *history;
  return o;
}

float StateHashMetric(uint64_t h) {
  return static_cast<float>((h ^ (h >> 24) ^ (h >> 48)) & 0xffffffu);
}

// Failed writes of one request in a row before its episode ends as an error.
constexpr int kMaxWriteFailures = 3;

struct Runner::State {
  EmbodimentSpec spec;
  sim::Environment* env;
  Decoder* decoder;
  RunnerOptions options;
  std::unique_ptr<transport::Writer<msg::Observation>> requests;
  std::unique_ptr<transport::Reader<msg::LatentAction>> replies;
  std::unique_ptr<transport::Writer<msg::EmbodimentInfo>> info;
  std::unique_ptr<transport::Writer<msg::EpisodeEvent>> events;
  std::unique_ptr<transport::Writer<msg::ActionChunk>> chunks;
  ReplyMatcher matcher;
  DeadlineWatchdog watchdog;
  uint64_t next_request_id;
  int64_t sent_ns = 0;
  double sent_encode_us = 0;        // the outstanding request's encode time
  std::vector<float> sent_proprio;  // the outstanding request's proprioception, for its decoder
  bool holding_logged = false;
  uint32_t domain = 0;     // for the waiting message
  int write_failures = 0;  // consecutive failed writes of the outstanding request
  std::string send_error;  // set when the request cannot be sent: the episode ends as an error
  State(const EmbodimentSpec& s, sim::Environment* e, Decoder* d, const RunnerOptions& o)
      : spec(s),
        env(e),
        decoder(d),
        options(o),
        matcher(s.id),
        watchdog(o.watchdog),
        // Request ids grow across runs too, so a reply from an earlier run is never accepted.
        next_request_id(static_cast<uint64_t>(core::WallNs())) {}

  void Send(const sim::EnvObservation& obs, uint64_t episode, uint32_t step,
            const std::optional<msg::Tokens>& history) {
    const int64_t start = core::SteadyNs();
    msg::Observation o = MakeRequest(spec.id, episode, step, obs, history);
    o.request_id = ++next_request_id;
    o.stamp_ns = core::WallNs();
    sent_ns = core::SteadyNs();
    sent_encode_us = (sent_ns - start) / 1e3;
    sent_proprio = obs.proprio;
    matcher.Sent({o.embodiment_id, o.episode_id, o.step, o.request_id});
    watchdog.RequestSent(sent_ns);
    const core::Status s = requests->Write(o);
    if (s.ok()) {
      write_failures = 0;
      return;
    }
    // An invalid request fails every time; another failure is retried with the resends, and
    // reported once.
    if (++write_failures == 1)
      core::LogWarn("{}: cannot send step {}: {}", spec.name, step, s.message());
    if (s.code() == core::StatusCode::kInvalidArgument || write_failures >= kMaxWriteFailures)
      send_error = s.message();
  }

  // Waits until `until_ns` (steady) for the outstanding request's reply; foreign and stale
  // replies are counted by the matcher and never returned.
  std::optional<msg::LatentAction> Await(int64_t until_ns, EpisodeReport* report) {
    std::vector<msg::LatentAction> got;
    while (true) {
      got.clear();
      replies->Take(&got);
      for (msg::LatentAction& a : got) {
        const ReplyVerdict v = matcher.Match({a.embodiment_id, a.episode_id, a.step, a.request_id});
        if (v == ReplyVerdict::kStale || v == ReplyVerdict::kUnsolicited) ++report->stale_replies;
        if (v == ReplyVerdict::kAccepted) return std::move(a);
      }
      const int64_t now = core::SteadyNs();
      if (now >= until_ns) return std::nullopt;
      replies->Wait(std::chrono::nanoseconds(std::min<int64_t>(until_ns - now, 10'000'000)));
    }
  }

  // Decodes an accepted reply and records its timing.
  ActionChunk Decode(const msg::LatentAction& a, EpisodeReport* report) {
    const int64_t received = core::SteadyNs();
    watchdog.ReplyAccepted(received);
    if (holding_logged) core::LogInfo("{}: the server answers again; resuming", spec.name);
    holding_logged = false;
    LatentReply r;
    r.tokens = a.tokens;
    r.embed_dim = a.embed_dim;
    r.num_visual = a.num_visual;
    r.action_embeddings = a.action_embeddings;
    r.visual_embeddings = a.visual_embeddings;
    r.proprio = sent_proprio;
    ActionChunk chunk = decoder->Decode(r);
    StepTiming t;
    t.encode = sent_encode_us;
    t.at = received / 1e9;
    t.round_trip = (received - sent_ns) / 1e3;
    t.queue = a.queue_us;
    t.model = a.model_us;
    t.transport = std::max(0.0, t.round_trip - t.queue - t.model);
    t.decode = (core::SteadyNs() - received) / 1e3;
    report->timings.push_back(t);
    msg::ActionChunk m;
    m.embodiment_id = spec.id;
    m.episode_id = a.episode_id;
    m.step = a.step;
    m.request_id = a.request_id;
    m.action_dim = static_cast<uint16_t>(chunk.action_dim);
    m.chunk_size = static_cast<uint16_t>(chunk.chunk_size);
    m.actions = chunk.values;
    m.stamp_ns = core::WallNs();
    (void)chunks->Write(m);  // monitoring only: best effort
    return chunk;
  }

  bool ServerMatched() const {
    return requests->MatchedReaders() > 0 && replies->Stats().matched_writers > 0;
  }

  // Waits for a server that reads this robot's requests and writes its replies; false if none
  // came within options.server_wait_ns (the episode then starts, holding until one answers).
  bool WaitForServer(const std::atomic<bool>& stop) {
    if (ServerMatched()) return true;
    const int64_t start = core::SteadyNs();
    int64_t next_log = start + 2'000'000'000;  // discovery alone takes up to about a second
    bool logged = false;
    while (!stop.load()) {
      if (ServerMatched()) {
        if (logged) core::LogInfo("{}: a policy server is here", spec.name);
        return true;
      }
      const int64_t now = core::SteadyNs();
      if (options.server_wait_ns >= 0 && now - start >= options.server_wait_ns) {
        if (options.server_wait_ns > 0)
          core::LogWarn("{}: no policy server after {:.0f} s: starting, holding until one answers",
                        spec.name, options.server_wait_ns / 1e9);
        return false;
      }
      if (now >= next_log) {
        core::LogInfo("{}: waiting for a policy server on domain {} (start `anyact serve`)",
                      spec.name, domain);
        logged = true;
        next_log = now + 10'000'000'000;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return false;
  }

  void Hold(int64_t now) {
    if (watchdog.Poll(now) == WatchdogState::kHolding && !holding_logged) {
      core::LogWarn("{}: no reply within {} ms: holding until a server answers", spec.name,
                    options.watchdog.deadline_ns / 1'000'000);
      holding_logged = true;
    }
  }

  void Event(const EpisodeReport& r, msg::EpisodeEventKind kind) {
    msg::EpisodeEvent e;
    e.embodiment_id = spec.id;
    e.episode_id = r.episode_id;
    e.event = kind;
    e.suite = options.suite.substr(0, msg::kMaxNameLength);
    e.task = r.outcome.task.substr(0, msg::kMaxNameLength);
    e.trial = static_cast<uint32_t>(r.spec.trial);
    e.success = r.outcome.success;
    e.steps = static_cast<uint32_t>(r.outcome.steps);
    if (kind == msg::EpisodeEventKind::kEnd) {
      for (const auto& [name, value] : r.outcome.metrics) {
        if (e.metrics.size() + 6 >= msg::kMaxMetrics) break;  // room for the 6 below
        e.metrics.push_back({name.substr(0, msg::kMaxNameLength), static_cast<float>(value)});
      }
      std::vector<double> rtt;
      for (const StepTiming& t : r.timings) rtt.push_back(t.round_trip / 1e3);
      if (!rtt.empty()) {
        e.metrics.push_back({"rtt_p50_ms", static_cast<float>(core::Percentile(rtt, 50))});
        e.metrics.push_back({"rtt_p99_ms", static_cast<float>(core::Percentile(rtt, 99))});
      }
      e.metrics.push_back({"held_steps", static_cast<float>(r.held_steps)});
      e.metrics.push_back({"stale_replies", static_cast<float>(r.stale_replies)});
      e.metrics.push_back({"state_hash", StateHashMetric(env->StateHash())});
      if (!r.error.empty()) e.metrics.push_back({"send_error", 1.f});
    }
    e.stamp_ns = core::WallNs();
    if (core::Status s = events->Write(e); !s.ok()) core::LogWarn("{}", s.message());
  }
};

Runner::Runner(transport::Participant* participant, const EmbodimentSpec& spec,
               sim::Environment* env, Decoder* decoder, const RunnerOptions& options)
    : state_(std::make_unique<State>(spec, env, decoder, options)) {
  State& s = *state_;
  s.domain = participant->config().domain_id;
  s.requests = participant->CreateWriter<msg::Observation>(transport::kObservationTopic,
                                                           transport::CommandQos());
  s.replies = participant->CreateReader<msg::LatentAction>(transport::kLatentActionTopic,
                                                           transport::CommandQos());
  s.info = participant->CreateWriter<msg::EmbodimentInfo>(transport::kEmbodimentInfoTopic,
                                                          transport::StatusQos());
  s.events = participant->CreateWriter<msg::EpisodeEvent>(transport::kEpisodeEventTopic,
                                                          transport::EventQos());
  s.chunks = participant->CreateWriter<msg::ActionChunk>(transport::kActionChunkTopic,
                                                         transport::SensorQos());
  msg::EmbodimentInfo info;
  info.embodiment_id = spec.id;
  info.name = spec.name;
  info.kind = WireKind(spec.kind);
  info.action_dim = static_cast<uint16_t>(spec.action_dim());
  info.chunk_size = static_cast<uint16_t>(spec.chunk_size);
  info.control_rate_hz = static_cast<float>(spec.control_rate_hz);
  info.camera = spec.camera.name;
  info.image_width = static_cast<uint16_t>(spec.camera.width);
  info.image_height = static_cast<uint16_t>(spec.camera.height);
  info.decoder_version = decoder->version().substr(0, msg::kMaxNameLength);
  info.stamp_ns = core::WallNs();
  if (core::Status st = s.info->Write(info); !st.ok()) core::LogWarn("{}", st.message());
}

Runner::~Runner() = default;

bool Runner::FlushEvents(core::Duration timeout) {
  return state_->events->WaitForAcknowledgments(timeout);
}

std::vector<EpisodeReport> Runner::Run(const std::vector<sim::EpisodeSpec>& episodes,
                                       const std::atomic<bool>& stop, const StepSink& sink,
                                       const EpisodeSink& on_end) {
  State& s = *state_;
  std::vector<EpisodeReport> done;
  const int64_t period_ns = static_cast<int64_t>(1e9 / s.spec.control_rate_hz);
  for (const sim::EpisodeSpec& spec : episodes) {
    if (stop.load()) break;
    s.WaitForServer(stop);
    if (stop.load()) break;
    EpisodeReport r;
    r.spec = spec;
    // Ids follow from suite, task and trial: the server's draws depend on them, not on the run.
    r.episode_id = EpisodeId(s.options.suite, s.options.episode_base, spec);
    s.env->Reset(spec);
    s.decoder->Reset();
    s.matcher.Cancel();
    ChunkEnsembler ensembler(EnsembleParamsFor(s.spec, s.options.ensemble_decay));
    r.outcome = s.env->Outcome();
    s.Event(r, msg::EpisodeEventKind::kStart);
    TokenHistory past(s.options.history_k);
    std::optional<msg::Tokens> history;
    sim::EnvObservation obs;
    uint32_t step = 0;
    int64_t tick = core::SteadyNs();
    while (!s.env->Done() && !stop.load()) {
      s.env->Observe(&obs);
      history = past.For(step);
      std::optional<msg::LatentAction> reply;
      if (s.options.clock == ClockMode::kSim) {
        // Lock-step: the simulator waits for the reply to this very observation.
        s.Send(obs, r.episode_id, step, history);
        while (!stop.load() && s.send_error.empty() &&
               !(reply = s.Await(core::SteadyNs() + 20'000'000, &r))) {
          const int64_t now = core::SteadyNs();
          s.Hold(now);
          if (s.watchdog.ShouldResend(now)) s.Send(obs, r.episode_id, step, history);
        }
      } else {
        if (!s.matcher.outstanding() || s.watchdog.ShouldResend(core::SteadyNs()))
          s.Send(obs, r.episode_id, step, history);
        tick += period_ns;
        reply = s.Await(tick, &r);
        s.Hold(core::SteadyNs());
      }
      if (!s.send_error.empty()) break;
      if (reply) {
        ensembler.Add(reply->step, s.Decode(*reply, &r));
        past.Add(reply->step, reply->tokens);
      }
      const std::optional<std::vector<float>> action = ensembler.ActionAt(step);
      const bool hold = !action || s.watchdog.Poll(core::SteadyNs()) == WatchdogState::kHolding;
      if (stop.load() && !action) break;
      const sim::StepResult res = hold ? s.env->Hold() : s.env->Apply(*action);
      if (hold) ++r.held_steps;
      if (sink) sink(r, {&obs, res.applied, reply ? &reply->tokens : nullptr, hold});
      ++step;
      if (s.options.clock == ClockMode::kWall) {
        const int64_t now = core::SteadyNs();
        if (tick > now) std::this_thread::sleep_for(std::chrono::nanoseconds(tick - now));
      }
    }
    r.outcome = s.env->Outcome();
    r.final_state_hash = s.env->StateHash();
    r.complete = s.env->Done();
    r.error = std::exchange(s.send_error, {});
    s.write_failures = 0;
    s.matcher.Cancel();
    s.Event(r, msg::EpisodeEventKind::kEnd);
    if (!r.error.empty())
      core::LogError("{} {} task {} trial {}: ended at step {}: its observation cannot be sent: {}",
                     s.spec.name, s.options.suite, spec.task, spec.trial, step, r.error);
    core::LogInfo("{} {} task {} trial {}: {} in {} steps ({} held, {} stale replies)", s.spec.name,
                  s.options.suite, spec.task, spec.trial, r.outcome.success ? "success" : "failure",
                  r.outcome.steps, r.held_steps, r.stale_replies);
    if (on_end) on_end(r);
    done.push_back(std::move(r));
  }
  return done;
}

}  // namespace anyact::embodiments::sdk
