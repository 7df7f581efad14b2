#pragma once
// Do the latent tokens carry the action? A linear probe (ridge regression on one-hot tokens,
// optionally of token pairs too) from a pair's tokens to the true action, fitted on some
// episodes and scored on held-out ones, per embodiment: accuracy for discrete-step agents, R^2
// otherwise (the paper's Table III claim, at small scale). Actions are read here only, never in
// training or labelling.
//
//   std::vector<ProbeResult> r = ProbeTokens(data, tokens, 16);   // tokens: pairs x N codes

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <torch/torch.h>

#include "learning/lam/latent_action_model.h"
#include "learning/lam/pair_dataset.h"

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

struct ProbeResult {
  std::string embodiment;
  bool discrete = false;
  int64_t train_pairs = 0, test_pairs = 0;
  double score = 0;     // held-out accuracy (discrete) or variance-weighted R^2
  double baseline = 0;  // majority class share (discrete) or 0 (R^2 of the mean)
  // Continuous actions: each dimension's held-out R^2 and its share of the held-out variance;
  // score is their share-weighted sum, so these say which dimensions it comes from.
  std::vector<double> dim_scores, dim_shares;
  // Continuous actions with open/close dimensions (every step -1 or +1: a gripper command):
  // the variance-weighted R^2 of the other dimensions alone. A gripper holds most of an arm's
  // action variance, and o_t shows whether it is closed, so score alone says little of motion.
  bool has_binary = false;
  double motion_score = 0;
};

struct ProbeOptions {
  double ridge = 1e-2;
  int holdout_every = 5;  // episodes with index % holdout_every == fold are held out
  int fold = 0;
  // Cross-validation: folds fold, fold + 1, ... are each held out in turn and the scores and
  // baselines averaged; train / test pairs are then summed over the folds.
  int folds = 1;
  // Token probes only: also a one-hot of the joint code of every two token slots, so the probe
  // can read an action that two tokens hold together (a one-hot linear probe adds their effects).
  bool pairs = false;
  void Validate() const;  // throws core::ConfigError naming the key and value
};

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

// The same probe on the backbone features: the references the tokens' scores are read against.
std::vector<ProbeResult> ProbeFeatures(const PairDataset& data, FeatureInput input,
                                       const ProbeOptions& options = {});

// The markdown table of prediction and copy MSE per embodiment: where the tokens help.
std::string ErrorTable(const PairLabels& labels);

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

// One line per (model, token set) and one column per embodiment: the scores side by side, as
// the paper's claim compares them. rows: (model name, row) pairs.
std::string ProbeSummary(const std::vector<std::pair<std::string, ProbeRow>>& rows);

// One line per (model, token set, continuous embodiment): each action dimension's R^2 with its
// share of the variance in brackets. rows: as for ProbeSummary.
std::string DimensionTable(const std::vector<std::pair<std::string, ProbeRow>>& rows);

// The probe on any pairs x F design matrix (rows in pair order, a bias column included).
std::vector<ProbeResult> ProbeInputs(const PairDataset& data, const torch::Tensor& inputs,
                                     const ProbeOptions& options = {});

}  // namespace anyact::learning::lam
