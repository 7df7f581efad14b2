#include "learning/lam/pair_dataset.h"

#include <algorithm>

#include "core/error.h"
#include "learning/datasets/hdf5_dataset.h"

namespace anyact::learning::lam {

PairDataset PairDataset::Load(const std::vector<std::string>& files, const FramePairParams& params,
                              int64_t image_size, const ProgressFn& progress) {
  params.Validate();
  PairDataset data;
  std::vector<DatasetReader> readers;
  int64_t total = 0, done = 0;
  for (const std::string& f : files) {
    readers.push_back(DatasetReader::Open(f));
    total += readers.back().size();
  }
  for (size_t fi = 0; fi < files.size(); ++fi) {
    for (int i = 0; i < readers[fi].size(); ++i) {
      const Demo demo = readers[fi].Read(i, {.low_dim = false, .views = false});
      const std::string source = files[fi] + ":demo " + std::to_string(i);
      if (demo.height <= 0 || demo.width <= 0 || demo.num_steps <= 0) {
        throw core::ConfigError(source, "frames",
                                std::to_string(demo.height) + "x" + std::to_string(demo.width),
                                "the LAM needs frames; this demo has none");
      }
      LamEpisode e;
      e.source = source;
      e.embodiment = demo.embodiment;
      e.instruction = demo.instruction;
      e.discrete = ClockForEmbodiment(demo.embodiment, demo.control_rate_hz).discrete;
      if (demo.action_dim > 0) {
        e.actions = torch::tensor(demo.actions, torch::kFloat32).view({demo.num_steps, -1});
      }
      const FrameClock clock = ClockForEmbodiment(demo.embodiment, demo.control_rate_hz);
      try {
        e.k = FrameInterval(clock, demo.num_steps, params);
      } catch (const core::ConfigError& err) {
        throw core::ConfigError(source, "control_rate_hz", std::to_string(demo.control_rate_hz),
                                err.what());
      }
      // Kept as uint8 (a quarter of the memory of float); exact when no resize is needed.
      e.frames =
          FramesToTensor(demo.frames.data(), demo.num_steps, demo.height, demo.width, image_size)
              .mul(255)
              .round_()
              .to(torch::kUInt8);
      const int index = static_cast<int>(data.episodes_.size());
      for (const FramePair& p : SampleFramePairs(demo.num_steps, e.k, params.stride))
        data.pairs_.push_back({index, p});
      data.rates_[e.embodiment] = clock.discrete ? 0 : clock.rate_hz;
      data.episodes_.push_back(std::move(e));
      if (progress) progress(++done, total);
    }
  }
  return data;
}

void PairDataset::ComputeFeatures(Backbone& backbone, int64_t batch, bool keep_frames,
                                  const ProgressFn& progress) {
  const int64_t total = num_frames();
  int64_t done = 0;
  for (LamEpisode& e : episodes_) {
    std::vector<torch::Tensor> parts;
    for (int64_t s = 0; s < e.frames.size(0); s += batch) {
      const torch::Tensor chunk = e.frames.slice(0, s, s + batch).to(torch::kFloat32).div(255.0);
      parts.push_back(backbone.Encode(chunk));
      done += chunk.size(0);
      if (progress) progress(done, total);
    }
    e.features = torch::cat(parts).contiguous();
    if (!keep_frames) e.frames = torch::Tensor();
  }
}

torch::Tensor PairDataset::SampleFrames(int64_t n) const {
  std::vector<torch::Tensor> out;
  const torch::Tensor ep =
      torch::randint(static_cast<int64_t>(episodes_.size()), {n}, torch::kInt64);
  for (int64_t i = 0; i < n; ++i) {
    const LamEpisode& e = episodes_[ep[i].item<int64_t>()];
    TORCH_CHECK(e.frames.defined(), "pair dataset: frames were released by ComputeFeatures");
    const int64_t t = torch::randint(e.frames.size(0), {1}, torch::kInt64).item<int64_t>();
    out.push_back(e.frames[t]);
  }
  return torch::stack(out).to(torch::kFloat32).div(255.0);
}

PairDataset::Batch PairDataset::Sample(int64_t batch, const WordTokenizer* tokenizer,
                                       int64_t max_words) const {
  TORCH_CHECK(!pairs_.empty(), "pair dataset: no frame pairs");
  const torch::Tensor ids = torch::randint(num_pairs(), {batch}, torch::kInt64);
  const std::vector<int64_t> v(ids.data_ptr<int64_t>(), ids.data_ptr<int64_t>() + batch);
  return Gather(v, tokenizer, max_words);
}

std::vector<std::vector<int64_t>> PairDataset::InOrder(int64_t batch) const {
  std::vector<std::vector<int64_t>> chunks;
  for (int64_t s = 0; s < num_pairs(); s += batch) {
    chunks.emplace_back();
    for (int64_t i = s; i < std::min(num_pairs(), s + batch); ++i) chunks.back().push_back(i);
  }
  return chunks;
}

PairDataset::Batch PairDataset::Gather(const std::vector<int64_t>& pair_ids,
                                       const WordTokenizer* tokenizer, int64_t max_words) const {
  Batch b;
  std::vector<torch::Tensor> first, second;
  std::vector<int64_t> words;
  for (const int64_t id : pair_ids) {
    const Pair& p = pairs_.at(static_cast<size_t>(id));
    const LamEpisode& e = episodes_[p.episode];
    TORCH_CHECK(e.features.defined(), "pair dataset: call ComputeFeatures first");
    first.push_back(e.features[p.frames.first]);
    second.push_back(e.features[p.frames.second]);
    if (tokenizer) {
      const auto w = tokenizer->Encode(e.instruction, static_cast<int>(max_words));
      words.insert(words.end(), w.begin(), w.end());
    }
  }
  b.o_t = torch::stack(first);
  b.o_tk = torch::stack(second);
  if (tokenizer)
    b.words = torch::tensor(words, torch::kInt64).view({static_cast<int64_t>(pair_ids.size()), -1});
  b.pair_ids = pair_ids;
  return b;
}

torch::Tensor PairDataset::PixelTargets(const std::vector<int64_t>& pair_ids, int64_t grid) const {
  std::vector<torch::Tensor> later;
  for (const int64_t id : pair_ids) {
    const Pair& p = pairs_.at(static_cast<size_t>(id));
    const LamEpisode& e = episodes_[p.episode];
    TORCH_CHECK(e.frames.defined(), "pair dataset: pixel targets need the frames kept");
    later.push_back(e.frames[p.frames.second]);
  }
  return PatchifyPixels(torch::stack(later).to(torch::kFloat32).div(255.0), grid);
}

std::vector<std::string> PairDataset::Instructions() const {
  std::vector<std::string> out;
  for (const LamEpisode& e : episodes_) out.push_back(e.instruction);
  return out;
}

std::map<std::string, EmbodimentSummary> PairDataset::Summary() const {
  std::map<std::string, EmbodimentSummary> out;
  for (const LamEpisode& e : episodes_) {
    EmbodimentSummary& s = out[e.embodiment];
    ++s.episodes;
    s.frames += e.frames.defined() ? e.frames.size(0) : e.features.size(0);
    s.k = e.k;  // the same for all episodes of an embodiment unless an episode was clamped
    s.rate_hz = rates_.at(e.embodiment);
  }
  for (const Pair& p : pairs_) ++out[episodes_[p.episode].embodiment].pairs;
  return out;
}

int64_t PairDataset::num_frames() const {
  int64_t n = 0;
  for (const LamEpisode& e : episodes_)
    n += e.frames.defined() ? e.frames.size(0) : e.features.size(0);
  return n;
}

}  // namespace anyact::learning::lam
