#pragma once
// The client runner: everything a robot does not write. It owns DDS (Observation out, LatentAction
// in, EmbodimentInfo, ActionChunk and EpisodeEvent out), the request pipeline, correlation of
// replies, temporal ensembling, the deadline and the safe hold, and the clock. The robot brings
// its spec, its Decoder and its Environment.
//
//   Runner runner(participant.get(), spec, env.get(), decoder.get(), {.clock = ClockMode::kSim});
//   std::vector<EpisodeReport> done = runner.Run(episodes, stop);

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "embodiments/sdk/chunk_ensembler.h"
#include "embodiments/sdk/deadline_watchdog.h"
#include "embodiments/sdk/decoder.h"
#include "embodiments/sdk/embodiment_spec.h"
#include "sim_clients/environment.h"
#include "transport/transport.h"

namespace anyact::embodiments::sdk {

// kSim: the simulator steps once per accepted reply (lock-step, deterministic). kWall: the robot
// steps at its control rate in real time, requests overlap execution, and a late reply holds.
enum class ClockMode { kSim, kWall };
ClockMode ParseClockMode(const std::string& text);  // "sim" / "wall"; ConfigError otherwise

// The id of `episode` of `suite`: from suite, task and trial only, so a rerun (or `anyact eval
// offline`) gets the same id and with it the server's same draws.
uint64_t EpisodeId(const std::string& suite, uint64_t episode_base,
                   const sim::EpisodeSpec& episode);
// The request for one step: frame, proprio, instruction and the previous reply's tokens. The
// runner adds the request id and stamp; `anyact eval offline` serves it without DDS.
msg::Observation MakeRequest(uint32_t embodiment_id, uint64_t episode, uint32_t step,
                             const sim::EnvObservation& obs,
                             const std::optional<msg::Tokens>& history);
// The simulator's StateHash folded to 24 bits: exact as the float of the "state_hash" metric.
float StateHashMetric(uint64_t state_hash);

struct RunnerOptions {
  ClockMode clock = ClockMode::kSim;
  WatchdogParams watchdog;
  double ensemble_decay = 0.1;  // UniVLA's exp(-0.1 i)
  std::string suite;            // reported in EpisodeEvents (suite or navigation split)
  uint64_t episode_base = 0;    // episode ids are episode_base + index (0: from the clock)
  int history_k = 1;            // a request's history: the tokens of k steps earlier (TokenHistory)
  // Before each episode, wait this long for a policy server (matched both ways), so that no
  // episode starts by holding through discovery; -1: until one appears or `stop`.
  int64_t server_wait_ns = -1;
};

// Latency of one accepted reply, split by stage (microseconds).
struct StepTiming {
  // encode: observation to request, before it is written; round_trip: written to reply taken
  // (queue and model as the server reports them, transport the rest); decode: reply to chunk.
  double encode = 0, round_trip = 0, queue = 0, model = 0, transport = 0, decode = 0;
  double at = 0;  // when the reply was taken: the steady clock in seconds (system-wide)
};

struct EpisodeReport {
  sim::EpisodeSpec spec;
  sim::EpisodeOutcome outcome;
  uint64_t episode_id = 0;
  uint64_t held_steps = 0;     // steps executed as the safe hold
  uint64_t stale_replies = 0;  // replies for another request of this robot, never executed
  std::vector<StepTiming> timings;
  uint64_t final_state_hash = 0;  // the simulator's StateHash() when the episode ended
  bool complete = false;          // the environment ended it (false: stopped early)
  std::string error;  // why the runner ended it early: its observation could not be sent
};

// What the runner saw at each step, for recording (--record): frame, proprio, action, tokens.
struct StepRecord {
  const sim::EnvObservation* observation;
  std::span<const float> applied;
  const std::array<uint8_t, kNumLatentTokens>* tokens;  // a reply accepted at this step; else null
  bool held = false;  // the step was the safe hold (no action in time), not a decoded action
};
using StepSink = std::function<void(const EpisodeReport& episode, const StepRecord& step)>;
// Called once per episode after its last step, with the outcome and the final state hash.
using EpisodeSink = std::function<void(const EpisodeReport& episode)>;

class Runner {
 public:
  Runner(transport::Participant* participant, const EmbodimentSpec& spec, sim::Environment* env,
         Decoder* decoder, const RunnerOptions& options);
  ~Runner();
  // Runs the episodes in order; returns early (with the finished ones) when `stop` is set.
  std::vector<EpisodeReport> Run(const std::vector<sim::EpisodeSpec>& episodes,
                                 const std::atomic<bool>& stop, const StepSink& sink = nullptr,
                                 const EpisodeSink& on_end = nullptr);
  // Until every reader matched on the episode-event topic has acknowledged this robot's events
  // (or the timeout): call before the process exits, or its last events may leave with it.
  bool FlushEvents(core::Duration timeout);

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace anyact::embodiments::sdk
