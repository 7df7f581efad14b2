// anyact datagen robot --embodiment E [--suite S | --nav SPLIT] --demos N --out F.h5: demos of
// any robot whose binding has an expert (sim::Environment::ExpertAction), in the dataset layout,
// through the recorder `client --record` uses. --demos counts per task for task robots, as
// `datagen arm` does, and in all for navigating robots (an episode each, as `datagen nav`). Only
// successful episodes are kept unless
// --keep-failures. Task robots start from initial states --first-trial on, so the demos are
// disjoint from the evaluation's (states 0..49); navigating robots take a split's episodes in
// order (train by default, disjoint from val_seen and val_unseen). The file holds no latent
// tokens: `anyact label` adds them.

#include "tools/datagen_robot.h"

#include <cstdio>
#include <map>
#include <memory>

#include "core/error.h"
#include "core/log.h"
#include "core/progress.h"
#include "embodiments/robots.h"
#include "embodiments/sdk/episode_recorder.h"
#include "embodiments/sdk/runner.h"
#include "tools/output_paths.h"
#include "tools/verbs.h"

namespace anyact::tools {
namespace {

namespace sdk = embodiments::sdk;

struct DatagenRobotOptions {
  std::string embodiment, suite, nav, episodes, out;
  double nav_scale = 0.05;
  std::vector<int> tasks;
  int demos = 50;
  int first_trial = 1000;
  int max_steps = 0;
  bool keep_failures = false, force = false;
};

void Check(const DatagenRobotOptions& o, const sdk::EmbodimentSpec& spec) {
  if (o.out.empty()) throw core::ConfigError("command line", "--out", "", "names the .h5 to write");
  CheckOutputFile("datagen robot", "--out", o.out);
  if (spec.navigates() && !o.suite.empty())
    throw core::ConfigError("command line", "--suite", o.suite,
                            spec.name + " navigates: give --nav SPLIT instead");
  if (!spec.navigates() && !o.nav.empty())
    throw core::ConfigError("command line", "--nav", o.nav,
                            spec.name + " runs tasks, not a split: give --suite instead");
}

int Run(const DatagenRobotOptions& o) {
  if (o.embodiment.empty())
    throw core::ConfigError("command line", "--embodiment", "", "names the robot");
  const sdk::EmbodimentSpec spec = sdk::LoadEmbodimentSpec(o.embodiment);
  Check(o, spec);
  const std::string suite = spec.navigates() ? (o.nav.empty() ? "train" : o.nav) : o.suite;
  auto env = embodiments::MakeEnvironment(spec, {.suite = suite,
                                                 .nav_episodes = o.episodes,
                                                 .nav_scale = o.nav_scale,
                                                 .max_steps = o.max_steps});
  // Every candidate episode, in order: a split's episodes, or tasks x states from first_trial.
  std::vector<sim::EpisodeSpec> candidates;
  if (spec.navigates()) {
    candidates = embodiments::EpisodeList(spec, *env, o.tasks, env->NumTasks());
  } else {
    for (const sim::EpisodeSpec& e :
         embodiments::EpisodeList(spec, *env, o.tasks, (o.demos + 1) * 2))
      candidates.push_back({.task = e.task, .trial = e.trial + o.first_trial});
  }
  if (candidates.empty())
    throw core::ConfigError("command line", spec.navigates() ? "--nav" : "--suite", suite,
                            "has no episodes to record");
  std::string command;
  for (const std::string& arg : CommandLine()) command += (command.empty() ? "" : " ") + arg;
  sdk::RecorderOptions ro{
      .suite = suite, .model = "expert", .force = o.force, .latent = false, .key = "--out"};
  ro.file_attributes = {{"generator", "anyact datagen robot"},
                        {"command", command},
                        {"first_trial", std::to_string(o.first_trial)},
                        {"max_steps", std::to_string(o.max_steps)}};
  // The first expert step is tried before the file is made: a robot without one loses nothing.
  env->Reset(candidates.at(0));
  std::vector<float> action;
  if (!env->ExpertAction(&action))
    throw core::ConfigError("command line", "--embodiment", spec.name,
                            "its binding has no expert (Environment::ExpertAction); record demos "
                            "with `anyact client --record` instead");
  sdk::EpisodeRecorder recorder = sdk::EpisodeRecorder::Create(o.out, spec, ro);
  // Each task's demos (navigation: one task in all, every episode its own).
  std::map<int, int> kept;
  if (!spec.navigates())
    for (const sim::EpisodeSpec& e : candidates) kept[e.task] = 0;
  auto key = [&](const sim::EpisodeSpec& e) { return spec.navigates() ? -1 : e.task; };
  if (spec.navigates()) kept[-1] = 0;
  const int wanted = o.demos * static_cast<int>(kept.size());
  core::Progress progress("datagen " + spec.name, wanted);
  int tried = 0, succeeded = 0;
  long steps = 0;
  sim::EnvObservation obs;
  for (const sim::EpisodeSpec& e : candidates) {
    if (recorder.demos() >= wanted) break;
    if (kept[key(e)] >= o.demos) continue;
    env->Reset(e);
    sdk::EpisodeReport report{.spec = e, .episode_id = sdk::EpisodeId(suite, 0, e)};
    while (!env->Done()) {
      env->Observe(&obs);
      if (!env->ExpertAction(&action))
        throw core::RuntimeError(spec.name + ": the expert gave no action mid-episode");
      const sim::StepResult r = env->Apply(action);
      recorder.Step(report, {.observation = &obs, .applied = r.applied, .tokens = nullptr});
    }
    report.outcome = env->Outcome();
    report.final_state_hash = env->StateHash();
    report.complete = true;
    ++tried;
    succeeded += report.outcome.success;
    steps += report.outcome.steps;
    if (report.outcome.success || o.keep_failures) {
      recorder.End(report);
      ++kept[key(e)];
    } else {
      recorder.Discard();
    }
    progress.Update(recorder.demos());
  }
  const int written = recorder.demos();
  recorder.Close();
  std::printf("\n| robot | suite | episodes run | expert success | demos written | mean steps |\n");
  std::printf("|---|---|---|---|---|---|\n| %s | %s | %d | %.1f%% | %d | %.1f |\n",
              spec.name.c_str(), suite.c_str(), tried, 100.0 * succeeded / std::max(1, tried),
              written, double(steps) / std::max(1, tried));
  int short_tasks = 0;
  for (const auto& [task, n] : kept) {
    if (n >= o.demos) continue;
    ++short_tasks;
    if (spec.navigates())
      core::LogError("{}: {} of {} demos: the expert failed too often or the episodes ran out",
                     o.out, n, o.demos);
    else
      core::LogError("{}: task {} has {} of {} demos: its expert failed too often", o.out, task, n,
                     o.demos);
  }
  if (short_tasks > 0) return 1;
  return 0;
}

}  // namespace

void RegisterDatagenRobot(CLI::App* datagen) {
  auto o = std::make_shared<DatagenRobotOptions>();
  auto* sub = datagen->add_subcommand(
      "robot", "Demos of any robot whose binding has an expert (the new-robot path)");
  sub->add_option("--embodiment", o->embodiment, "the robot (a folder of embodiments/)")
      ->required();
  sub->add_option("--suite", o->suite, "task robots: the suite");
  sub->add_option("--nav", o->nav, "navigating robots: the split (default train)");
  sub->add_option("--episodes", o->episodes, "navigation: a `datagen nav-episodes` folder");
  sub->add_option("--nav-scale", o->nav_scale, "navigation, generated: share of R2R's sizes")
      ->capture_default_str()
      ->check(CLI::Range(1e-4, 1.0));
  sub->add_option("--tasks", o->tasks, "task ids (navigation: episode indices); default all")
      ->delimiter(',')
      ->check(CLI::Range(0, 100000000));
  sub->add_option("--demos", o->demos,
                  "demos per task (navigating robots: in all, an episode each)")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000000));
  sub->add_option("--first-trial", o->first_trial,
                  "task robots: the first initial state (the evaluation uses 0..49)")
      ->capture_default_str()
      ->check(CLI::Range(0, 1 << 30));
  sub->add_option("--max-steps", o->max_steps, "steps per episode (0: the robot's limit)")
      ->capture_default_str()
      ->check(CLI::Range(0, 100000));
  sub->add_option("--out", o->out, "the .h5 to write (refused if it exists)")->required();
  sub->add_flag("--keep-failures", o->keep_failures, "also write the expert's failed episodes");
  sub->add_flag("--force", o->force, "replace an existing --out");
  SetAction(sub, [o] { return Run(*o); });
}

}  // namespace anyact::tools
