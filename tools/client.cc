// anyact client --embodiment E --suite S | --nav SPLIT: one robot, driven by the policy server.

#include <algorithm>
#include <atomic>
#include <memory>
#include <optional>
#include <thread>

#include <filesystem>

#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "core/error.h"
#include "core/log.h"
#include "core/stats.h"
#include "embodiments/robots.h"
#include "embodiments/sdk/episode_recorder.h"
#include "embodiments/sdk/runner.h"
#include "learning/decoders/torch_decoder.h"
#include "learning/lam/torch_threads.h"
#include "learning/policy/model_folder.h"
#include "tools/dds_options.h"
#include "tools/episode_videos.h"
#include "tools/eval_episodes.h"
#include "tools/output_paths.h"
#include "tools/stop_signals.h"
#include "tools/verbs.h"

namespace anyact::tools {
namespace {

namespace sdk = embodiments::sdk;
std::atomic<bool>& g_stop = StopFlag();

struct ClientOptions {
  DdsOptions dds;
  std::string embodiment;
  EpisodeSetOptions set;
  std::string models = "models/default";
  std::string clock = "sim";
  int deadline_ms = 500;
  double server_wait_s = -1;  // --server-wait: -1 waits until a server appears
  int instance = 0;
  std::string video;
  std::string record;   // --record FILE.h5
  std::string timings;  // --timings FILE.csv
  bool force = false;   // --force: replace an existing --record file
  double ensemble_decay = sdk::RunnerOptions{}.ensemble_decay;
};

void PrintLatency(const std::vector<sdk::EpisodeReport>& reports) {
  std::vector<double> rtt, queue, model, transport, decode;
  for (const auto& r : reports) {
    for (const auto& t : r.timings) {
      rtt.push_back(t.round_trip / 1e3), queue.push_back(t.queue / 1e3);
      model.push_back(t.model / 1e3), transport.push_back(t.transport / 1e3);
      decode.push_back(t.decode / 1e3);
    }
  }
  if (rtt.empty()) return;
  std::printf("| stage (ms) | p50 | p99 |\n|---|---|---|\n");
  const std::pair<const char*, std::vector<double>*> rows[] = {{"queue", &queue},
                                                               {"model", &model},
                                                               {"transport", &transport},
                                                               {"decode", &decode},
                                                               {"round trip", &rtt}};
  for (const auto& [name, v] : rows)
    std::printf("| %s | %.2f | %.2f |\n", name, core::Percentile(*v, 50), core::Percentile(*v, 99));
}

// --timings: one row per accepted reply, its stages in microseconds and when it came (steady
// clock, seconds); `anyact bench e2e` reads it.
void WriteTimings(const std::string& path, const sdk::EmbodimentSpec& spec,
                  const std::vector<sdk::EpisodeReport>& reports) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) throw core::RuntimeError("cannot write --timings file " + path);
  std::fprintf(f, "embodiment,task,trial,at,encode,round_trip,queue,model,transport,decode\n");
  for (const auto& r : reports) {
    for (const auto& t : r.timings)
      std::fprintf(f, "%s,%d,%d,%.6f,%.1f,%.1f,%.1f,%.1f,%.1f,%.1f\n", spec.name.c_str(),
                   r.spec.task, r.spec.trial, t.at, t.encode, t.round_trip, t.queue, t.model,
                   t.transport, t.decode);
  }
  std::fclose(f);
}

// One row per episode: its outcome and the simulator's final state hash (equal across --clock
// sim runs of the same command against the same server seed).
void PrintEpisodes(const std::vector<sdk::EpisodeReport>& reports) {
  std::printf(
      "\n| task | trial | name | result | steps | held | stale | final state hash |\n"
      "|---|---|---|---|---|---|---|---|\n");
  for (const auto& r : reports)
    std::printf("| %d | %d | %s | %s | %d | %llu | %llu | %016llx |\n", r.spec.task, r.spec.trial,
                r.outcome.task.c_str(),
                r.outcome.success  ? "success"
                : !r.error.empty() ? "error"
                                   : (r.complete ? "failure" : "stopped"),
                r.outcome.steps, static_cast<unsigned long long>(r.held_steps),
                static_cast<unsigned long long>(r.stale_replies),
                static_cast<unsigned long long>(r.final_state_hash));
  std::printf("\n");
}

