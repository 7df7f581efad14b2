#include "learning/lam/probe_fit.h"

#include <algorithm>
#include <map>

#include "core/error.h"

namespace anyact::learning::lam {

void ProbeOptions::Validate() const {
  auto bad = [](const char* key, int value, const char* why) {
    throw core::ConfigError("probe", key, std::to_string(value), why);
  };
  if (holdout_every < 2) bad("holdout_every", holdout_every, "must be >= 2");
  if (fold < 0 || fold >= holdout_every) bad("fold", fold, "must be in [0, holdout_every)");
  if (folds < 1 || fold + folds > holdout_every)
    bad("folds", folds, "must be >= 1 and leave fold + folds <= holdout_every");
}

std::vector<EmbodimentSplit> SplitPairs(const PairDataset& data, const ProbeOptions& options) {
  options.Validate();
  struct Rows {
    EmbodimentSplit split;
    std::vector<torch::Tensor> train_y, test_y;
  };
  std::map<std::string, Rows> by_embodiment;
  for (const LamEpisode& e : data.episodes()) {
    if (!e.actions.defined() || e.discrete) continue;
    const torch::Tensor b = ((e.actions.abs() - 1).abs() < 1e-6).all(0);
    torch::Tensor& all = by_embodiment[e.embodiment].split.binary;
    all = all.defined() ? all.logical_and(b) : b;
  }
  for (int64_t p = 0; p < data.num_pairs(); ++p) {
    const int ei = data.EpisodeOf(p);
    const LamEpisode& e = data.episodes()[ei];
    if (!e.actions.defined()) continue;
    const FramePair f = data.FramesOf(p);
    const torch::Tensor y =
        e.discrete ? e.actions[f.first] : e.actions.slice(0, f.first, f.second).mean(0);
    Rows& r = by_embodiment[e.embodiment];
    r.split.discrete = e.discrete;
    const bool held_out = ei % options.holdout_every == options.fold;
    (held_out ? r.split.test : r.split.train).push_back(p);
    (held_out ? r.test_y : r.train_y).push_back(y.to(torch::kDouble));
  }
  std::vector<EmbodimentSplit> splits;
  for (auto& [name, r] : by_embodiment) {
    if (r.split.train.empty() || r.split.test.empty()) continue;
    r.split.embodiment = name;
    r.split.train_y = torch::stack(r.train_y);
    r.split.test_y = torch::stack(r.test_y);
    splits.push_back(std::move(r.split));
  }
  return splits;
}

torch::Tensor Ids(const std::vector<int64_t>& ids) { return torch::tensor(ids, torch::kInt64); }

torch::Tensor Ridge(const torch::Tensor& x, const torch::Tensor& y, double ridge) {
  if (x.size(1) > x.size(0)) {
    const torch::Tensor eye = torch::eye(x.size(0), torch::kDouble) * ridge;
    return x.t().matmul(torch::linalg::solve(x.matmul(x.t()) + eye, y, true));
  }
  const torch::Tensor eye = torch::eye(x.size(1), torch::kDouble) * ridge;
  return torch::linalg::solve(x.t().matmul(x) + eye, x.t().matmul(y), true);
}

ProbeResult FitAndScore(const EmbodimentSplit& s, const torch::Tensor& xtr,
                        const torch::Tensor& xte, double ridge) {
  ProbeResult res;
  res.embodiment = s.embodiment;
  res.discrete = s.discrete;
  res.train_pairs = static_cast<int64_t>(s.train.size());
  res.test_pairs = static_cast<int64_t>(s.test.size());
  const torch::Tensor &ytr = s.train_y, &yte = s.test_y;
  if (s.discrete) {
    // Least squares on one-hot classes, argmax to predict (a linear classifier).
    const torch::Tensor ctr = ytr.flatten().round().to(torch::kInt64);
    const torch::Tensor cte = yte.flatten().round().to(torch::kInt64);
    const int64_t classes = std::max(ctr.max().item<int64_t>(), cte.max().item<int64_t>()) + 1;
    const torch::Tensor w = Ridge(xtr, torch::one_hot(ctr, classes).to(torch::kDouble), ridge);
    const torch::Tensor pred = xte.matmul(w).argmax(1);
    res.score = pred.eq(cte).to(torch::kDouble).mean().item<double>();
    res.baseline = torch::bincount(cte).max().item<double>() / static_cast<double>(cte.numel());
    return res;
  }
  const torch::Tensor w = Ridge(xtr, ytr, ridge);
  // Variance-weighted R^2 (1 - total squared error / total variance over the dimensions): a
  // plain mean over dimensions lets near-constant ones (an arm's roll and pitch, which the
  // expert holds at 0) swamp the ones that move, whatever the tokens carry.
  const torch::Tensor err_d = (xte.matmul(w) - yte).pow(2).sum(0);
  const torch::Tensor var_d = (yte - yte.mean(0)).pow(2).sum(0);
  const double err = err_d.sum().item<double>(), var = var_d.sum().item<double>();
  res.score = var > 1e-9 ? 1 - err / var : 0.0;
  for (int64_t d = 0; d < yte.size(1); ++d) {
    const double v = var_d[d].item<double>();
    res.dim_scores.push_back(v > 1e-12 ? 1 - err_d[d].item<double>() / v : 0.0);
    res.dim_shares.push_back(var > 1e-9 ? v / var : 0.0);
  }
  const torch::Tensor motion = s.binary.logical_not();
  if (s.binary.any().item<bool>() && motion.any().item<bool>()) {
    const double v = var_d.masked_select(motion).sum().item<double>();
    res.has_binary = true;
    res.motion_score = v > 1e-12 ? 1 - err_d.masked_select(motion).sum().item<double>() / v : 0;
  }
  return res;
}

FoldRows OverFolds(const ProbeOptions& options,
                   const std::function<FoldRows(const ProbeOptions& one_fold)>& one_fold) {
  options.Validate();
  if (options.folds == 1) return one_fold(options);
  // Per row, each embodiment's sums and the number of folds they came from.
  std::vector<std::map<std::string, std::pair<ProbeResult, int>>> sums;
  for (int f = options.fold; f < options.fold + options.folds; ++f) {
    ProbeOptions one = options;
    one.fold = f, one.folds = 1;
    const FoldRows rows = one_fold(one);
    sums.resize(std::max(sums.size(), rows.size()));
    for (size_t i = 0; i < rows.size(); ++i) {
      for (const ProbeResult& r : rows[i]) {
        auto [it, added] = sums[i].try_emplace(r.embodiment, r, 1);
        if (added) continue;
        ProbeResult& s = it->second.first;
        s.train_pairs += r.train_pairs, s.test_pairs += r.test_pairs;
        s.score += r.score, s.baseline += r.baseline, s.motion_score += r.motion_score;
        s.token_accuracy += r.token_accuracy, s.token_baseline += r.token_baseline;
        for (size_t d = 0; d < s.dim_scores.size() && d < r.dim_scores.size(); ++d)
          s.dim_scores[d] += r.dim_scores[d], s.dim_shares[d] += r.dim_shares[d];
        ++it->second.second;
      }
    }
  }
  FoldRows rows(sums.size());
  for (size_t i = 0; i < sums.size(); ++i) {
    for (auto& [name, sn] : sums[i]) {
      ProbeResult& r = sn.first;
      const double n = sn.second;
      r.score /= n, r.baseline /= n, r.motion_score /= n;
      r.token_accuracy /= n, r.token_baseline /= n;
      for (double& v : r.dim_scores) v /= n;
      for (double& v : r.dim_shares) v /= n;
      rows[i].push_back(r);
    }
  }
  return rows;
}

}  // namespace anyact::learning::lam
