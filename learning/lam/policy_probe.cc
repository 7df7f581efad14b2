#include "learning/lam/policy_probe.h"

#include <algorithm>
#include <map>
#include <utility>

#include <fmt/format.h>

#include "learning/lam/word_tokenizer.h"

namespace anyact::learning::lam {
namespace {

// The classifier's targets: one one-hot block per slot, rows x sum(width).
torch::Tensor SlotTargets(const SlotCodes& s, const torch::Tensor& rows) {
  std::vector<torch::Tensor> blocks;
  const torch::Tensor local = s.local.index_select(0, rows);
  for (size_t i = 0; i < s.width.size(); ++i) {
    blocks.push_back(
        torch::one_hot(local.select(1, static_cast<int64_t>(i)), s.width[i]).to(torch::kDouble));
  }
  return torch::cat(blocks, 1);
}

// The argmax of each slot's block of classifier scores, back in the set's code ids.
torch::Tensor SlotArgmax(const SlotCodes& s, const torch::Tensor& scores) {
  std::vector<torch::Tensor> cols;
  int64_t at = 0;
  for (size_t i = 0; i < s.width.size(); ++i) {
    cols.push_back(scores.slice(1, at, at + s.width[i]).argmax(1) + s.lo[i]);
    at += s.width[i];
  }
  return torch::stack(cols, 1);
}

// Per slot, the share of test rows whose code is the slot's most common fitted code; the mean.
double MajorityShare(const torch::Tensor& train, const torch::Tensor& test) {
  double sum = 0;
  for (int64_t i = 0; i < train.size(1); ++i) {
    const torch::Tensor tr = train.select(1, i), te = test.select(1, i);
    const int64_t lo = tr.min().item<int64_t>();
    const int64_t mode = torch::bincount(tr - lo).argmax().item<int64_t>() + lo;
    sum += te.eq(mode).to(torch::kDouble).mean().item<double>();
  }
  return sum / static_cast<double>(train.size(1));
}

// The policy's history input: per slot, a one-hot of the code the pair before got (rows
// without one read 0), each column standardised as the other inputs.
torch::Tensor HistoryInputs(const SlotCodes& s, const torch::Tensor& previous) {
  const torch::Tensor has = previous.ge(0).to(torch::kDouble).unsqueeze(1);
  const torch::Tensor h = SlotTargets(s, previous.clamp_min(0)) * has;
  return (h - h.mean(0)) / h.std(0).clamp_min(1e-9);
}

}  // namespace

torch::Tensor PreviousPairs(const PairDataset& data) {
  std::map<std::pair<int, int>, int64_t> by_later;  // (episode, t + k) -> pair
  for (int64_t p = 0; p < data.num_pairs(); ++p)
    by_later[{data.EpisodeOf(p), data.FramesOf(p).second}] = p;
  torch::Tensor previous = torch::full({data.num_pairs()}, -1, torch::kInt64);
  auto at = previous.accessor<int64_t, 1>();
  for (int64_t p = 0; p < data.num_pairs(); ++p) {
    const auto it = by_later.find({data.EpisodeOf(p), data.FramesOf(p).first});
    if (it != by_later.end()) at[p] = it->second;
  }
  return previous;
}

torch::Tensor PolicyInputs(const PairDataset& data) {
  const torch::Tensor features = FeatureMatrix(data, FeatureInput::kCurrent);
  const WordTokenizer vocab = WordTokenizer::Build(data.Instructions());
  torch::Tensor words = torch::zeros({data.num_pairs(), vocab.size()}, torch::kDouble);
  auto present = words.accessor<double, 2>();  // not a tensor op per word
  for (int64_t p = 0; p < data.num_pairs(); ++p) {
    const std::string& text = data.episodes()[data.EpisodeOf(p)].instruction;
    const auto n = static_cast<int>(WordTokenizer::Words(text).size()) + 1;
    for (int64_t id : vocab.Encode(text, n))
      if (id >= WordTokenizer::kFirstWord) present[p][id] = 1.0;
  }
  words = (words - words.mean(0)) / words.std(0).clamp_min(1e-9);
  return torch::cat({features, words, torch::ones({data.num_pairs(), 1}, torch::kDouble)}, 1);
}

std::vector<ProbeRow> ProbePolicyPaths(const PairDataset& data, const torch::Tensor& inputs,
                                       const std::vector<TokenSet>& sets,
                                       const ProbeOptions& options, bool direct) {
  TORCH_CHECK(inputs.dim() == 2 && inputs.size(0) == data.num_pairs(), "policy probe: inputs ",
              inputs.sizes(), " are not pairs x F for ", data.num_pairs(), " pairs");
  std::vector<torch::Tensor> tokens;
  std::vector<SlotCodes> slots;
  for (const TokenSet& set : sets) {
    TORCH_CHECK(set.tokens.dim() == 2 && set.tokens.size(0) == data.num_pairs(),
                "policy probe: tokens of ", set.name, " are not pairs x N");
    tokens.push_back(set.tokens.to(torch::kInt64));
    slots.push_back(Localise(tokens.back()));
  }
  std::vector<torch::Tensor> history;  // per set, with options.history
  if (options.history) {
    const torch::Tensor previous = PreviousPairs(data);
    for (const SlotCodes& sc : slots) history.push_back(HistoryInputs(sc, previous));
  }
  // Dense inputs: one unit of shrinkage per column, as the feature references.
  const double dense_ridge = std::max(options.ridge, static_cast<double>(inputs.size(1)));
  const FoldRows rows = OverFolds(options, [&](const ProbeOptions& one) {
    FoldRows out(sets.size() + (direct ? 1 : 0));
    for (const EmbodimentSplit& s : SplitPairs(data, one)) {
      const torch::Tensor train = Ids(s.train), test = Ids(s.test);
      const torch::Tensor ptr = inputs.index_select(0, train), pte = inputs.index_select(0, test);
      std::vector<torch::Tensor> targets, scores;
      for (const SlotCodes& sc : slots) targets.push_back(SlotTargets(sc, train));
      if (history.empty()) {
        // One solve for every set's classifier: their targets side by side.
        const torch::Tensor all = pte.matmul(Ridge(ptr, torch::cat(targets, 1), dense_ridge));
        int64_t at = 0;
        for (const torch::Tensor& t : targets) {
          scores.push_back(all.slice(1, at, at + t.size(1)));
          at += t.size(1);
        }
      }
      for (size_t i = 0; i < history.size(); ++i) {
        const torch::Tensor xtr = torch::cat({ptr, history[i].index_select(0, train)}, 1);
        const torch::Tensor xte = torch::cat({pte, history[i].index_select(0, test)}, 1);
        const double r = std::max(options.ridge, static_cast<double>(xtr.size(1)));
        scores.push_back(xte.matmul(Ridge(xtr, targets[i], r)));
      }
      for (size_t i = 0; i < sets.size(); ++i) {
        const torch::Tensor predicted = SlotArgmax(slots[i], scores[i]);
        const torch::Tensor truth = tokens[i].index_select(0, test);
        const torch::Tensor fitted = tokens[i].index_select(0, train);
        // The decoder learns what each true token means; it is scored on the policy's tokens.
        ProbeResult r = FitAndScore(s, OneHot(fitted, sets[i].num_codes),
                                    OneHot(predicted, sets[i].num_codes), one.ridge);
        r.token_accuracy = predicted.eq(truth).to(torch::kDouble).mean().item<double>();
        r.token_baseline = MajorityShare(fitted, truth);
        out[i].push_back(r);
      }
      if (direct) out.back().push_back(FitAndScore(s, ptr, pte, dense_ridge));
    }
    return out;
  });
  std::vector<ProbeRow> result;
  for (size_t i = 0; i < sets.size(); ++i) result.push_back({sets[i].name, rows[i]});
  if (direct) result.push_back({"o_t + words (direct)", rows.back()});
  return result;
}

std::string TokenAccuracyTable(const SummaryRows& rows) {
  return EmbodimentColumns(
      rows, [](const std::string& e) { return std::vector<std::string>{e}; },
      [](const std::string&, const ProbeResult* r) {
        return std::vector<std::string>{
            r ? fmt::format("{:.3f} ({:.3f})", r->token_accuracy, r->token_baseline) : "-"};
      });
}

}  // namespace anyact::learning::lam
