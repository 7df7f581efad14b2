#pragma once
// The loop of `train policy`, `train decoder` and `train bc`: cosine learning rate, a progress
// bar, a losses.csv row per log window (training means and a validation pass), losses.png, and a
// checkpoint of model, optimizer and step every checkpoint_every steps that --resume continues.
// Includes libtorch: for those verbs only.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include <torch/torch.h>

#include "learning/policy/step_data.h"
#include "tools/training_run.h"

namespace anyact::tools {

struct LoopHooks {
  std::vector<std::string> train_columns;         // what Step returns, averaged per log window
  std::vector<std::string> val_columns;           // what Validate returns
  std::function<std::vector<double>()> step;      // one batch: forward, backward (no opt.step)
  std::function<std::vector<double>()> validate;  // in eval mode, without gradient
  std::function<void(const std::filesystem::path&)> save;  // the model, for checkpoints
  std::function<void()> train_mode, eval_mode;
};

// StepData::Load with a progress bar over the demos read.
learning::policy::StepData LoadSteps(const std::vector<std::string>& files,
                                     const learning::policy::StepDataOptions& options,
                                     const learning::lam::WordTokenizer& words);
// The first `max` of `steps` (validation passes look at a fixed, bounded set).
std::vector<int64_t> FirstSteps(const std::vector<int64_t>& steps, size_t max = 4096);
// torch's CPU generator state beside a checkpoint, so a resumed run draws the batches the
// uninterrupted run would have drawn. Load returns false when there is none (older checkpoints).
void SaveRngState(const std::filesystem::path& file);
bool LoadRngState(const std::filesystem::path& file);
// Adds the validation columns' last values to a record's metrics.
void AddMetrics(const std::vector<std::string>& columns, const std::vector<double>& values,
                ModelRecord* record);

class TrainLoop {
 public:
  // dir holds checkpoint.pt (written by hooks.save), optimizer.pt, step.txt and losses.csv;
  // resuming loads optimizer and step (the caller loads the model from dir/checkpoint.pt).
  TrainLoop(std::string name, std::filesystem::path dir, const LoopOptions& options,
            std::vector<torch::Tensor> parameters, bool resuming);
  int64_t step() const { return step_; }
  torch::optim::AdamW& optimizer() { return opt_; }
  // Runs to options.steps; returns this run's wall seconds. The last row's values stay in
  // last_val() for the model's record.
  double Run(const LoopHooks& hooks);
  const std::vector<double>& last_val() const { return last_val_; }

 private:
  void Checkpoint(const LoopHooks& hooks);

  std::string name_;
  std::filesystem::path dir_;
  LoopOptions o_;
  std::vector<torch::Tensor> parameters_;
  torch::optim::AdamW opt_;
  int64_t step_ = 0;
  bool resuming_;
  std::vector<double> last_val_;
};

}  // namespace anyact::tools
