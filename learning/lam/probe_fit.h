#pragma once
// The fitting under every probe of learning/lam: pairs split by held-out episode per
// embodiment, a ridge fit on the kept episodes and its score on the held-out ones (accuracy for
// discrete-step agents, variance-weighted R^2 otherwise), averaged over folds.
//
//   for (const EmbodimentSplit& s : SplitPairs(data, one_fold))
//     results.push_back(FitAndScore(s, x.index_select(0, Ids(s.train)), ..., 1e-2));

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <torch/torch.h>

#include "learning/lam/pair_dataset.h"

namespace anyact::learning::lam {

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
  // Policy path only (policy_probe.h): the held-out share of token slots the policy predicted
  // right, and the share its slots' most common fitted codes would get.
  double token_accuracy = 0, token_baseline = 0;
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
  // Policy path only (policy_probe.h): the policy also sees each token set's own tokens of the
  // pair before, (o_t-k, o_t), as UniVLA's policy prompt carries one step of history actions.
  bool history = false;
  void Validate() const;  // throws core::ConfigError naming the key and value
};

// One embodiment's pairs with actions in one fold. The target of a pair (t, t + k) is the
// action at t for discrete agents and the mean action over [t, t + k) otherwise.
struct EmbodimentSplit {
  std::string embodiment;
  bool discrete = false;
  std::vector<int64_t> train, test;  // pair ids
  torch::Tensor train_y, test_y;     // rows x A double
  torch::Tensor binary;              // continuous: per action dimension, -1 or +1 at every step
};
// Embodiments with both kept and held-out pairs, in name order (options.fold only).
std::vector<EmbodimentSplit> SplitPairs(const PairDataset& data, const ProbeOptions& options);

// Row ids as an index tensor.
torch::Tensor Ids(const std::vector<int64_t>& ids);

// Ridge weights; in the dual form (an n x n solve) when there are more inputs than rows.
torch::Tensor Ridge(const torch::Tensor& x, const torch::Tensor& y, double ridge);

// Fits x_train -> the split's targets, scores x_test (rows of s.train and s.test, in order).
ProbeResult FitAndScore(const EmbodimentSplit& s, const torch::Tensor& x_train,
                        const torch::Tensor& x_test, double ridge);

// Runs one_fold for each of options' folds and averages each row's results per embodiment
// (over the folds in which it has train and test pairs); with one fold, returns its rows.
using FoldRows = std::vector<std::vector<ProbeResult>>;
FoldRows OverFolds(const ProbeOptions& options,
                   const std::function<FoldRows(const ProbeOptions& one_fold)>& one_fold);

}  // namespace anyact::learning::lam
