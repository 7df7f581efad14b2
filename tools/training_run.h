#pragma once
// What every `anyact train` verb does the same way around its loop: an --out that is never
// overwritten by accident, --resume from the last checkpoint, and losses.csv rows that match it.

#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>

namespace anyact::tools {

// Creates `out`; throws core::ConfigError naming the verb's --out when it holds an earlier run
// and neither resume nor force is given, or when both are. True when a checkpoint is resumed.
bool PrepareOut(const std::string& verb, const std::filesystem::path& out, bool resume, bool force);

// The step a checkpoint was saved at (step.txt); throws core::RuntimeError naming the file.
int64_t ReadStep(const std::filesystem::path& path);
void WriteStep(const std::filesystem::path& path, int64_t step);

// Drops the CSV rows logged after a step (and keeps the header).
void KeepCsvRowsUpTo(const std::filesystem::path& path, int64_t step);

// The exact command line that ran, for manifests.
std::string CommandText();

}  // namespace anyact::tools

namespace anyact::tools {

// The source tree's revision (git describe of the tree this binary was built from, "-dirty" with
// uncommitted changes), or "unknown" outside a git checkout.
std::string GitRevision();

// A model's record beside it (<model>.yaml): how it was made and what it measured.
struct ModelRecord {
  std::string kind;     // policy, decoder, bc
  std::string command;  // the exact command line
  std::vector<std::string> data;
  uint64_t seed = 0;
  int64_t steps = 0;
  double wall_s = 0;
  std::vector<std::pair<std::string, std::string>> settings;  // option -> value
  std::vector<std::pair<std::string, double>> metrics;        // name -> value
};
void WriteModelRecord(const std::filesystem::path& path, const ModelRecord& record);

}  // namespace anyact::tools

namespace anyact::tools {

// The options every policy, decoder and BC run has.
struct LoopOptions {
  std::vector<std::string> data;
  std::string out;
  int64_t steps = 4000, batch = 64, warmup = 200;
  double lr = 3e-4, weight_decay = 0.01, clip = 1.0;
  uint64_t seed = 1;
  int64_t log_every = 50, checkpoint_every = 500;
  bool resume = false, force = false;
  int threads = 2;
};
void AddLoopOptions(CLI::App* sub, LoopOptions* o);
// Throws core::ConfigError naming the verb, flag and value of the first bad option.
void Validate(const std::string& verb, const LoopOptions& o);
// A record of a run of `o`: this command line, the data's absolute paths, seed and the options.
ModelRecord MakeRecord(const std::string& kind, const LoopOptions& o, int64_t steps, double wall_s);

}  // namespace anyact::tools
