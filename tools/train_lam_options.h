#pragma once
// The command line of `anyact train lam`: its options, their checks and the train_config.yaml
// written beside the model (torch-free, so the option code compiles without libtorch).

#include <cstdint>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace anyact::tools {

struct TrainLamOptions {
  int stage = 0;
  std::string variant = "univla";   // univla (language in stage 1) or genie (no language, 1 stage)
  std::string target = "features";  // what the decoder predicts: features (the paper) or pixels
  std::string ti_encoder;  // stage 2: frozen (empty, the default) or shared (the paper's code)
  std::string tc_init = "stage1";  // stage 2: the TC encoder and decoder from stage1 or fresh
  std::vector<std::string> data;
  std::string out, init, backbone;
  int64_t steps = 2000, batch = 32, warmup = 100;
  double lr = 3e-4, weight_decay = 0.01, clip = 1.0;
  std::string lr_schedule = "constant";  // or cosine: down to a tenth of --lr at --steps
  uint64_t seed = 1;
  int64_t backbone_steps = 300, backbone_batch = 32;
  double window_s = 1.0, nav_rate_hz = 1.0;
  int stride = 1;
  int64_t model_dim = 128, blocks = 4, heads = 4, queries = 4, codes = 16, code_dim = 32;
  int64_t tc_queries = 0, tc_codes = 0;  // stage 2's new codebook; 0: stage 1's sizes
  int64_t dead_after = 50, max_words = 24;
  int64_t log_every = 20, checkpoint_every = 200;
  bool resume = false;
  bool force = false;  // start over in an --out that holds a run
  bool probe = true;   // the probe table after training (lam probe gives cross-validated ones)
  int threads = 2;
  std::set<std::string> given;  // the size flags set on the command line
};

// Adds every flag of `train lam` to its subcommand.
void AddTrainLamOptions(CLI::App* sub, TrainLamOptions* o);

// Throws core::ConfigError naming the flag and value of the first bad option.
void Validate(const TrainLamOptions& o);

// The run's settings; `anyact label` reads the frame window from it.
void WriteTrainConfig(const TrainLamOptions& o, const std::string& init,
                      const std::filesystem::path& path);

}  // namespace anyact::tools
