#include "learning/policy/step_data.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <optional>
#include <random>

#include "core/error.h"
#include "learning/datasets/hdf5_dataset.h"
#include "learning/lam/patch_backbone.h"
#include "learning/policy/latent_policy.h"

namespace anyact::learning::policy {
namespace {

struct Picked {
  size_t file;
  int index;
};

torch::Tensor Cat(const std::vector<torch::Tensor>& parts) {
  return parts.empty() ? torch::Tensor() : torch::cat(parts);
}

}  // namespace

StepData StepData::Load(const std::vector<std::string>& files, const StepDataOptions& o,
                        const lam::WordTokenizer& words, const ProgressFn& progress) {
  if (!(o.fraction > 0 && o.fraction <= 1))
    throw core::ConfigError("training data", "--fraction", std::to_string(o.fraction),
                            "must be in (0, 1]");
  // Which demos: per embodiment, a seeded shuffle; the first ones validate, the rest train.
  std::map<std::string, std::vector<Picked>> by_embodiment;
  int64_t total = 0;
  for (size_t f = 0; f < files.size(); ++f) {
    const DatasetReader reader = DatasetReader::Open(files[f]);
    for (int i = 0; i < reader.size(); ++i) {
      const Demo d = reader.Read(i, {.frames = false, .features = false, .low_dim = false});
      if (!o.embodiment.empty() && d.embodiment != o.embodiment) continue;
      by_embodiment[d.embodiment].push_back({f, i});
      ++total;
    }
  }
  if (total == 0) {
    throw core::ConfigError(
        "training data", "--data", files.empty() ? "" : files.front(),
        o.embodiment.empty() ? "holds no demos" : "holds no demo of " + o.embodiment);
  }
  std::vector<std::pair<Picked, bool>> chosen;  // (demo, validation)
  StepData s;
  for (auto& [name, demos] : by_embodiment) {
    std::mt19937_64 rng(o.seed);
    std::shuffle(demos.begin(), demos.end(), rng);
    const size_t n = demos.size();
    const size_t val = n < 2 ? 0 : std::max<size_t>(1, size_t(std::lround(o.val_fraction * n)));
    const size_t train = std::max<size_t>(1, size_t(std::ceil(o.fraction * double(n - val))));
    for (size_t i = 0; i < std::min(n, val + train); ++i) chosen.push_back({demos[i], i < val});
    s.summary_[name].demos = int(std::min(n, val + train));
    s.summary_[name].val_demos = int(val);
  }
  std::sort(chosen.begin(), chosen.end(), [](const auto& a, const auto& b) {
    return std::tie(a.first.file, a.first.index) < std::tie(b.first.file, b.first.index);
  });

  std::vector<torch::Tensor> steps_in_demo;
  std::vector<torch::Tensor> features, frames, words_rows, demo_of, tokens, history, first, chunk,
      proprio;
  std::optional<DatasetReader> reader;
  size_t open_file = files.size();
  int64_t step = 0, done = 0;
  for (size_t c = 0; c < chosen.size(); ++c) {
    const auto& [pick, is_val] = chosen[c];
    if (pick.file != open_file)
      reader.emplace(DatasetReader::Open(files[pick.file])), open_file = pick.file;
    const bool use_frames = o.frame_size > 0;
    const Demo d = reader->Read(
        pick.index,
        {.frames = use_frames, .features = !use_frames, .low_dim = false, .views = false});
    const std::string where = files[pick.file] + ": demo " + std::to_string(pick.index);
    const int64_t t = d.num_steps;
    if (t == 0) continue;
    if (use_frames) {
      if (d.frames.empty())
        throw core::ConfigError(where, "frames", "missing", "a trained backbone reads frames");
      const torch::Tensor f =
          lam::FramesToTensor(d.frames.data(), t, d.height, d.width, o.frame_size);
      frames.push_back(f.mul(255).round().to(torch::kUInt8));
    } else if (d.features.num_patches == 0) {
      throw core::ConfigError(where, "obs/features", "missing", "run `anyact features` first");
    } else if (d.features.backbone != o.backbone_id) {
      throw core::ConfigError(
          where, "obs/features backbone", d.features.backbone,
          "the models' backbone is " + o.backbone_id + "; run `anyact features --force` with it");
    }
    if (o.labels && d.latent.num_tokens == 0)
      throw core::ConfigError(where, "latent", "missing", "run `anyact label` first");
    if (!use_frames) {
      const int64_t p = d.features.num_patches, dim = d.features.dim;
      features.push_back(
          torch::from_blob(const_cast<uint16_t*>(d.features.half.data()), {t, p, dim}, torch::kHalf)
              .clone());
    }
    const int64_t demo = int64_t(words_rows.size());
    words_rows.push_back(torch::tensor(words.Encode(d.instruction, int(o.max_words))).unsqueeze(0));
    demo_of.push_back(torch::full({t}, demo, torch::kLong));
    torch::Tensor f = torch::zeros({t}, torch::kBool);
    f[0] = true;
    first.push_back(f);
    steps_in_demo.push_back(torch::arange(t));
    if (o.labels) {
      const int64_t n = d.latent.num_tokens;
      tokens.push_back(torch::tensor(d.latent.tokens).view({t, n}).to(torch::kLong));
      history.push_back(torch::tensor(d.latent.history).view({t, n}).to(torch::kLong));
    }
    if (o.chunk_size > 0) {
      if (d.action_dim == 0 || d.actions.empty())
        throw core::ConfigError(where, "actions", "missing", "a decoder learns from actions");
      const torch::Tensor a = torch::tensor(d.actions).view({t, d.action_dim});
      // Step t's chunk: actions t..t+C-1, the demo's last action repeated past its end.
      const torch::Tensor idx =
          (torch::arange(t).unsqueeze(1) + torch::arange(o.chunk_size).unsqueeze(0))
              .clamp_max(t - 1);
      chunk.push_back(a.index({idx.flatten()}).view({t, o.chunk_size, d.action_dim}));
    }
    if (d.proprio_dim > 0) proprio.push_back(torch::tensor(d.proprio).view({t, d.proprio_dim}));
    auto& ids = is_val ? s.val_ : s.train_;
    for (int64_t i = 0; i < t; ++i) ids.push_back(step + i);
    step += t;
    s.summary_[d.embodiment].steps += t;
    s.demo_names_.push_back(files[pick.file] + "#" + std::to_string(pick.index));
    if (progress) progress(++done, int64_t(chosen.size()));
  }
  try {
    s.features_ = Cat(features), s.frames_ = Cat(frames), s.words_ = Cat(words_rows),
    s.demo_of_ = Cat(demo_of);
    s.first_ = Cat(first), s.step_ = Cat(steps_in_demo), s.tokens_ = Cat(tokens),
    s.history_ = Cat(history);
    s.chunk_ = Cat(chunk);
    s.proprio_ = proprio.size() == words_rows.size() ? Cat(proprio) : torch::Tensor();
  } catch (const c10::Error& e) {
    throw core::ConfigError(
        "training data", "--data", files.front(),
        std::string("demos of different shapes: ") + e.what_without_backtrace());
  }
  return s;
}

StepBatch StepData::Gather(const std::vector<int64_t>& step_ids) const {
  const torch::Tensor ids = torch::tensor(step_ids);
  StepBatch b;
  if (features_.defined()) b.features = features_.index_select(0, ids).to(torch::kFloat);
  if (frames_.defined()) b.frames = frames_.index_select(0, ids).to(torch::kFloat).div(255);
  b.words = words_.index_select(0, demo_of_.index_select(0, ids));
  b.first = first_.index_select(0, ids);
  b.step = step_.index_select(0, ids);
  if (tokens_.defined()) {
    b.tokens = tokens_.index_select(0, ids);
    b.history = history_.index_select(0, ids);
  }
  if (chunk_.defined()) b.chunk = chunk_.index_select(0, ids);
  if (proprio_.defined()) b.proprio = proprio_.index_select(0, ids);
  return b;
}

std::vector<int64_t> StepData::SampleTrain(int64_t count) const {
  const torch::Tensor pick = torch::randint(int64_t(train_.size()), {count}, torch::kLong);
  const auto at = pick.accessor<int64_t, 1>();
  std::vector<int64_t> ids(static_cast<size_t>(count));
  for (int64_t i = 0; i < count; ++i) ids[size_t(i)] = train_[size_t(at[i])];
  return ids;
}

torch::Tensor StepData::ActionQuantile(double q) const {
  // The first action of each training step's chunk is that step's own action.
  const torch::Tensor a = chunk_.index_select(0, torch::tensor(train_)).select(1, 0);
  return std::get<0>(a.sort(0)).select(0, int64_t(std::lround(q * double(a.size(0) - 1))));
}

torch::Tensor StepData::TrainProprio() const {
  return proprio_.index_select(0, torch::tensor(train_));
}

}  // namespace anyact::learning::policy
