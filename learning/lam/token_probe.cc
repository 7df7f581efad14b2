#include "learning/lam/token_probe.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <vector>

#include <fmt/format.h>

#include "core/error.h"

namespace anyact::learning::lam {
namespace {

// One-hot per token slot, plus a bias column: pairs x (N * K + 1).
torch::Tensor OneHot(const torch::Tensor& tokens, int64_t num_codes) {
  const torch::Tensor oh = torch::one_hot(tokens, num_codes).to(torch::kDouble);
  return torch::cat({oh.flatten(1), torch::ones({tokens.size(0), 1}, torch::kDouble)}, 1);
}

// The one-hots of OneHot, then per slot pair (i < j) a one-hot of their joint code. Each slot's
// ids are taken from its own min..max range, so side-by-side codebooks need no K^2 of zeros.
torch::Tensor PairHot(const torch::Tensor& tokens, int64_t num_codes) {
  std::vector<torch::Tensor> cols = {OneHot(tokens, num_codes)};
  const int64_t n = tokens.size(1);
  std::vector<torch::Tensor> local;
  std::vector<int64_t> width;
  for (int64_t i = 0; i < n; ++i) {
    const torch::Tensor t = tokens.select(1, i);
    const int64_t lo = t.min().item<int64_t>();
    local.push_back(t - lo);
    width.push_back(t.max().item<int64_t>() - lo + 1);
  }
  for (int64_t i = 0; i < n; ++i) {
    for (int64_t j = i + 1; j < n; ++j) {
      const torch::Tensor joint = local[i] * width[j] + local[j];
      cols.push_back(torch::one_hot(joint, width[i] * width[j]).to(torch::kDouble));
    }
  }
  return torch::cat(cols, 1);
}

// Ridge weights; in the dual form (an n x n solve) when there are more inputs than rows.
torch::Tensor Ridge(const torch::Tensor& x, const torch::Tensor& y, double ridge) {
  if (x.size(1) > x.size(0)) {
    const torch::Tensor eye = torch::eye(x.size(0), torch::kDouble) * ridge;
    return x.t().matmul(torch::linalg::solve(x.matmul(x.t()) + eye, y, true));
  }
  const torch::Tensor eye = torch::eye(x.size(1), torch::kDouble) * ridge;
  return torch::linalg::solve(x.t().matmul(x) + eye, x.t().matmul(y), true);
}

}  // namespace

PairLabels LabelPairs(LatentActionModel& model, const PairDataset& data,
                      const WordTokenizer* tokenizer, int64_t batch) {
  torch::NoGradGuard no_grad;
  const bool was_training = model->is_training();
  model->eval();
  std::vector<torch::Tensor> ti, tc;
  PairLabels labels;
  const auto grid = static_cast<int64_t>(std::lround(std::sqrt(model->options().num_patches)));
  for (const std::vector<int64_t>& ids : data.InOrder(batch)) {
    const PairDataset::Batch b = data.Gather(ids, tokenizer, model->options().max_words);
    // A pixel-target model is scored on pixels when the frames were kept.
    torch::Tensor target;
    if (model->options().target_dim > 0 && data.episodes().front().frames.defined())
      target = data.PixelTargets(ids, grid);
    const LamOutput out = model->forward(b.o_t, b.o_tk, b.words, target);
    // Per pair: the mean squared error over patches and values.
    const torch::Tensor copy = (b.o_t - b.o_tk).pow(2).mean({1, 2}).to(torch::kDouble);
    torch::Tensor recon = torch::zeros_like(copy);
    if (out.recon_loss.defined()) {
      labels.pixels = target.defined();
      const torch::Tensor truth = target.defined() ? target : b.o_tk;
      recon = (out.prediction - truth).pow(2).mean({1, 2}).to(torch::kDouble);
    }
    labels.recon += recon.sum().item<double>();
    labels.copy += copy.sum().item<double>();
    // One read of each batch's values, not a tensor op per pair.
    const auto r = recon.accessor<double, 1>(), c = copy.accessor<double, 1>();
    for (size_t i = 0; i < ids.size(); ++i) {
      PairLabels::Errors& e =
          labels.by_embodiment[data.episodes()[data.EpisodeOf(ids[i])].embodiment];
      ++e.pairs;
      e.recon += r[static_cast<int64_t>(i)];
      e.copy += c[static_cast<int64_t>(i)];
    }
    ti.push_back(out.ti.indices);
    if (out.tc) tc.push_back(out.tc->indices);
  }
  model->train(was_training);
  labels.recon /= static_cast<double>(std::max<int64_t>(data.num_pairs(), 1));
  labels.copy /= static_cast<double>(std::max<int64_t>(data.num_pairs(), 1));
  for (auto& [name, e] : labels.by_embodiment) {
    e.recon /= static_cast<double>(e.pairs);
    e.copy /= static_cast<double>(e.pairs);
  }
  if (!ti.empty()) labels.ti = torch::cat(ti);
  if (!tc.empty()) labels.tc = torch::cat(tc);
  return labels;
}

std::vector<ProbeResult> ProbeTokens(const PairDataset& data, const torch::Tensor& tokens,
                                     int64_t num_codes, const ProbeOptions& options) {
  TORCH_CHECK(tokens.dim() == 2 && tokens.size(0) == data.num_pairs(), "probe: tokens ",
              tokens.sizes(), " are not pairs x N for ", data.num_pairs(), " pairs");
  const torch::Tensor t = tokens.to(torch::kInt64);
  return ProbeInputs(data, options.pairs ? PairHot(t, num_codes) : OneHot(t, num_codes), options);
}

std::vector<ProbeResult> ProbeFeatures(const PairDataset& data, FeatureInput input,
                                       const ProbeOptions& options) {
  std::vector<torch::Tensor> rows;
  for (int64_t p = 0; p < data.num_pairs(); ++p) {
    const LamEpisode& e = data.episodes()[data.EpisodeOf(p)];
    TORCH_CHECK(e.features.defined(), "probe: call ComputeFeatures first");
    const FramePair f = data.FramesOf(p);
    rows.push_back(input == FeatureInput::kChange
                       ? (e.features[f.second] - e.features[f.first]).flatten()
                       : e.features[f.first].flatten());
  }
  torch::Tensor x = torch::stack(rows).to(torch::kDouble);
  // Standardised columns (statistics of the inputs only, never of the actions), so the ridge
  // means the same whatever the backbone's feature scale.
  x = (x - x.mean(0)) / x.std(0).clamp_min(1e-9);
  ProbeOptions o = options;
  // Thousands of dense inputs need more shrinkage than one-hots: one unit per input column.
  o.ridge = std::max(o.ridge, static_cast<double>(x.size(1)));
  return ProbeInputs(data, torch::cat({x, torch::ones({x.size(0), 1}, torch::kDouble)}, 1), o);
}

void ProbeOptions::Validate() const {
  auto bad = [](const char* key, int value, const char* why) {
    throw core::ConfigError("probe", key, std::to_string(value), why);
  };
  if (holdout_every < 2) bad("holdout_every", holdout_every, "must be >= 2");
  if (fold < 0 || fold >= holdout_every) bad("fold", fold, "must be in [0, holdout_every)");
  if (folds < 1 || fold + folds > holdout_every)
    bad("folds", folds, "must be >= 1 and leave fold + folds <= holdout_every");
}

std::vector<ProbeResult> ProbeInputs(const PairDataset& data, const torch::Tensor& x_all,
                                     const ProbeOptions& options) {
  options.Validate();
  if (options.folds > 1) {
    // Each embodiment's scores averaged over the folds in which it has train and test pairs.
    std::map<std::string, std::pair<ProbeResult, int>> sum;
    for (int f = options.fold; f < options.fold + options.folds; ++f) {
      ProbeOptions one = options;
      one.fold = f, one.folds = 1;
      for (const ProbeResult& r : ProbeInputs(data, x_all, one)) {
        auto [it, added] = sum.try_emplace(r.embodiment, r, 1);
        if (added) continue;
        ProbeResult& s = it->second.first;
        s.train_pairs += r.train_pairs, s.test_pairs += r.test_pairs;
        s.score += r.score, s.baseline += r.baseline, s.motion_score += r.motion_score;
        for (size_t d = 0; d < s.dim_scores.size() && d < r.dim_scores.size(); ++d)
          s.dim_scores[d] += r.dim_scores[d], s.dim_shares[d] += r.dim_shares[d];
        ++it->second.second;
      }
    }
    std::vector<ProbeResult> results;
    for (auto& [name, sn] : sum) {
      sn.first.score /= sn.second, sn.first.baseline /= sn.second;
      sn.first.motion_score /= sn.second;
      for (double& v : sn.first.dim_scores) v /= sn.second;
      for (double& v : sn.first.dim_shares) v /= sn.second;
      results.push_back(sn.first);
    }
    return results;
  }
  TORCH_CHECK(x_all.dim() == 2 && x_all.size(0) == data.num_pairs(), "probe: inputs ",
              x_all.sizes(), " are not pairs x F for ", data.num_pairs(), " pairs");
  // Rows of each embodiment, split by episode.
  struct Rows {
    std::vector<int64_t> train, test;
    std::vector<torch::Tensor> train_y, test_y;
    bool discrete = false;
    torch::Tensor binary;  // per action dimension: -1 or +1 at every step of every episode
  };
  std::map<std::string, Rows> by_embodiment;
  for (const LamEpisode& e : data.episodes()) {
    if (!e.actions.defined() || e.discrete) continue;
    const torch::Tensor b = ((e.actions.abs() - 1).abs() < 1e-6).all(0);
    torch::Tensor& all = by_embodiment[e.embodiment].binary;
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
    r.discrete = e.discrete;
    const bool held_out = ei % options.holdout_every == options.fold;
    (held_out ? r.test : r.train).push_back(p);
    (held_out ? r.test_y : r.train_y).push_back(y.to(torch::kDouble));
  }
  std::vector<ProbeResult> results;
  for (auto& [name, r] : by_embodiment) {
    if (r.train.empty() || r.test.empty()) continue;
    ProbeResult res;
    res.embodiment = name;
    res.discrete = r.discrete;
    res.train_pairs = static_cast<int64_t>(r.train.size());
    res.test_pairs = static_cast<int64_t>(r.test.size());
    const torch::Tensor xtr = x_all.index_select(0, torch::tensor(r.train, torch::kInt64));
    const torch::Tensor xte = x_all.index_select(0, torch::tensor(r.test, torch::kInt64));
    torch::Tensor ytr = torch::stack(r.train_y), yte = torch::stack(r.test_y);
    if (r.discrete) {
      // Least squares on one-hot classes, argmax to predict (a linear classifier).
      const torch::Tensor ctr = ytr.flatten().round().to(torch::kInt64);
      const torch::Tensor cte = yte.flatten().round().to(torch::kInt64);
      const int64_t classes = std::max(ctr.max().item<int64_t>(), cte.max().item<int64_t>()) + 1;
      const torch::Tensor w =
          Ridge(xtr, torch::one_hot(ctr, classes).to(torch::kDouble), options.ridge);
      const torch::Tensor pred = xte.matmul(w).argmax(1);
      res.score = pred.eq(cte).to(torch::kDouble).mean().item<double>();
      res.baseline = torch::bincount(cte).max().item<double>() / static_cast<double>(cte.numel());
    } else {
      const torch::Tensor w = Ridge(xtr, ytr, options.ridge);
      // Variance-weighted R^2 (1 - total squared error / total variance over the dimensions):
      // a plain mean over dimensions lets near-constant ones (an arm's roll and pitch, which the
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
      const torch::Tensor motion = r.binary.logical_not();
      if (r.binary.any().item<bool>() && motion.any().item<bool>()) {
        const double v = var_d.masked_select(motion).sum().item<double>();
        res.has_binary = true;
        res.motion_score = v > 1e-12 ? 1 - err_d.masked_select(motion).sum().item<double>() / v : 0;
      }
    }
    results.push_back(res);
  }
  return results;
}

std::string ErrorTable(const PairLabels& labels) {
  std::string table =
      "\n| embodiment | pairs | prediction MSE | copy-o_t MSE | prediction / copy |\n"
      "|---|---|---|---|---|\n";
  for (const auto& [name, e] : labels.by_embodiment) {
    const std::string ratio = labels.pixels ? "- (pixels)"
                              : e.copy <= 0 ? "-"
                                            : fmt::format("{:.3f}", e.recon / e.copy);
    table +=
        fmt::format("| {} | {} | {:.5f} | {:.5f} | {} |\n", name, e.pairs, e.recon, e.copy, ratio);
  }
  return table;
}

std::vector<ProbeRow> ProbeRows(const PairDataset& data, const PairLabels& labels,
                                const LamOptions& mo, bool references,
                                const ProbeOptions& options) {
  std::vector<ProbeRow> rows;
  rows.push_back({!mo.language ? "genie (all change)" : "TI (stage 1)",
                  ProbeTokens(data, labels.ti, mo.num_codes, options)});
  if (labels.tc.defined()) {
    rows.push_back({"TC (stage 2)", ProbeTokens(data, labels.tc, mo.TcCodes(), options)});
    rows.push_back(
        {"TI + TC", ProbeTokens(data, torch::cat({labels.ti, labels.tc + mo.num_codes}, 1),
                                mo.num_codes + mo.TcCodes(), options)});
  }
  if (references) {
    rows.push_back(
        {"feature change (reference)", ProbeFeatures(data, FeatureInput::kChange, options)});
    rows.push_back({"o_t alone (reference)", ProbeFeatures(data, FeatureInput::kCurrent, options)});
  }
  return rows;
}

std::string ProbeTable(const std::vector<ProbeRow>& rows) {
  std::string table =
      "\n| tokens | embodiment | probe | held-out score | motion R^2 | baseline | train / test "
      "pairs |\n|---|---|---|---|---|---|---|\n";
  for (const ProbeRow& row : rows) {
    for (const ProbeResult& r : row.results) {
      table += fmt::format("| {} | {} | {} | {:.3f} | {} | {:.3f} | {} / {} |\n", row.tokens,
                           r.embodiment, r.discrete ? "accuracy" : "R^2", r.score,
                           r.has_binary ? fmt::format("{:.3f}", r.motion_score) : "-", r.baseline,
                           r.train_pairs, r.test_pairs);
    }
  }
  return table;
}

std::string ProbeTable(const PairDataset& data, const PairLabels& labels, const LamOptions& mo) {
  return ProbeTable(ProbeRows(data, labels, mo));
}

std::string ProbeSummary(const std::vector<std::pair<std::string, ProbeRow>>& rows) {
  std::vector<std::string> embodiments;  // in first-seen order
  for (const auto& [model, row] : rows) {
    for (const ProbeResult& r : row.results)
      if (std::find(embodiments.begin(), embodiments.end(), r.embodiment) == embodiments.end())
        embodiments.push_back(r.embodiment);
  }
  auto any = [&](const std::string& e, bool ProbeResult::*flag) {
    return std::any_of(rows.begin(), rows.end(), [&](const auto& mr) {
      return std::any_of(mr.second.results.begin(), mr.second.results.end(),
                         [&](const ProbeResult& r) { return r.embodiment == e && r.*flag; });
    });
  };
  std::string table = "\n| model | tokens |", rule = "|---|---|";
  for (const std::string& e : embodiments) {
    table += fmt::format(" {} {} |", e, any(e, &ProbeResult::discrete) ? "accuracy" : "R^2");
    rule += "---|";
    if (any(e, &ProbeResult::has_binary))
      table += fmt::format(" {} motion R^2 |", e), rule += "---|";
  }
  table += "\n" + rule + "\n";
  for (const auto& [model, row] : rows) {
    table += fmt::format("| {} | {} |", model, row.tokens);
    for (const std::string& e : embodiments) {
      const auto it = std::find_if(row.results.begin(), row.results.end(),
                                   [&](const ProbeResult& r) { return r.embodiment == e; });
      const bool found = it != row.results.end();
      table += found ? fmt::format(" {:.3f} |", it->score) : std::string(" - |");
      if (any(e, &ProbeResult::has_binary))
        table += found && it->has_binary ? fmt::format(" {:.3f} |", it->motion_score) : " - |";
    }
    table += "\n";
  }
  return table;
}

std::string DimensionTable(const std::vector<std::pair<std::string, ProbeRow>>& rows) {
  size_t dims = 0;
  for (const auto& [model, row] : rows)
    for (const ProbeResult& r : row.results) dims = std::max(dims, r.dim_scores.size());
  std::string table = "\n| model | tokens | embodiment |", rule = "|---|---|---|";
  for (size_t d = 0; d < dims; ++d) table += fmt::format(" a{} R^2 (share) |", d), rule += "---|";
  table += "\n" + rule + "\n";
  for (const auto& [model, row] : rows) {
    for (const ProbeResult& r : row.results) {
      if (r.discrete || r.dim_scores.empty()) continue;
      table += fmt::format("| {} | {} | {} |", model, row.tokens, r.embodiment);
      for (size_t d = 0; d < dims; ++d) {
        table += d < r.dim_scores.size()
                     ? fmt::format(" {:.3f} ({:.2f}) |", r.dim_scores[d], r.dim_shares[d])
                     : std::string(" - |");
      }
      table += "\n";
    }
  }
  return table;
}

}  // namespace anyact::learning::lam
