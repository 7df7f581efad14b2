#include "tools/eval_episodes.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <tuple>

#include <fmt/format.h>

#include "core/error.h"

namespace anyact::tools {

namespace sdk = embodiments::sdk;

void AddEpisodeSetOptions(CLI::App* sub, EpisodeSetOptions* o) {
  sub->add_option("--suite", o->suite, "arms: spatial, object, goal or long");
  sub->add_option("--nav", o->nav, "navigation: train, val_seen or val_unseen");
  sub->add_option("--episodes", o->episodes,
                  "navigation: a `datagen nav-episodes` folder (default: generated)");
  sub->add_option("--nav-scale", o->nav_scale,
                  "navigation without --episodes: share of R2R's episode counts")
      ->capture_default_str()
      ->check(CLI::Range(1e-6, 1.0));
  sub->add_option("--tasks", o->tasks, "task ids (navigation: episode indices); default all")
      ->delimiter(',')
      ->check(CLI::Range(0, 100000000));
  sub->add_option("--trials", o->trials,
                  "arms: initial states per task; navigation: episodes when no --tasks")
      ->capture_default_str()
      ->check(CLI::Range(1, 100000000));
  sub->add_option("--max-steps", o->max_steps,
                  "end episodes after this many steps (0: the suite's)")
      ->capture_default_str()
      ->check(CLI::Range(0, 100000000));
  sub->add_flag("--oracle-stop", o->oracle_stop,
                "navigation: end at oracle success (UniVLA's protocol)");
}

void AddEvalSetOptions(CLI::App* sub, EvalSetOptions* o) {
  AddEpisodeSetOptions(sub, o);
  sub->add_option("--models", o->models, "models folder: policy and every robot's decoder")
      ->capture_default_str();
  sub->add_option("--seed", o->seed, "with an episode's ids, seeds the token draws")
      ->capture_default_str();
  sub->add_option("--temperature", o->temperature, "token sampling temperature (0: greedy)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 100.0));
  sub->add_option("--top-p", o->top_p, "nucleus sampling mass")
      ->capture_default_str()
      ->check(CLI::Range(1e-6, 1.0));
}

void AddEnsembleDecayOption(CLI::App* sub, double* decay) {
  sub->add_option("--ensemble-decay", *decay,
                  "temporal ensembling: chunk weights exp(-D x age), newest age 0; negative: "
                  "the oldest chunk weighs most (ACT)")
      ->capture_default_str()
      ->check(CLI::Range(-5.0, 5.0));
}

std::string SuiteFor(const sdk::EmbodimentSpec& spec, const EvalSetOptions& o) {
  switch (spec.kind) {
    case sdk::EmbodimentKind::kArm:
    case sdk::EmbodimentKind::kOther:
      if (o.suite.empty())
        throw core::ConfigError("command line", "--suite", "",
                                spec.name + " runs tasks: give --suite");
      return o.suite;
    case sdk::EmbodimentKind::kNavigation:
      if (o.nav.empty())
        throw core::ConfigError("command line", "--nav", "",
                                spec.name + " navigates: give --nav SPLIT");
      return o.nav;
    case sdk::EmbodimentKind::kVideoOnly:
      break;
  }
  throw core::ConfigError("command line", "--embodiment", spec.name,
                          "is a video-only embodiment: it has no actions to run");
}

void CheckSuitesUsed(const std::vector<sdk::EmbodimentSpec>& specs, const EvalSetOptions& o) {
  bool arm = false, nav = false;
  for (const sdk::EmbodimentSpec& s : specs) {
    arm |= s.kind == sdk::EmbodimentKind::kArm || s.kind == sdk::EmbodimentKind::kOther;
    nav |= s.kind == sdk::EmbodimentKind::kNavigation;
  }
  if (!o.suite.empty() && !arm)
    throw core::ConfigError("command line", "--suite", o.suite, "no arm is evaluated: use --nav");
  if (!o.nav.empty() && !nav)
    throw core::ConfigError("command line", "--nav", o.nav, "no navigating robot is evaluated");
}

void PrintEpisodeTable(std::vector<EpisodeRow> rows) {
  std::sort(rows.begin(), rows.end(), [](const EpisodeRow& a, const EpisodeRow& b) {
    return std::tie(a.embodiment, a.episode_id) < std::tie(b.embodiment, b.episode_id);
  });
  std::printf(
      "| embodiment | suite | episode | task | trial | success | steps | state hash | metrics |\n"
      "|---|---|---|---|---|---|---|---|---|\n");
  for (const EpisodeRow& r : rows) {
    std::string metrics;
    for (const auto& [name, value] : r.metrics)
      metrics += fmt::format("{}{} {:.4f}", metrics.empty() ? "" : ", ", name, value);
    std::printf("| %s | %s | %016llx | %s | %d | %s | %d | %06x | %s |\n", r.embodiment.c_str(),
                r.suite.c_str(), static_cast<unsigned long long>(r.episode_id), r.task.c_str(),
                r.trial, r.success ? "yes" : "no", r.steps, r.state_hash, metrics.c_str());
  }
}

void PrintEvalSummary(const std::vector<EpisodeRow>& rows) {
  struct Tally {
    std::string suite;
    int episodes = 0, successes = 0;
    double steps = 0;
    std::vector<std::pair<std::string, double>> sums;  // in the simulator's order
  };
  std::map<std::string, Tally> by_robot;
  for (const EpisodeRow& r : rows) {
    Tally& t = by_robot[r.embodiment];
    t.suite = r.suite, ++t.episodes, t.successes += r.success, t.steps += r.steps;
    for (const auto& [name, value] : r.metrics) {
      auto it = std::find_if(t.sums.begin(), t.sums.end(),
                             [&](const auto& s) { return s.first == name; });
      if (it == t.sums.end()) it = t.sums.emplace(t.sums.end(), name, 0.0);
      it->second += value;
    }
  }
  std::printf(
      "\n| embodiment | suite | episodes | success rate | mean steps | mean metrics |\n"
      "|---|---|---|---|---|---|\n");
  for (const auto& [name, t] : by_robot) {
    std::string metrics;
    for (const auto& [metric, sum] : t.sums)
      metrics += fmt::format("{}{} {:.3f}", metrics.empty() ? "" : ", ", metric, sum / t.episodes);
    std::printf("| %s | %s | %d | %.1f%% (%d) | %.1f | %s |\n", name.c_str(), t.suite.c_str(),
                t.episodes, 100.0 * t.successes / t.episodes, t.successes, t.steps / t.episodes,
                metrics.c_str());
  }
}

void PrintTaskSummary(const std::vector<EpisodeRow>& rows) {
  std::map<std::pair<std::string, std::string>, std::pair<int, int>> by_task;  // episodes, wins
  for (const EpisodeRow& r : rows) {
    auto& [episodes, wins] = by_task[{r.embodiment, r.task}];
    ++episodes, wins += r.success;
  }
  std::printf("\n| embodiment | task | episodes | success rate |\n|---|---|---|---|\n");
  for (const auto& [key, t] : by_task)
    std::printf("| %s | %s | %d | %.1f%% (%d) |\n", key.first.c_str(), key.second.c_str(), t.first,
                100.0 * t.second / t.first, t.second);
}

}  // namespace anyact::tools
