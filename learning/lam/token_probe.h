#pragma once
// Do the latent tokens carry the action? A linear probe (ridge regression on one-hot tokens,
// optionally of token pairs too) from a pair's tokens to the true action, fitted on some
// episodes and scored on held-out ones, per embodiment: accuracy for discrete-step agents, R^2
// otherwise (the paper's Table III claim, at small scale). Actions are read here only, never in
// training or labelling.
//
//   std::vector<ProbeResult> r = ProbeTokens(data, tokens, 16);   // tokens: pairs x N codes

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include <torch/torch.h>

#include "learning/lam/latent_action_model.h"
#include "learning/lam/pair_dataset.h"
#include "learning/lam/probe_fit.h"

namespace anyact::learning::lam {

// The tokens of every pair, in eval mode and without gradient.
struct PairLabels {
  torch::Tensor ti;     // pairs x N, stage-1 codebook
  torch::Tensor tc;     // pairs x N, stage-2 codebook (undefined for a stage-1 model)
  double recon = 0;     // mean MSE of the prediction of o_t+k (features, or pixels when kept)
  double copy = 0;      // mean feature MSE of o_t as the prediction: what the tokens must beat
  bool pixels = false;  // recon is in pixels (a pixel-target model), not comparable with copy
  struct Errors {
    int64_t pairs = 0;
    double recon = 0, copy = 0;  // means, as above
  };
  std::map<std::string, Errors> by_embodiment;  // the same means for each embodiment's pairs
};
PairLabels LabelPairs(LatentActionModel& model, const PairDataset& data,
                      const WordTokenizer* tokenizer, int64_t batch = 128);

// Each slot's codes as 0-based ids of its own min..max range, so side-by-side codebooks (ids
// offset) need no columns for each other's ids.
struct SlotCodes {
  torch::Tensor local;  // pairs x N
  std::vector<int64_t> lo, width;
};
SlotCodes Localise(const torch::Tensor& tokens);

// One-hot per token slot, plus a bias column: pairs x (N * num_codes + 1).
torch::Tensor OneHot(const torch::Tensor& tokens, int64_t num_codes);

// tokens: num_pairs x N int64 code ids (one codebook, or several side by side with ids offset
// so they do not collide), num_codes: the id range. The target of a pair (t, t + k) is the
// action at t for discrete agents and the mean action over [t, t + k) otherwise.
std::vector<ProbeResult> ProbeTokens(const PairDataset& data, const torch::Tensor& tokens,
                                     int64_t num_codes, const ProbeOptions& options = {});

// Which backbone features a reference probe reads (all patches, standardised).
enum class FeatureInput {
  kChange,   // o_t+k - o_t: what a linear map can read from the frames at all
  kCurrent,  // o_t alone: how much of the action the present frame already fixes, which a
             // decoder given o_t can predict without any token
};

// The backbone features of every pair, pairs x P * D, each column standardised (statistics of
// the inputs only), so a ridge means the same whatever the backbone's feature scale.
torch::Tensor FeatureMatrix(const PairDataset& data, FeatureInput input);

// The same probe on the backbone features: the references the tokens' scores are read against.
std::vector<ProbeResult> ProbeFeatures(const PairDataset& data, FeatureInput input,
                                       const ProbeOptions& options = {});

// The markdown table of prediction and copy MSE per embodiment: where the tokens help.
std::string ErrorTable(const PairLabels& labels);

// A set of tokens to probe: one codebook's, or several side by side with ids offset.
struct TokenSet {
  std::string name;
  torch::Tensor tokens;  // pairs x N code ids
  int64_t num_codes = 0;
};
// A model's token sets: its own codebook ("TI (stage 1)" or "genie (all change)"), and for
// stage 2 "TC (stage 2)" and both side by side, "TI + TC".
std::vector<TokenSet> TokenSets(const PairLabels& labels, const LamOptions& mo);

// The probes of one token set (or reference), per embodiment.
struct ProbeRow {
  std::string tokens;  // "TI (stage 1)", "TC (stage 2)", "TI + TC", a reference's name
  std::vector<ProbeResult> results;
};

// Every probe of a model's labels: its own codebook(s), both side by side for stage 2, then
// (with references) the feature-change and o_t-alone probes.
std::vector<ProbeRow> ProbeRows(const PairDataset& data, const PairLabels& labels,
                                const LamOptions& mo, bool references = true,
                                const ProbeOptions& options = {});

// The markdown table of probe rows, one line per token set and embodiment.
std::string ProbeTable(const std::vector<ProbeRow>& rows);
std::string ProbeTable(const PairDataset& data, const PairLabels& labels, const LamOptions& mo);

// (model name, row) pairs: the lines of the summary tables.
using SummaryRows = std::vector<std::pair<std::string, ProbeRow>>;

// One line per (model, token set) and a group of columns per embodiment, in first-seen order:
// head(e) names the group's columns, cells(e, r) fills them (r: the row's result for e, or null).
using ColumnHeads = std::function<std::vector<std::string>(const std::string& embodiment)>;
using ColumnCells =
    std::function<std::vector<std::string>(const std::string& embodiment, const ProbeResult* r)>;
std::string EmbodimentColumns(const SummaryRows& rows, const ColumnHeads& head,
                              const ColumnCells& cells);

// The scores side by side, as the paper's claim compares them: a column per embodiment, and
// one of the motion dimensions' R^2 for embodiments with open/close dimensions.
std::string ProbeSummary(const SummaryRows& rows);

// One line per (model, token set, continuous embodiment): each action dimension's R^2 with its
// share of the variance in brackets. rows: as for ProbeSummary.
std::string DimensionTable(const SummaryRows& rows);

// The probe on any pairs x F design matrix (rows in pair order, a bias column included).
std::vector<ProbeResult> ProbeInputs(const PairDataset& data, const torch::Tensor& inputs,
                                     const ProbeOptions& options = {});

}  // namespace anyact::learning::lam
