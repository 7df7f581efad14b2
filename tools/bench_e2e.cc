// anyact bench e2e: the whole system's step latency. For each vendor setting, batching on and off
// and 1..16 robots, a real server and real robot clients (wall clock, their control rates) run as
// processes; each client writes every accepted reply's stages (--timings) and its held steps.
// In the same run the bare parts: the transport's round trip of an Observation-sized payload,
// the model host's forward at the batch sizes, and a decoder's forward.

#include <signal.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <thread>

#include <fmt/format.h>

#include "core/clock.h"
#include "core/error.h"
#include "core/log.h"
#include "core/stats.h"
#include "core/subprocess.h"
#include "embodiments/robots.h"
#include "embodiments/sdk/runner.h"
#include "learning/decoders/torch_decoder.h"
#include "policy_server/model_host.h"
#include "tools/line_plot.h"
#include "tools/transport_round_trips.h"
#include "tools/verbs.h"

namespace anyact::tools {
namespace {

namespace fs = std::filesystem;
namespace sdk = embodiments::sdk;
using namespace std::chrono_literals;

struct E2eOptions {
  std::string models = "models/default";
  std::vector<int> robots = {1, 4, 8, 16};
  std::vector<std::string> dds = {"cyclonedds", "fastdds", "mixed"};
  std::vector<std::string> batching = {"on", "off"};
  std::vector<std::string> embodiments = {"arm7", "arm6", "planar_nav", "diff_drive"};
  int steps = 100;              // per robot
  int threads = 2;              // the server's compute threads
  int active_window_ms = 1000;  // the server's
  int samples = 50;             // bare forward passes per batch size
  uint32_t domain = 200;
  std::string out = "runs/bench_e2e";
};

// The stages of the runner's StepTiming, in its CSV's column names.
const std::vector<std::string> kStages = {"encode", "round_trip", "queue",
                                          "model",  "transport",  "decode"};

struct Config {
  std::string dds;
  bool batching;
  int robots;
  std::string Name() const { return fmt::format("{}_{}_{}", dds, batching ? "b" : "nb", robots); }
};

struct Result {
  Config config;
  std::map<std::string, std::vector<double>> stages;  // microseconds per accepted reply
  std::vector<double> e2e;  // ms: observation to chunk ready (encode + round trip + decode)
  // Each robot's accepted replies per second over its own first to last reply, so a robot whose
  // episode ends early (a navigation STOP) does not dilute the others'.
  std::vector<double> robot_rates;
  double Rate() const {
    double sum = 0;
    for (double r : robot_rates) sum += r;
    return sum;
  }
  int steps = 0, held = 0;
  int failed_clients = 0;
};

std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

bool LogHas(const std::string& path, const std::string& text) {
  return ReadText(path).find(text) != std::string::npos;
}

// "| task | trial | name | result | steps | held | stale | hash |" rows of a client's stdout.
void AddEpisodeRows(const std::string& log, Result* r) {
  const std::string s = ReadText(log);
  static const std::regex row(
      R"(\| \d+ \| \d+ \| [^|]+ \| \w+ \| (\d+) \| (\d+) \| \d+ \| [0-9a-f]{16} \|)");
  for (auto it = std::sregex_iterator(s.begin(), s.end(), row); it != std::sregex_iterator();
       ++it) {
    r->steps += std::stoi((*it)[1]);
    r->held += std::stoi((*it)[2]);
  }
}

Result RunConfig(const E2eOptions& o, const Config& c, uint32_t domain) {
  const std::string dir = o.out + "/" + c.Name();
  fs::create_directories(dir);
  // Each process's stderr (its log lines) with its stdout, in its own log file.
  const std::vector<std::string> sh = {"/bin/sh", "-c", "exec \"$0\" \"$@\" 2>&1",
                                       core::SelfExecutable()};
  auto start = [&](std::vector<std::string> args, const std::string& log) {
    args.insert(args.begin(), sh.begin(), sh.end());
    return core::Subprocess::Start(args, log);
  };
  const std::string server_dds = c.dds == "mixed" ? "fastdds" : c.dds;
  auto server =
      start({"serve", "--models", o.models, "--dds", server_dds, "--max-batch",
             c.batching ? "16" : "1", "--threads", std::to_string(o.threads), "--active-window-ms",
             std::to_string(o.active_window_ms), "--domain", std::to_string(domain)},
            dir + "/server.log");
  // The robots start once the server has its models loaded, so no episode is spent on that.
  for (int i = 0; !LogHas(dir + "/server.log", "] serving "); ++i) {
    if (!server.Running() || i == 1200)
      throw core::RuntimeError("bench e2e: the server did not start; see " + dir + "/server.log");
    std::this_thread::sleep_for(50ms);
  }
  std::vector<core::Subprocess> clients;
  std::vector<std::string> logs, timings;
  for (int i = 0; i < c.robots; ++i) {
    const std::string& e = o.embodiments[i % o.embodiments.size()];
    const int instance = i / int(o.embodiments.size());
    // mixed: the server on Fast DDS, every other robot on Cyclone.
    const std::string dds = c.dds == "mixed" ? (i % 2 ? "fastdds" : "cyclonedds") : c.dds;
    const std::string name = fmt::format("{}_{}", e, instance);
    timings.push_back(dir + "/" + name + ".csv");
    logs.push_back(dir + "/" + name + ".log");
    // One episode per robot (task 0, initial state 0), at most --steps long.
    clients.push_back(start({"client",
                             "--embodiment",
                             e,
                             "--instance",
                             std::to_string(instance),
                             "--clock",
                             "wall",
                             "--tasks",
                             "0",
                             "--trials",
                             "1",
                             "--max-steps",
                             std::to_string(o.steps),
                             "--models",
                             o.models,
                             "--dds",
                             dds,
                             "--domain",
                             std::to_string(domain),
                             "--timings",
                             timings.back()},
                            logs.back()));
  }
  Result r{.config = c};
  for (size_t i = 0; i < clients.size(); ++i) {
    const int rc = clients[i].Wait(std::chrono::seconds(120 + o.steps));
    if (rc != 0) {
      ++r.failed_clients;
      core::LogWarn("bench e2e: {}: client {} ended with {} (log {})", c.Name(), i, rc, logs[i]);
    }
  }
  server.Signal(SIGTERM);
  server.Wait(30s);
  for (size_t i = 0; i < clients.size(); ++i) {
    AddEpisodeRows(logs[i], &r);
    if (!fs::exists(timings[i])) continue;
    const auto at = ReadCsvColumns(timings[i], {"at"})[0];
    if (at.size() > 1) {
      const auto [first, last] = std::minmax_element(at.begin(), at.end());
      if (*last > *first) r.robot_rates.push_back((at.size() - 1) / (*last - *first));
    }
    const auto cols = ReadCsvColumns(timings[i], kStages);
    for (size_t k = 0; k < kStages.size(); ++k)
      r.stages[kStages[k]].insert(r.stages[kStages[k]].end(), cols[k].begin(), cols[k].end());
    for (size_t j = 0; j < cols[0].size(); ++j)
      r.e2e.push_back((cols[0][j] + cols[1][j] + cols[5][j]) / 1e3);
  }
  return r;
}

struct Bare {
  std::map<int, std::vector<double>> forward_ms;  // batch size -> one Run of that batch
  std::vector<double> decode_us, transport_us;
  size_t payload = 0;
};

// The parts alone, in this process: the model host and arm7's decoder on a real arm7 frame.
Bare MeasureBare(const E2eOptions& o, uint32_t domain) {
  Bare b;
  const sdk::EmbodimentSpec spec = sdk::LoadEmbodimentSpec("arm7");
  auto env = embodiments::MakeEnvironment(spec, {.suite = "spatial"});
  env->Reset({.task = 0, .trial = 0});
  sim::EnvObservation obs;
  env->Observe(&obs);
  msg::Observation request = sdk::MakeRequest(spec.id, 1, 0, obs, std::nullopt);
  request.request_id = 1;
  b.payload = request.image.size() + request.instruction.size() + 4 * request.proprio.size();
  auto host = policy_server::ModelHost::Load(o.models, {.threads = o.threads});
  for (int batch : {1, 4, 8, 16}) {
    std::vector<const msg::Observation*> batch_of(batch, &request);
    host->Run(batch_of);  // warm-up
    for (int i = 0; i < o.samples; ++i) {
      const int64_t t0 = core::SteadyNs();
      host->Run(batch_of);
      b.forward_ms[batch].push_back((core::SteadyNs() - t0) / 1e6);
    }
  }
  const policy_server::HostReply reply = host->Run({&request})[0];
  auto decoder =
      embodiments::BindDecoder(spec, learning::decoders::LoadTorchDecoder(o.models, spec));
  sdk::LatentReply lr{.tokens = reply.tokens,
                      .embed_dim = host->embed_dim(),
                      .num_visual = host->num_visual(),
                      .action_embeddings = reply.action_embeddings,
                      .visual_embeddings = reply.visual_embeddings,
                      .proprio = obs.proprio};
  for (int i = 0; i < 5 * o.samples; ++i) {
    const int64_t t0 = core::SteadyNs();
    decoder->Decode(lr);
    b.decode_us.push_back((core::SteadyNs() - t0) / 1e3);
  }
  b.transport_us = AnyactRoundTrips(transport::Vendor::kCycloneDds, transport::Vendor::kCycloneDds,
                                    domain, std::min<size_t>(b.payload, 65507), 5 * o.samples, 50);
  return b;
}

double P(const std::vector<double>& v, double q) {
  return v.empty() ? NAN : core::Percentile(v, q);
}

void Report(const E2eOptions& o, const std::vector<Result>& results, const Bare& bare) {
  std::string md;
  auto out = [&](const std::string& line) {
    std::printf("%s\n", line.c_str());
    md += line + "\n";
  };
  out("\n## The parts alone (this run)\n");
  out("| part | p50 | p99 |\n|---|---|---|");
  for (const auto& [batch, v] : bare.forward_ms)
    out(fmt::format("| model host forward, batch {} (ms) | {:.2f} | {:.2f} |", batch, P(v, 50),
                    P(v, 99)));
  out(fmt::format("| arm7 decoder forward (ms) | {:.3f} | {:.3f} |", P(bare.decode_us, 50) / 1e3,
                  P(bare.decode_us, 99) / 1e3));
  out(fmt::format("| transport round trip, {} B both ways, Cyclone (ms) | {:.3f} | {:.3f} |",
                  bare.payload, P(bare.transport_us, 50) / 1e3, P(bare.transport_us, 99) / 1e3));
  const double parts =
      P(bare.forward_ms.at(1), 50) + P(bare.decode_us, 50) / 1e3 + P(bare.transport_us, 50) / 1e3;
  out(fmt::format("\n## Per step, through the system ({} steps per robot at its control rate)\n",
                  o.steps));
  out("| dds | batching | robots | replies/s | held | e2e p50 | e2e p99 | p50 / parts | encode | "
      "transport | queue | model | decode |");
  out("|---|---|---|---|---|---|---|---|---|---|---|---|---|");
  for (const Result& r : results) {
    const auto& s = r.stages;
    auto ms = [&](const char* k, double q) { return s.count(k) ? P(s.at(k), q) / 1e3 : NAN; };
    const std::vector<double>& e2e = r.e2e;
    out(fmt::format(
        "| {} | {} | {} | {:.0f} | {:.1f}% | {:.2f} | {:.2f} | {:.2f}x | {:.3f} | {:.2f} | {:.2f} "
        "| "
        "{:.2f} | {:.3f} |{}",
        r.config.dds, r.config.batching ? "on" : "off", r.config.robots, r.Rate(),
        r.steps ? 100.0 * r.held / r.steps : 0.0, P(e2e, 50), P(e2e, 99), P(e2e, 50) / parts,
        ms("encode", 50), ms("transport", 50), ms("queue", 50), ms("model", 50), ms("decode", 50),
        r.failed_clients ? fmt::format(" {} clients failed", r.failed_clients) : ""));
  }
  out("\nreplies/s: the sum of every robot's accepted replies per second, each over its own "
      "first to last reply; ms unless "
      "named; held: the share of executed steps that were the safe hold (no action in "
      "time); parts: model host forward at batch 1 + decoder + transport round trip, above.");
  std::ofstream(o.out + "/table.md") << md;
  // One series per (dds, batching): e2e p50 and p99, and replies per second, against robots.
  std::map<std::string, Series> p50, p99, rate;
  for (const Result& r : results) {
    const std::string key =
        fmt::format("{} batch {}", r.config.dds, r.config.batching ? "on" : "off");
    const std::vector<double>& e2e = r.e2e;
    for (auto* m : {&p50, &p99, &rate})
      (*m)[key].name = key, (*m)[key].x.push_back(r.config.robots);
    p50[key].y.push_back(P(e2e, 50));
    p99[key].y.push_back(P(e2e, 99));
    rate[key].y.push_back(r.Rate());
  }
  auto values = [](const std::map<std::string, Series>& m) {
    std::vector<Series> v;
    for (const auto& [k, s] : m) v.push_back(s);
    return v;
  };
  WritePlot(o.out + "/e2e.png",
            {{"step p50 (ms) vs robots", false, values(p50)},
             {"step p99 (ms) vs robots", false, values(p99)},
             {"replies per second vs robots", false, values(rate)}},
            1500);  // six series: the legend needs the width
  std::printf("\nwrote %s/table.md and %s/e2e.png\n", o.out.c_str(), o.out.c_str());
}

int RunE2e(const E2eOptions& o) {
  for (const std::string& d : o.dds)
    if (d != "cyclonedds" && d != "fastdds" && d != "mixed")
      throw core::ConfigError("bench e2e", "--dds", d, "cyclonedds, fastdds or mixed");
  for (const std::string& b : o.batching)
    if (b != "on" && b != "off") throw core::ConfigError("bench e2e", "--batching", b, "on or off");
  for (int n : o.robots)
    if (n < 1 || n > 64)
      throw core::ConfigError("bench e2e", "--robots", std::to_string(n), "1..64");
  if (o.steps < 1) throw core::ConfigError("bench e2e", "--steps", std::to_string(o.steps), ">= 1");
  const size_t configs = o.dds.size() * o.batching.size() * o.robots.size();
  if (o.domain + configs + 1 > 230)
    throw core::ConfigError(
        "bench e2e", "--domain", std::to_string(o.domain),
        fmt::format("{} domains from it are needed, ids end at 229", configs + 1));
  for (const std::string& e : o.embodiments) sdk::LoadEmbodimentSpec(e, "--embodiments");
  fs::create_directories(o.out);
  uint32_t domain = o.domain;
  core::LogInfo("bench e2e: the parts alone");
  const Bare bare = MeasureBare(o, domain++);
  std::vector<Result> results;
  for (const std::string& d : o.dds) {
    for (const std::string& b : o.batching) {
      for (int n : o.robots) {
        const Config c{d, b == "on", n};
        core::LogInfo("bench e2e: {} ({} of {})", c.Name(), results.size() + 1, configs);
        results.push_back(RunConfig(o, c, domain++));
      }
    }
  }
  Report(o, results, bare);
  int failed = 0;
  for (const Result& r : results) failed += r.failed_clients;
  return failed ? 1 : 0;
}

}  // namespace

void RegisterBenchE2e(CLI::App* bench) {
  auto* sub = bench->add_subcommand(
      "e2e", "Step latency through the server and robot clients, beside the parts alone");
  auto o = std::make_shared<E2eOptions>();
  sub->add_option("--models", o->models, "models folder (server and decoders)")
      ->capture_default_str();
  sub->add_option("--robots", o->robots, "robot counts to run")
      ->capture_default_str()
      ->check(CLI::Range(1, 64));
  sub->add_option("--dds", o->dds, "cyclonedds, fastdds, mixed (server on Fast DDS)")
      ->capture_default_str();
  sub->add_option("--batching", o->batching, "on (--max-batch 16), off (--max-batch 1)")
      ->capture_default_str();
  sub->add_option("--embodiments", o->embodiments, "robots, in turn")->capture_default_str();
  sub->add_option("--steps", o->steps, "steps per robot")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000000));
  sub->add_option("--threads", o->threads, "the server's compute threads")
      ->capture_default_str()
      ->check(CLI::Range(1, 64));
  sub->add_option("--active-window-ms", o->active_window_ms,
                  "the server's: a batch goes at once when every robot heard from is in it")
      ->capture_default_str()
      ->check(CLI::Range(0, 3600000));
  sub->add_option("--samples", o->samples, "bare forward passes per batch size")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000000));
  sub->add_option("--domain", o->domain, "first DDS domain id (one per setting)")
      ->capture_default_str()
      ->check(CLI::Range(0, 229));
  sub->add_option("--out", o->out, "folder for the table, plot, logs and timings")
      ->capture_default_str();
  SetAction(sub, [o] { return RunE2e(*o); });
}

}  // namespace anyact::tools
