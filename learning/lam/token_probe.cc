#include "learning/lam/token_probe.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <vector>

#include <fmt/format.h>

namespace anyact::learning::lam {

SlotCodes Localise(const torch::Tensor& tokens) {
  SlotCodes s;
  std::vector<torch::Tensor> cols;
  for (int64_t i = 0; i < tokens.size(1); ++i) {
    const torch::Tensor t = tokens.select(1, i);
    s.lo.push_back(t.min().item<int64_t>());
    s.width.push_back(t.max().item<int64_t>() - s.lo.back() + 1);
    cols.push_back(t - s.lo.back());
  }
  s.local = torch::stack(cols, 1);
  return s;
}

torch::Tensor OneHot(const torch::Tensor& tokens, int64_t num_codes) {
  const torch::Tensor oh = torch::one_hot(tokens, num_codes).to(torch::kDouble);
  return torch::cat({oh.flatten(1), torch::ones({tokens.size(0), 1}, torch::kDouble)}, 1);
}

namespace {

// The one-hots of OneHot, then per slot pair (i < j) a one-hot of their joint code, in each
// slot's local ids (side-by-side codebooks need no K^2 of zeros).
torch::Tensor PairHot(const torch::Tensor& tokens, int64_t num_codes) {
  std::vector<torch::Tensor> cols = {OneHot(tokens, num_codes)};
  const SlotCodes s = Localise(tokens);
  const int64_t n = tokens.size(1);
  for (int64_t i = 0; i < n; ++i) {
    for (int64_t j = i + 1; j < n; ++j) {
      const torch::Tensor joint = s.local.select(1, i) * s.width[j] + s.local.select(1, j);
      cols.push_back(torch::one_hot(joint, s.width[i] * s.width[j]).to(torch::kDouble));
    }
  }
  return torch::cat(cols, 1);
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

torch::Tensor FeatureMatrix(const PairDataset& data, FeatureInput input) {
  std::vector<torch::Tensor> rows;
  for (int64_t p = 0; p < data.num_pairs(); ++p) {
    const LamEpisode& e = data.episodes()[data.EpisodeOf(p)];
    TORCH_CHECK(e.features.defined(), "probe: call ComputeFeatures first");
    const FramePair f = data.FramesOf(p);
    rows.push_back(input == FeatureInput::kChange
                       ? (e.features[f.second] - e.features[f.first]).flatten()
                       : e.features[f.first].flatten());
  }
  const torch::Tensor x = torch::stack(rows).to(torch::kDouble);
  // Statistics of the inputs only, never of the actions.
  return (x - x.mean(0)) / x.std(0).clamp_min(1e-9);
}

std::vector<ProbeResult> ProbeFeatures(const PairDataset& data, FeatureInput input,
                                       const ProbeOptions& options) {
  const torch::Tensor x = FeatureMatrix(data, input);
  ProbeOptions o = options;
  // Thousands of dense inputs need more shrinkage than one-hots: one unit per input column.
  o.ridge = std::max(o.ridge, static_cast<double>(x.size(1)));
  return ProbeInputs(data, torch::cat({x, torch::ones({x.size(0), 1}, torch::kDouble)}, 1), o);
}

std::vector<ProbeResult> ProbeInputs(const PairDataset& data, const torch::Tensor& x_all,
                                     const ProbeOptions& options) {
  TORCH_CHECK(x_all.dim() == 2 && x_all.size(0) == data.num_pairs(), "probe: inputs ",
              x_all.sizes(), " are not pairs x F for ", data.num_pairs(), " pairs");
  return OverFolds(
             options,
             [&](const ProbeOptions& one) {
               std::vector<ProbeResult> results;
               for (const EmbodimentSplit& s : SplitPairs(data, one)) {
                 results.push_back(FitAndScore(s, x_all.index_select(0, Ids(s.train)),
                                               x_all.index_select(0, Ids(s.test)), one.ridge));
               }
               return FoldRows{results};
             })
      .front();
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

std::vector<TokenSet> TokenSets(const PairLabels& labels, const LamOptions& mo) {
  std::vector<TokenSet> sets = {
      {!mo.language ? "genie (all change)" : "TI (stage 1)", labels.ti, mo.num_codes}};
  if (labels.tc.defined()) {
    sets.push_back({"TC (stage 2)", labels.tc, mo.TcCodes()});
    sets.push_back({"TI + TC", torch::cat({labels.ti, labels.tc + mo.num_codes}, 1),
                    mo.num_codes + mo.TcCodes()});
  }
  return sets;
}

std::vector<ProbeRow> ProbeRows(const PairDataset& data, const PairLabels& labels,
                                const LamOptions& mo, bool references,
                                const ProbeOptions& options) {
  std::vector<ProbeRow> rows;
  for (const TokenSet& set : TokenSets(labels, mo))
    rows.push_back({set.name, ProbeTokens(data, set.tokens, set.num_codes, options)});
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

std::string EmbodimentColumns(const SummaryRows& rows, const ColumnHeads& head,
                              const ColumnCells& cells) {
  std::vector<std::string> embodiments;  // in first-seen order
  for (const auto& [model, row] : rows) {
    for (const ProbeResult& r : row.results)
      if (std::find(embodiments.begin(), embodiments.end(), r.embodiment) == embodiments.end())
        embodiments.push_back(r.embodiment);
  }
  std::string table = "\n| model | tokens |", rule = "|---|---|";
  for (const std::string& e : embodiments)
    for (const std::string& h : head(e)) table += " " + h + " |", rule += "---|";
  table += "\n" + rule + "\n";
  for (const auto& [model, row] : rows) {
    table += fmt::format("| {} | {} |", model, row.tokens);
    for (const std::string& e : embodiments) {
      const auto it = std::find_if(row.results.begin(), row.results.end(),
                                   [&](const ProbeResult& r) { return r.embodiment == e; });
      for (const std::string& c : cells(e, it == row.results.end() ? nullptr : &*it))
        table += " " + c + " |";
    }
    table += "\n";
  }
  return table;
}

std::string ProbeSummary(const SummaryRows& rows) {
  auto any = [&](const std::string& e, bool ProbeResult::*flag) {
    return std::any_of(rows.begin(), rows.end(), [&](const auto& mr) {
      return std::any_of(mr.second.results.begin(), mr.second.results.end(),
                         [&](const ProbeResult& r) { return r.embodiment == e && r.*flag; });
    });
  };
  const auto head = [&](const std::string& e) {
    std::vector<std::string> h = {e + (any(e, &ProbeResult::discrete) ? " accuracy" : " R^2")};
    if (any(e, &ProbeResult::has_binary)) h.push_back(e + " motion R^2");
    return h;
  };
  const auto cells = [&](const std::string& e, const ProbeResult* r) {
    std::vector<std::string> c = {r ? fmt::format("{:.3f}", r->score) : "-"};
    if (any(e, &ProbeResult::has_binary))
      c.push_back(r && r->has_binary ? fmt::format("{:.3f}", r->motion_score) : "-");
    return c;
  };
  return EmbodimentColumns(rows, head, cells);
}

std::string DimensionTable(const SummaryRows& rows) {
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
