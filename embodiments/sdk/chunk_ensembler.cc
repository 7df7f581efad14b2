#include "embodiments/sdk/chunk_ensembler.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <map>
#include <string>

#include "core/error.h"

namespace anyact::embodiments::sdk {
namespace {

std::string Shape(int chunk_size, int action_dim) {
  return std::to_string(chunk_size) + "x" + std::to_string(action_dim);
}

// Last step a chunk covers, in 64 bits so a step near UINT32_MAX cannot wrap.
uint64_t EndStep(uint32_t step, int chunk_size) {
  return static_cast<uint64_t>(step) + static_cast<uint64_t>(chunk_size) - 1;
}

}  // namespace

EnsembleParams EnsembleParamsFor(const EmbodimentSpec& spec, double decay) {
  EnsembleParams p{.decay = decay, .discrete = spec.discrete()};
  for (size_t i = 0; i < spec.actions.size(); ++i)
    if (spec.actions[i].binary && !p.discrete)
      p.snap.push_back({int(i), float(spec.actions[i].low), float(spec.actions[i].high)});
  return p;
}

void ChunkEnsembler::Add(uint32_t step, const ActionChunk& chunk) {
  const std::string shape = Shape(chunk.chunk_size, chunk.action_dim);
  if (chunk.chunk_size <= 0 || chunk.action_dim <= 0 ||
      chunk.values.size() != static_cast<size_t>(chunk.chunk_size) * chunk.action_dim) {
    throw core::ConfigError("chunk ensembler", "chunk", shape,
                            "needs a positive shape and chunk_size x action_dim values, has " +
                                std::to_string(chunk.values.size()));
  }
  if (chunk_size_ == 0) {
    chunk_size_ = chunk.chunk_size;
    action_dim_ = chunk.action_dim;
  } else if (chunk.chunk_size != chunk_size_ || chunk.action_dim != action_dim_) {
    throw core::ConfigError("chunk ensembler", "chunk", shape,
                            "differs from the first chunk's " + Shape(chunk_size_, action_dim_));
  }
  // Keep steps sorted even if a runner adds out of order; the same step replaces.
  auto it = chunks_.end();
  while (it != chunks_.begin() && std::prev(it)->step >= step) --it;
  if (it != chunks_.end() && it->step == step) {
    it->chunk = chunk;
  } else {
    chunks_.insert(it, Stored{step, chunk});
  }
  const size_t limit =
      static_cast<size_t>(params_.max_chunks > 0 ? params_.max_chunks : chunk_size_);
  while (chunks_.size() > limit) chunks_.pop_front();
}

std::optional<std::vector<float>> ChunkEnsembler::ActionAt(uint32_t step) {
  // All chunks have one size, so sorted starts mean sorted ends: the finished ones lead.
  while (!chunks_.empty() && EndStep(chunks_.front().step, chunk_size_) < step) {
    chunks_.pop_front();
  }
  // Covering chunks are the prefix that starts at or before `step`; the newest is its last.
  size_t covering = 0;
  while (covering < chunks_.size() && chunks_[covering].step <= step) ++covering;
  if (covering == 0) return std::nullopt;
  const uint32_t newest = chunks_[covering - 1].step;

  std::vector<double> weights(covering);
  for (size_t c = 0; c < covering; ++c) {
    weights[c] = std::exp(-params_.decay * static_cast<double>(newest - chunks_[c].step));
  }
  std::vector<float> action(static_cast<size_t>(action_dim_));
  for (int d = 0; d < action_dim_; ++d) {
    if (!params_.discrete) {
      double sum = 0, total = 0;
      for (size_t c = 0; c < covering; ++c) {
        const int row = static_cast<int>(step - chunks_[c].step);
        sum += weights[c] * chunks_[c].chunk.Row(row)[d];
        total += weights[c];
      }
      action[d] = static_cast<float>(sum / total);
      for (const EnsembleParams::Snap& s : params_.snap)
        if (s.column == d) action[d] = action[d] < 0.5f * (s.low + s.high) ? s.low : s.high;
      continue;
    }
    std::map<long, double> votes;
    double total = 0;
    for (size_t c = 0; c < covering; ++c) {
      const int row = static_cast<int>(step - chunks_[c].step);
      votes[std::lround(chunks_[c].chunk.Row(row)[d])] += weights[c];
      total += weights[c];
    }
    double best = 0;
    for (const auto& [id, weight] : votes) best = std::max(best, weight);
    // Sums of exponentials are rarely bit-equal: a tie is within rounding of the total.
    const double tolerance = 1e-9 * total;
    long choice = 0;
    for (size_t c = covering; c-- > 0;) {  // newest first, so ties go to the newest chunk
      const long id =
          std::lround(chunks_[c].chunk.Row(static_cast<int>(step - chunks_[c].step))[d]);
      if (votes[id] >= best - tolerance) {
        choice = id;
        break;
      }
    }
    action[d] = static_cast<float>(choice);
  }
  return action;
}

void ChunkEnsembler::Reset() { chunks_.clear(); }

}  // namespace anyact::embodiments::sdk
