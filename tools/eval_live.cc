// anyact eval live --embodiments arm7,arm6 --suite S | --nav SPLIT: the benchmark protocol through
// the live system. Writes a launch file (one server, one client per robot) into --run-dir, runs it
// with `anyact launch`, collects every EpisodeEvent on the wire and prints the rows and summary
// `anyact eval offline` prints, plus the live system's own counts (held steps, stale replies).

#include <atomic>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <thread>

#include <fmt/format.h>

#include "core/error.h"
#include "core/log.h"
#include "core/subprocess.h"
#include "embodiments/sdk/runner.h"
#include "tools/dds_options.h"
#include "tools/eval_episodes.h"
#include "tools/stop_signals.h"
#include "tools/verbs.h"
#include "transport/transport.h"

namespace anyact::tools {
namespace {

namespace sdk = embodiments::sdk;
using namespace std::chrono_literals;
std::atomic<bool>& g_stop = StopFlag();

struct EvalLiveOptions {
  DdsOptions dds;
  EvalSetOptions set;
  std::vector<std::string> embodiments;
  std::string clock = "sim";
  int max_batch = 8;
  std::string run_dir = "runs/eval-live";
  double timeout_s = 0;
};

// Metrics the runner adds to the simulator's: live-only, kept out of the shared rows.
const std::set<std::string> kRunnerMetrics = {"rtt_p50_ms", "rtt_p99_ms", "held_steps",
                                              "stale_replies", "state_hash"};

std::string Quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("''") : std::string(1, c);
  return q + "'";
}

// The launch file: the server, then one client per robot with the episode options.
void WriteLaunchFile(const std::string& path, const EvalLiveOptions& o,
                     const std::vector<sdk::EmbodimentSpec>& specs) {
  const EvalSetOptions& s = o.set;
  std::ofstream f(path);
  f << "dds: " << o.dds.vendor << "\non_failure: stop\nprocesses:\n";
  f << "  - {name: server, verb: serve, args: [--models, " << Quoted(s.models) << ", --max-batch, '"
    << o.max_batch << "', --seed, '" << s.seed << "', --temperature, '"
    << fmt::format("{}", s.temperature) << "', --top-p, '" << fmt::format("{}", s.top_p) << "']}\n";
  std::string tasks;
  for (int t : s.tasks) tasks += (tasks.empty() ? "" : ",") + std::to_string(t);
  for (const sdk::EmbodimentSpec& spec : specs) {
    const bool nav = spec.navigates();
    f << "  - {name: " << spec.name << ", verb: client, args: [--embodiment, " << spec.name
      << (nav ? ", --nav, " : ", --suite, ") << Quoted(SuiteFor(spec, s)) << ", --trials, '"
      << s.trials << "', --max-steps, '" << s.max_steps << "', --models, " << Quoted(s.models)
      << ", --clock, " << Quoted(o.clock);
    if (!tasks.empty()) f << ", --tasks, '" << tasks << "'";
    if (nav && !s.episodes.empty()) f << ", --episodes, " << Quoted(s.episodes);
    if (nav) f << ", --nav-scale, '" << fmt::format("{}", s.nav_scale) << "'";
    if (nav && s.oracle_stop) f << ", --oracle-stop";
    f << "]}\n";
  }
  if (!f) throw core::RuntimeError("eval live: cannot write " + path);
}

struct LiveCounts {
  double held = 0, stale = 0;
};

int RunLive(const EvalLiveOptions& o) {
  if (o.embodiments.empty())
    throw core::ConfigError("command line", "--embodiments", "", "names the robots to evaluate");
  sdk::ParseClockMode(o.clock);  // names --clock when it is neither sim nor wall
  if (o.max_batch < 1)
    throw core::ConfigError("command line", "--max-batch", std::to_string(o.max_batch),
                            "must be at least 1");
  std::vector<sdk::EmbodimentSpec> specs;
  std::map<uint32_t, std::string> names;  // embodiment id -> name
  for (const std::string& e : o.embodiments) {
    specs.push_back(sdk::LoadEmbodimentSpec(e, "--embodiments"));
    if (!names.emplace(specs.back().id, e).second)
      throw core::ConfigError("command line", "--embodiments", e, "named twice");
  }
  CheckSuitesUsed(specs, o.set);
  for (const sdk::EmbodimentSpec& spec : specs) SuiteFor(spec, o.set);  // each robot has its own
  std::filesystem::create_directories(o.run_dir);
  const std::string file = o.run_dir + "/eval.yaml";
  WriteLaunchFile(file, o, specs);

  // Listen before anything starts: every episode's end is kept until delivered.
  auto participant = transport::Participant::Create(ToConfig(o.dds, "anyact-eval-live"));
  std::mutex mutex;
  std::vector<EpisodeRow> rows;
  std::map<std::string, LiveCounts> counts;
  transport::ReaderOptions<msg::EpisodeEvent> eo;
  eo.on_data = [&](const msg::EpisodeEvent& e) {
    const auto name = names.find(e.embodiment_id);
    if (e.event != msg::EpisodeEventKind::kEnd || name == names.end()) return;
    EpisodeRow r{.embodiment = name->second,
                 .suite = e.suite,
                 .episode_id = e.episode_id,
                 .task = e.task,
                 .trial = int(e.trial),
                 .success = e.success,
                 .steps = int(e.steps)};
    std::lock_guard lock(mutex);
    LiveCounts& c = counts[name->second];
    for (const msg::Metric& m : e.metrics) {
      if (m.name == "state_hash") r.state_hash = static_cast<uint32_t>(m.value);
      if (m.name == "held_steps") c.held += m.value;
      if (m.name == "stale_replies") c.stale += m.value;
      if (!kRunnerMetrics.count(m.name)) r.metrics.emplace_back(m.name, m.value);
    }
    core::LogInfo("eval live: {} task {} trial {} ended after {} steps ({} so far)", r.embodiment,
                  r.task, r.trial, r.steps, rows.size() + 1);
    rows.push_back(std::move(r));
  };
  auto events = participant->CreateReader<msg::EpisodeEvent>(transport::kEpisodeEventTopic,
                                                             transport::EventQos(), std::move(eo));

  // Every process computes on one thread: the clients' decoders set no pool of their own, and a
  // BLAS at its default (all cores) changes their floats in the last bits, so outcomes would
  // depend on the machine (and differ from `eval offline`'s).
  for (const char* pool : {"OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"})
    setenv(pool, "1", 1);
  const std::string out = o.run_dir + "/launch.txt";
  core::LogInfo("eval live: running {} (output in {})", file, out);
  auto launch = core::Subprocess::Start(
      {core::SelfExecutable(), "launch", file, "--logs", o.run_dir + "/logs", "--timeout",
       fmt::format("{}", o.timeout_s), "--dds", o.dds.vendor, "--domain",
       std::to_string(o.dds.domain), "--discovery", o.dds.discovery, "--dds-loss",
       fmt::format("{}", o.dds.loss)},
      out);
  int rc;
  bool signalled = false;
  while ((rc = launch.Wait(200ms)) == -1) {
    if (g_stop && !signalled) {
      launch.Signal(SIGINT);  // the launch stops the server and the robots in order
      signalled = true;
    }
  }
  std::this_thread::sleep_for(500ms);  // the last events in flight
  events.reset();
  if (rc != 0) core::LogError("eval live: the launch exited with {}: see {}", rc, out);
  PrintEpisodeTable(rows);
  PrintEvalSummary(rows);
  std::printf("\n| embodiment | held steps | stale replies |\n|---|---|---|\n");
  for (const auto& [name, c] : counts)
    std::printf("| %s | %.0f | %.0f |\n", name.c_str(), c.held, c.stale);
  std::printf("\nrun folder: %s/\n", o.run_dir.c_str());
  return rc == 0 ? 0 : 1;
}

}  // namespace

void RegisterEvalLive(CLI::App* eval) {
  auto* sub = eval->add_subcommand(
      "live", "The benchmark through the live system: a server and a client per robot over DDS");
  auto o = std::make_shared<EvalLiveOptions>();
  sub->add_option("--embodiments", o->embodiments, "robots to run, one client each")
      ->delimiter(',');
  AddEvalSetOptions(sub, &o->set);
  sub->add_option("--clock", o->clock, "sim (lock-step, deterministic) or wall (real time)")
      ->capture_default_str();
  sub->add_option(
         "--max-batch", o->max_batch,
         "the server's requests per forward pass at most (1: outcomes equal `eval offline`'s; "
         "batches of several robots change hidden states in the last bits)")
      ->capture_default_str();
  sub->add_option("--run-dir", o->run_dir, "folder for the launch file and every process's log")
      ->capture_default_str();
  sub->add_option("--timeout", o->timeout_s, "stop everything after this many seconds (0: none)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1e9));
  AddDdsOptions(sub, &o->dds);
  SetAction(sub, [o] {
    StopOnSignals();
    return RunLive(*o);
  });
}

}  // namespace anyact::tools
