#include "tools/train_loop.h"

#include <chrono>
#include <cstdio>
#include <fstream>
#include <mutex>
#include <optional>

#include "core/progress.h"
#include "learning/lam/lr_schedule.h"
#include "tools/line_plot.h"

namespace anyact::tools {

namespace fs = std::filesystem;

learning::policy::StepData LoadSteps(const std::vector<std::string>& files,
                                     const learning::policy::StepDataOptions& options,
                                     const learning::lam::WordTokenizer& words) {
  std::optional<core::Progress> progress;  // the total is known once the files are open
  return learning::policy::StepData::Load(files, options, words, [&](int64_t d, int64_t total) {
    if (!progress) progress.emplace("read demos", total);
    progress->Update(d);
  });
}

std::vector<int64_t> FirstSteps(const std::vector<int64_t>& steps, size_t max) {
  return {steps.begin(), steps.begin() + std::min(max, steps.size())};
}

void AddMetrics(const std::vector<std::string>& columns, const std::vector<double>& values,
                ModelRecord* record) {
  for (size_t i = 0; i < columns.size() && i < values.size(); ++i)
    record->metrics.emplace_back(columns[i], values[i]);
}

void SaveRngState(const fs::path& file) {
  auto gen = at::detail::getDefaultCPUGenerator();
  torch::Tensor state;
  {
    std::lock_guard<std::mutex> lock(gen.mutex());
    state = gen.get_state();
  }
  torch::save(state, file.string());
}

bool LoadRngState(const fs::path& file) {
  if (!fs::exists(file)) return false;
  torch::Tensor state;
  torch::load(state, file.string());
  auto gen = at::detail::getDefaultCPUGenerator();
  std::lock_guard<std::mutex> lock(gen.mutex());
  gen.set_state(state);
  return true;
}

TrainLoop::TrainLoop(std::string name, fs::path dir, const LoopOptions& options,
                     std::vector<torch::Tensor> parameters, bool resuming)
    : name_(std::move(name)),
      dir_(std::move(dir)),
      o_(options),
      parameters_(std::move(parameters)),
      opt_(parameters_, torch::optim::AdamWOptions(options.lr).weight_decay(options.weight_decay)),
      resuming_(resuming) {
  if (!resuming_) return;
  torch::load(opt_, (dir_ / "optimizer.pt").string());
  step_ = ReadStep(dir_ / "step.txt");
  std::printf("%s: resuming %s from step %lld of %lld\n", name_.c_str(), dir_.c_str(),
              static_cast<long long>(step_), static_cast<long long>(o_.steps));
  KeepCsvRowsUpTo(dir_ / "losses.csv", step_);  // rows after the checkpoint will be redone
  if (!LoadRngState(dir_ / "rng.pt")) {
    torch::manual_seed(o_.seed + static_cast<uint64_t>(step_));  // other batches, still seeded
  }
}

void TrainLoop::Checkpoint(const LoopHooks& hooks) {
  hooks.save(dir_ / "checkpoint.pt");
  torch::save(opt_, (dir_ / "optimizer.pt").string());
  SaveRngState(dir_ / "rng.pt");
  WriteStep(dir_ / "step.txt", step_);
  std::vector<std::string> names = {"step"};
  names.insert(names.end(), hooks.train_columns.begin(), hooks.train_columns.end());
  names.insert(names.end(), hooks.val_columns.begin(), hooks.val_columns.end());
  const auto c = ReadCsvColumns((dir_ / "losses.csv").string(), names);
  Panel train{"training (log scale)", true, {}}, val{"validation, held-out demos", false, {}};
  for (size_t i = 0; i < hooks.train_columns.size(); ++i)
    train.series.push_back({hooks.train_columns[i], c[0], c[1 + i]});
  for (size_t i = 0; i < hooks.val_columns.size(); ++i)
    val.series.push_back({hooks.val_columns[i], c[0], c[1 + hooks.train_columns.size() + i]});
  WritePlot((dir_ / "losses.png").string(), {train, val});
}

double TrainLoop::Run(const LoopHooks& hooks) {
  std::ofstream csv(dir_ / "losses.csv", resuming_ ? std::ios::app : std::ios::trunc);
  if (!resuming_) {
    csv << "step";
    for (const auto& c : hooks.train_columns) csv << ',' << c;
    for (const auto& c : hooks.val_columns) csv << ',' << c;
    csv << ",lr,steps_per_s\n";
  }
  const learning::lam::LrSchedule schedule{.base = o_.lr,
                                           .warmup = o_.warmup,
                                           .total = o_.steps,
                                           .kind = learning::lam::LrSchedule::kCosine};
  std::vector<double> sum(hooks.train_columns.size(), 0.0);
  int64_t window = 0;
  const auto start = std::chrono::steady_clock::now();
  auto window_start = start;
  const int64_t first = step_;
  hooks.train_mode();
  {
    core::Progress progress(name_, std::max<int64_t>(o_.steps - first, 0));
    while (step_ < o_.steps) {
      ++step_;
      const double lr = schedule.At(step_);
      for (auto& group : opt_.param_groups())
        static_cast<torch::optim::AdamWOptions&>(group.options()).lr(lr);
      opt_.zero_grad();
      const std::vector<double> values = hooks.step();
      torch::nn::utils::clip_grad_norm_(parameters_, o_.clip);
      opt_.step();
      for (size_t i = 0; i < sum.size(); ++i) sum[i] += values[i];
      ++window;
      if (step_ % o_.log_every == 0 || step_ == o_.steps) {
        hooks.eval_mode();
        last_val_ = hooks.validate();
        hooks.train_mode();
        const auto now = std::chrono::steady_clock::now();
        const double secs = std::chrono::duration<double>(now - window_start).count();
        csv << step_;
        for (double s : sum) csv << ',' << s / double(window);
        for (double v : last_val_) csv << ',' << v;
        csv << ',' << lr << ',' << double(window) / secs << '\n';
        csv.flush();
        std::fill(sum.begin(), sum.end(), 0.0);
        window = 0;
        window_start = now;
      }
      if (step_ % o_.checkpoint_every == 0) Checkpoint(hooks);
      progress.Update(step_ - first);
    }
  }
  hooks.eval_mode();
  if (last_val_.empty()) last_val_ = hooks.validate();
  Checkpoint(hooks);
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace anyact::tools
