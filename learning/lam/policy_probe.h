#pragma once
// The paper's downstream test (its Table III scores policies trained on each kind of latent
// action label) as a linear stand-in. A "policy" that sees only o_t's backbone features and the
// instruction's words predicts each token slot (a ridge classifier fitted on the kept episodes'
// tokens); the token probe, fitted on the kept episodes' true tokens, turns the tokens it
// predicts for the held-out episodes into actions. Tokens that carry motion no policy can
// foresee from o_t and the instruction are predicted wrong and decode to wrong actions, however
// much of the action the true tokens hold: the paper's reason why task-irrelevant and
// Genie-style labels make worse policies.
//
//   const torch::Tensor x = PolicyInputs(data);
//   std::vector<ProbeRow> rows = ProbePolicyPaths(data, x, {{"TC", labels.tc, 16}}, options);

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <torch/torch.h>

#include "learning/lam/pair_dataset.h"
#include "learning/lam/probe_fit.h"
#include "learning/lam/token_probe.h"

namespace anyact::learning::lam {

// What the policy sees of every pair: o_t's standardised features, one column per instruction
// word (present or not, standardised) and a bias column.
torch::Tensor PolicyInputs(const PairDataset& data);

// Per pair, the pair whose later frame is its earlier one, (o_t-k, o_t) in the same episode,
// or -1 where there is none (an episode's first k frames).
torch::Tensor PreviousPairs(const PairDataset& data);

// One row per token set, in order, then (with direct) "o_t + words (direct)": the same inputs
// fitted to the actions themselves, which no token set can beat with a linear policy. Each
// token row's results hold the action score through the predicted tokens and their accuracy.
// With options.history each set's policy also reads the set's tokens of PreviousPairs (true
// labels, as in training; an episode's first pairs read none), one solve per set.
std::vector<ProbeRow> ProbePolicyPaths(const PairDataset& data, const torch::Tensor& inputs,
                                       const std::vector<TokenSet>& sets,
                                       const ProbeOptions& options = {}, bool direct = true);

// One line per (model, token set), one column per embodiment: the share of token slots the
// policy predicted right, with the share its slots' most common codes get in brackets.
std::string TokenAccuracyTable(const SummaryRows& rows);

}  // namespace anyact::learning::lam
