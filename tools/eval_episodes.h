#pragma once
// What `anyact eval offline` and `anyact eval live` share: the options naming the episodes and the
// policy's sampling, and the two tables they print (one row per episode, one per embodiment).
// The same episodes give the same rows, so the two outputs compare line by line.
//
//   std::vector<EpisodeRow> rows = ...;    // from the simulator, or from EpisodeEvents
//   PrintEpisodeTable(rows);
//   PrintEvalSummary(rows);

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>

#include "embodiments/sdk/embodiment_spec.h"

namespace anyact::tools {

// Which episodes to run: shared by `anyact client` and both eval verbs.
struct EpisodeSetOptions {
  std::string suite;         // arms: spatial, object, goal or long
  std::string nav;           // navigation: a split
  std::string episodes;      // navigation: a `datagen nav-episodes` folder ("" generates)
  double nav_scale = 0.002;  // navigation without --episodes: share of R2R's episode counts
  std::vector<int> tasks;    // empty: all
  int trials = 1;
  int max_steps = 0;  // 0: the suite's limit
  bool oracle_stop = false;
};
void AddEpisodeSetOptions(CLI::App* sub, EpisodeSetOptions* o);

// The episodes plus the models and the policy's sampling.
struct EvalSetOptions : EpisodeSetOptions {
  std::string models = "models/default";
  uint64_t seed = 0;  // the server's defaults (anyact serve)
  double temperature = 0.75;
  double top_p = 0.9;
};

void AddEvalSetOptions(CLI::App* sub, EvalSetOptions* o);
// --ensemble-decay D: chunk weights exp(-D x age), the newest chunk age 0 (UniVLA's 0.1); a
// negative D weights the oldest prediction most, as ACT does.
void AddEnsembleDecayOption(CLI::App* sub, double* decay);

// The suite (arms) or split (navigation) `spec` runs. Throws core::ConfigError naming --suite or
// --nav when the robot's kind has none given, and --embodiment(s) for a video-only robot.
std::string SuiteFor(const embodiments::sdk::EmbodimentSpec& spec, const EvalSetOptions& o);
// Throws core::ConfigError naming --suite or --nav when none of `specs` would run it.
void CheckSuitesUsed(const std::vector<embodiments::sdk::EmbodimentSpec>& specs,
                     const EvalSetOptions& o);

// One finished episode, with its text fields and metrics as an EpisodeEvent carries them
// (names cut to the wire's bound, values as float).
struct EpisodeRow {
  std::string embodiment;
  std::string suite;
  uint64_t episode_id = 0;
  std::string task;
  int trial = 0;
  bool success = false;
  int steps = 0;
  uint32_t state_hash = 0;                             // the runner's 24-bit fold
  std::vector<std::pair<std::string, float>> metrics;  // the simulator's
};

// The per-episode table, rows ordered by embodiment, then episode id.
void PrintEpisodeTable(std::vector<EpisodeRow> rows);
// Per embodiment: episodes, success rate, mean steps and each metric's mean.
void PrintEvalSummary(const std::vector<EpisodeRow>& rows);
// Per embodiment and task: episodes and success rate.
void PrintTaskSummary(const std::vector<EpisodeRow>& rows);

}  // namespace anyact::tools