// --record FILE: made once the robot, its episodes and its decoder are known good, so a bad
// command line never replaces a file.
sdk::EpisodeRecorder MakeRecorder(const ClientOptions& o, const sdk::EmbodimentSpec& spec,
                                  const std::string& suite) {
  if (o.record.empty())
    throw core::ConfigError("command line", "--force", "true",
                            "replaces a --record file: give one");
  sdk::RecorderOptions ro;
  ro.suite = suite;
  ro.model = learning::policy::ReadManifest(o.models).version + " (" + o.models + ")";
  ro.force = o.force;
  ro.attributes = {{"clock", o.clock}, {"max_steps", std::to_string(o.set.max_steps)}};
  if (spec.navigates()) {
    ro.attributes["nav_episodes"] = o.set.episodes;
    ro.attributes["nav_scale"] = std::to_string(o.set.nav_scale);
    ro.attributes["oracle_stop"] = o.set.oracle_stop ? "true" : "false";
  }
  std::string command;
  for (const std::string& arg : CommandLine()) command += (command.empty() ? "" : " ") + arg;
  ro.file_attributes = {{"command", command}, {"models", o.models}};
  return sdk::EpisodeRecorder::Create(o.record, spec, ro);
}

int RunClient(const ClientOptions& o) {
  if (o.embodiment.empty())
    throw core::ConfigError("command line", "--embodiment", "", "names the robot to run");
  sdk::EmbodimentSpec spec = sdk::LoadEmbodimentSpec(o.embodiment);
  // Another robot of the same kind is another key on the wire; it shares the decoder.
  if (o.instance > 0)
    spec.id = msg::EmbodimentIdFromName(spec.name + "#" + std::to_string(o.instance));
  if (spec.navigates() && !o.set.suite.empty())
    throw core::ConfigError("command line", "--suite", o.set.suite,
                            spec.name + " navigates: give --nav SPLIT instead");
  if (!spec.navigates() && !o.set.nav.empty())
    throw core::ConfigError("command line", "--nav", o.set.nav,
                            spec.name + " runs tasks, not a split: give --suite instead");
  if (o.deadline_ms < 1)
    throw core::ConfigError("command line", "--deadline-ms", std::to_string(o.deadline_ms),
                            "must be at least 1");
  const sdk::ClockMode clock = sdk::ParseClockMode(o.clock);
  if (!o.record.empty()) CheckOutputFile("client", "--record", o.record);
  if (!o.video.empty()) CheckOutputFolder("client", "--video", o.video);
  if (!o.timings.empty()) CheckOutputFile("client", "--timings", o.timings, {".csv"});
  embodiments::RobotOptions ro{.suite = spec.navigates() ? o.set.nav : o.set.suite,
                               .nav_episodes = o.set.episodes,
                               .nav_scale = o.set.nav_scale,
                               .max_steps = o.set.max_steps,
                               .oracle_stop = o.set.oracle_stop};
  auto env = embodiments::MakeEnvironment(spec, ro);
  const std::vector<sim::EpisodeSpec> episodes =
      embodiments::EpisodeList(spec, *env, o.set.tasks, o.set.trials);
  // One BLAS thread: the decoder is small, and its results then do not depend on the core count.
  learning::lam::UseThreadsFor(learning::lam::ComputePhase::kTransformer, 1);
  auto decoder =
      embodiments::BindDecoder(spec, learning::decoders::LoadTorchDecoder(o.models, spec));
  const std::string suite =
      !ro.suite.empty() ? ro.suite : (spec.navigates() ? "val_unseen" : "spatial");
  std::optional<sdk::EpisodeRecorder> recorder;
  if (!o.record.empty() || o.force) recorder = MakeRecorder(o, spec, suite);
  auto participant = transport::Participant::Create(ToConfig(o.dds, "anyact-" + spec.name));
  sdk::RunnerOptions rop;
  rop.clock = clock;
  rop.suite = suite;
  rop.ensemble_decay = o.ensemble_decay;
  rop.watchdog.deadline_ns = int64_t(o.deadline_ms) * 1'000'000;
  rop.watchdog.resend_ns = 2 * rop.watchdog.deadline_ns;
  rop.server_wait_ns = o.server_wait_s < 0 ? -1 : int64_t(o.server_wait_s * 1e9);
  rop.history_k = spec.FrameInterval(learning::policy::ReadManifest(o.models).history_window_s);
  sdk::Runner runner(participant.get(), spec, env.get(), decoder.get(), rop);
  const auto writers_made = std::chrono::steady_clock::now();  // the episode-event writer's age
  core::LogInfo("{}: {} episodes of {} through the policy server ({} clock)", spec.name,
                episodes.size(), rop.suite, o.clock);
  EpisodeVideos videos(o.video, spec.name + "_" + rop.suite, spec.control_rate_hz);
  const std::vector<sdk::EpisodeReport> done = runner.Run(
      episodes, g_stop,
      [&](const auto& r, const auto& step) {
        videos.Frame(r.episode_id, r.spec.task, r.spec.trial, *step.observation);
        if (recorder) recorder->Step(r, step);
      },
      [&](const auto& r) {
        if (recorder) recorder->End(r);
      });
  if (recorder) {
    core::LogInfo("{}: {} episodes recorded", o.record, recorder->demos());
    recorder->Close();
  }
  // The events are reliable and kept for late joiners. A monitor still matching gets time to do
  // so: 300 ms, and the writer lives 3 s at least (cross-vendor discovery of a short run took
  // over 1.4 s under load). Then every matched monitor has the last events acknowledged.
  std::this_thread::sleep_until(
      std::max(std::chrono::steady_clock::now() + std::chrono::milliseconds(300),
               writers_made + std::chrono::seconds(3)));
  if (!runner.FlushEvents(std::chrono::seconds(3)))
    core::LogWarn("{}: a monitor did not acknowledge the last episode events within 3 s",
                  spec.name);
  int successes = 0, errors = 0;
  uint64_t held = 0, stale = 0;
  for (const auto& r : done) {
    successes += r.outcome.success, held += r.held_steps, stale += r.stale_replies;
    errors += !r.error.empty();
  }
  std::printf(
      "| embodiment | suite | episodes | success | held steps | stale replies |\n"
      "|---|---|---|---|---|---|\n| %s | %s | %zu | %d (%.1f%%) | %llu | %llu |\n",
      spec.name.c_str(), rop.suite.c_str(), done.size(), successes,
      done.empty() ? 0.0 : 100.0 * successes / done.size(), static_cast<unsigned long long>(held),
      static_cast<unsigned long long>(stale));
  PrintEpisodes(done);
  PrintLatency(done);
  if (!o.timings.empty()) WriteTimings(o.timings, spec, done);
  if (errors > 0) core::LogError("{}: {} episodes ended as errors", spec.name, errors);
  return done.size() == episodes.size() && errors == 0 ? 0 : 1;
}

}  // namespace

