// anyact lam probe: do a model's tokens carry the actions? Labels every frame pair of the
// datasets with the model and fits the held-out linear probe per embodiment (the table `train
// lam` ends with), beside the backbone's feature change as the reference. Compare folders
// (task-centric, task-irrelevant, Genie-style, pixel targets) on the same data. --policy adds
// the policy path of learning/lam/policy_probe.h: how well a linear policy's predicted tokens
// decode to actions; --history gives that policy one step of history tokens too.

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <iterator>
#include <map>
#include <memory>

#include "core/error.h"
#include "core/random.h"
#include "learning/lam/lam_folder.h"
#include "learning/lam/policy_probe.h"
#include "tools/verbs.h"

namespace anyact::tools {
namespace {

using namespace anyact::learning::lam;

struct LamProbeOptions {
  std::vector<std::string> lams, data;
  int stride = 1, threads = 2;
  int folds = 1;         // held-out folds averaged (1 in 5 episodes held out in each)
  bool dims = false;     // a table of each action dimension's R^2 too
  bool pairs = false;    // the token probes also read each two slots' joint code
  bool policy = false;   // the policy path: tokens predicted from o_t and words, then decoded
  bool history = false;  // a second policy path whose policy also reads the tokens before
};

// What the reference probes read: each episode's pair interval and backbone features. Folders
// with another window or backbone get references of their own.
uint64_t PairsKey(const PairDataset& data) {
  uint64_t h = core::kFnvOffset;
  for (const LamEpisode& e : data.episodes()) {
    const torch::Tensor f = e.features.contiguous();
    h = core::Fnv(&e.k, sizeof(e.k), h);
    h = core::Fnv(f.data_ptr(), static_cast<size_t>(f.numel() * f.element_size()), h);
  }
  return h;
}

int Run(const LamProbeOptions& o) {
  if (o.stride < 1)
    throw core::ConfigError("lam probe", "--stride", std::to_string(o.stride), "must be >= 1");
  ProbeOptions po;
  po.folds = o.folds;
  po.pairs = o.pairs;
  if (o.folds < 1 || o.folds > po.holdout_every) {
    throw core::ConfigError("lam probe", "--folds", std::to_string(o.folds),
                            "must be in [1, " + std::to_string(po.holdout_every) + "]");
  }
  if (o.history && !o.policy)
    throw core::ConfigError("lam probe", "--history", "true", "is a choice of --policy");
  if (o.pairs)
    std::printf("Token probes: one-hots of each token and of each two tokens' joint code.\n");
  if (o.folds > 1)
    std::printf("Scores: the mean of %d folds, each holding out 1 episode in %d.\n", o.folds,
                po.holdout_every);
  SummaryRows summary, policy, with_history;
  std::vector<uint64_t> keys;  // of the pairs whose references are in the summary
  std::map<uint64_t, torch::Tensor> policy_inputs;  // by the same key
  for (size_t i = 0; i < o.lams.size(); ++i) {
    const std::string& dir = o.lams[i];
    LamFolder lam = LoadLamFolder(dir);
    const LabelledPairs labelled = LabelDatasets(lam, o.data, o.stride, false, o.threads);
    std::printf("\n## %s (%s codebook%s): prediction MSE %.5f, copying o_t %.5f\n", dir.c_str(),
                lam.codebook().c_str(),
                lam.model->options().target_dim > 0 ? ", pixel targets" : "", labelled.labels.recon,
                labelled.labels.copy);
    std::printf("%s", ErrorTable(labelled.labels).c_str());
    // The references depend on the pairs and their features only: once per distinct set.
    const uint64_t key = PairsKey(labelled.data);
    const bool new_pairs = std::find(keys.begin(), keys.end(), key) == keys.end();
    if (new_pairs) keys.push_back(key);
    const std::vector<ProbeRow> rows =
        ProbeRows(labelled.data, labelled.labels, lam.model->options(), new_pairs, po);
    std::printf("%s", ProbeTable(rows).c_str());
    std::fflush(stdout);  // a table per model as it is done, not all at the end
    for (const ProbeRow& row : rows) {
      const bool reference = row.tokens.ends_with("(reference)");
      summary.emplace_back(reference ? "- (pairs of " + dir + ")" : dir, row);
    }
    if (!o.policy) continue;
    // The policy's inputs depend on the pairs only, and the direct fit is printed once per set.
    auto [inputs, added] = policy_inputs.try_emplace(key);
    if (added) inputs->second = PolicyInputs(labelled.data);
    const std::vector<TokenSet> sets = TokenSets(labelled.labels, lam.model->options());
    const std::vector<ProbeRow> paths =
        ProbePolicyPaths(labelled.data, inputs->second, sets, po, new_pairs);
    for (const ProbeRow& row : paths) {
      const bool direct = new_pairs && &row == &paths.back();
      policy.emplace_back(direct ? "- (pairs of " + dir + ")" : dir, row);
    }
    if (!o.history) continue;
    ProbeOptions ph = po;
    ph.history = true;
    for (const ProbeRow& row : ProbePolicyPaths(labelled.data, inputs->second, sets, ph, false))
      with_history.emplace_back(dir, row);
  }
  for (auto* rows : {&summary, &policy}) {
    if (keys.size() == 1) {
      for (auto& [model, row] : *rows)
        if (model.starts_with("-")) model = "-";  // one set of pairs: no need to say whose
    }
    // References last, below every model's tokens.
    std::stable_partition(rows->begin(), rows->end(),
                          [](const auto& mr) { return !mr.first.starts_with("-"); });
  }
  std::printf("\n## All models, held-out score per embodiment\n%s", ProbeSummary(summary).c_str());
  if (o.dims) {
    std::printf("\n## Per action dimension: held-out R^2 (share of the variance)\n%s",
                DimensionTable(summary).c_str());
  }
  if (o.policy) {
    std::printf(
        "\n## Policy path: held-out score of the actions decoded from the tokens a linear policy "
        "predicts from o_t and the instruction's words\n%s",
        ProbeSummary(policy).c_str());
    SummaryRows tokens;  // the direct rows predict no token
    std::copy_if(policy.begin(), policy.end(), std::back_inserter(tokens),
                 [](const auto& mr) { return !mr.first.starts_with("-"); });
    std::printf("\n## Policy path: share of token slots predicted right (most common code's)\n%s",
                TokenAccuracyTable(tokens).c_str());
  }
  if (o.history) {
    std::printf(
        "\n## Policy path with one step of history: the policy also reads each set's own tokens "
        "of (o_t-k, o_t)\n%s",
        ProbeSummary(with_history).c_str());
    std::printf("\n## Policy path with history: share of token slots predicted right\n%s",
                TokenAccuracyTable(with_history).c_str());
  }
  return 0;
}

}  // namespace

void RegisterLamProbe(CLI::App* lam) {
  auto o = std::make_shared<LamProbeOptions>();
  auto* sub = lam->add_subcommand(
      "probe", "Held-out linear probes from each model's tokens to the true actions");
  sub->add_option("--lam", o->lams, "`train lam` output folders")
      ->required()
      ->check(CLI::ExistingDirectory);
  sub->add_option("--data", o->data, "HDF5 datasets with actions")
      ->required()
      ->check(CLI::ExistingFile);
  sub->add_option("--stride", o->stride, "frames between pairs")
      ->capture_default_str()
      ->check(CLI::Range(1, 10000));
  sub->add_option("--threads", o->threads, "compute threads")
      ->capture_default_str()
      ->check(CLI::Range(1, 256));
  sub->add_option("--folds", o->folds,
                  "cross-validate: average the held-out scores of this many folds (1-5)")
      ->capture_default_str()
      ->check(CLI::Range(1, 100));
  sub->add_flag("--dims", o->dims,
                "also a table of each action dimension's R^2 and share of the variance");
  sub->add_flag("--pairs", o->pairs,
                "token probes also read the joint code of every two tokens (not only their sum)");
  sub->add_flag("--policy", o->policy,
                "also the policy path: each token set predicted from o_t and the instruction by a "
                "linear policy, then decoded to actions (a stand-in for the paper's Table III)");
  sub->add_flag("--history", o->history,
                "with --policy: a second policy path whose policy also reads each set's own "
                "tokens of the pair before, (o_t-k, o_t), as UniVLA's prompt carries");
  SetAction(sub, [o] { return Run(*o); });
}

}  // namespace anyact::tools
