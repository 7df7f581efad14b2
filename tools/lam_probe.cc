// anyact lam probe: do a model's tokens carry the actions? Labels every frame pair of the
// datasets with the model and fits the held-out linear probe per embodiment (the table `train
// lam` ends with), beside the backbone's feature change as the reference. Compare folders
// (task-centric, task-irrelevant, Genie-style, pixel targets) on the same data.

#include <algorithm>
#include <cstdio>
#include <memory>

#include "core/error.h"
#include "learning/lam/lam_folder.h"
#include "tools/verbs.h"

namespace anyact::tools {
namespace {

using namespace anyact::learning::lam;

struct LamProbeOptions {
  std::vector<std::string> lams, data;
  int stride = 1, threads = 2;
};

int Run(const LamProbeOptions& o) {
  if (o.stride < 1)
    throw core::ConfigError("lam probe", "--stride", std::to_string(o.stride), "must be >= 1");
  std::vector<std::pair<std::string, ProbeRow>> summary;
  for (size_t i = 0; i < o.lams.size(); ++i) {
    const std::string& dir = o.lams[i];
    LamFolder lam = LoadLamFolder(dir);
    const LabelledPairs labelled = LabelDatasets(lam, o.data, o.stride, false, o.threads);
    std::printf("\n## %s (%s codebook%s): prediction MSE %.5f, copying o_t %.5f\n", dir.c_str(),
                lam.codebook().c_str(),
                lam.model->options().target_dim > 0 ? ", pixel targets" : "", labelled.labels.recon,
                labelled.labels.copy);
    std::printf("%s", ErrorTable(labelled.labels).c_str());
    // The references depend on the pairs only: once, with the first model (same frame window).
    const std::vector<ProbeRow> rows =
        ProbeRows(labelled.data, labelled.labels, lam.model->options(), i == 0);
    std::printf("%s", ProbeTable(rows).c_str());
    for (const ProbeRow& row : rows)
      summary.emplace_back(row.tokens.ends_with("(reference)") ? "-" : dir, row);
  }
  // References last, below every model's tokens.
  std::stable_partition(summary.begin(), summary.end(),
                        [](const auto& mr) { return mr.first != "-"; });
  std::printf("\n## All models, held-out score per embodiment\n%s", ProbeSummary(summary).c_str());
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
  sub->add_option("--stride", o->stride, "frames between pairs")->capture_default_str();
  sub->add_option("--threads", o->threads, "compute threads")->capture_default_str();
  SetAction(sub, [o] { return Run(*o); });
}

}  // namespace anyact::tools