void RegisterClient(CLI::App& app) {
  auto* sub = app.add_subcommand("client", "Run one robot's episodes through the policy server");
  auto o = std::make_shared<ClientOptions>();
  sub->add_option("--embodiment", o->embodiment, "robot (a folder of embodiments/)");
  AddEpisodeSetOptions(sub, &o->set);
  sub->add_option("--models", o->models, "models folder with this robot's decoder")
      ->capture_default_str();
  sub->add_option("--clock", o->clock, "sim (lock-step, deterministic) or wall (real time)")
      ->capture_default_str();
  AddEnsembleDecayOption(sub, &o->ensemble_decay);
  sub->add_option("--deadline-ms", o->deadline_ms, "hold when a reply is later than this")
      ->capture_default_str()
      ->check(CLI::Range(1, 600000));
  sub->add_option("--server-wait", o->server_wait_s,
                  "seconds to wait for a policy server before each episode; past it the episode "
                  "starts and holds until one answers (-1: wait until one appears)")
      ->capture_default_str()
      ->check(CLI::Range(-1.0, 86400.0));
  sub->add_option("--instance", o->instance,
                  "a second (third, ...) robot of this embodiment: its own id on the wire")
      ->capture_default_str()
      ->check(CLI::Range(0, 255));
  sub->add_option("--video", o->video, "write every episode's camera view as an mp4 into DIR");
  sub->add_option("--record", o->record,
                  "write every episode as a demo (frames, proprio, applied actions, the policy's "
                  "tokens) into this HDF5 dataset; see embodiments/sdk/episode_recorder.h");
  sub->add_flag("--force", o->force, "with --record: replace an existing file");
  sub->add_option("--timings", o->timings,
                  "write each accepted reply's stage latencies (microseconds) into this CSV");
  AddDdsOptions(sub, &o->dds);
  SetAction(sub, [o] {
    StopOnSignals();
    return RunClient(*o);
  });
}

}  // namespace anyact::tools
