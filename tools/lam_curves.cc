// anyact lam curves: the training curves of several `train lam` folders on one set of axes, and
// a table of where each ended. A stage 2 is drawn after the steps of the stage 1 it started
// from (train_config.yaml's init), so runs compare at equal total training.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "core/error.h"
#include "learning/lam/lam_folder.h"
#include "tools/line_plot.h"
#include "tools/verbs.h"

namespace anyact::tools {
namespace {

namespace fs = std::filesystem;

struct CurvesOptions {
  std::vector<std::string> lams;
  std::string out = "lam_curves.png";
  double tail = 0.1;  // the share of the last log windows the table averages
};

struct Run {
  std::string name;
  bool stage2 = false;
  double offset = 0;  // steps of the stage 1 it continues
  std::vector<double> step, recon, perplexity;
};

std::vector<std::vector<double>> Columns(const std::string& dir,
                                         const std::vector<std::string>& names) {
  return ReadCsvColumns((fs::path(dir) / "losses.csv").string(), names);
}

Run ReadRun(const std::string& dir) {
  const auto c = Columns(dir, {"step", "recon", "perplexity_ti", "perplexity_tc", "codes_used_tc"});
  Run r;
  r.name = fs::path(dir).lexically_normal().filename().string();
  if (r.name.empty()) r.name = fs::path(dir).lexically_normal().parent_path().filename().string();
  r.stage2 = std::any_of(c[4].begin(), c[4].end(), [](double v) { return v > 0; });
  const std::string init = learning::lam::ReadInitFolder(dir);
  if (!init.empty() && fs::exists(fs::path(init) / "losses.csv")) {
    const auto steps = Columns(init, {"step"})[0];
    if (!steps.empty()) r.offset = steps.back();
  } else if (!init.empty()) {
    std::fprintf(stderr, "lam curves: %s started from %s, which has no losses.csv; drawn from 0\n",
                 dir.c_str(), init.c_str());
  }
  for (size_t i = 0; i < c[0].size(); ++i) {
    r.step.push_back(r.offset + c[0][i]);
    r.recon.push_back(c[1][i]);
    r.perplexity.push_back(r.stage2 ? c[3][i] : c[2][i]);
  }
  return r;
}

// The mean of the finite values in the last `share` of v (at least one value).
double TailMean(const std::vector<double>& v, double share) {
  const size_t n = std::max<size_t>(1, static_cast<size_t>(std::ceil(share * v.size())));
  double sum = 0;
  int count = 0;
  for (size_t i = v.size() - std::min(n, v.size()); i < v.size(); ++i)
    if (std::isfinite(v[i])) sum += v[i], ++count;
  return count ? sum / count : NAN;
}

int RunCurves(const CurvesOptions& o) {
  if (!(o.tail > 0 && o.tail <= 1))
    throw core::ConfigError("lam curves", "--tail", std::to_string(o.tail), "must be in (0, 1]");
  Panel mse{"feature MSE per training batch (log scale), against total steps", true, {}};
  Panel ppl{"perplexity of the folder's own codebook (TC for a stage 2)", false, {}};
  std::printf(
      "| folder | stage | steps (total) | feature MSE, last %.0f%% of windows | lowest window |\n"
      "|---|---|---|---|---|\n",
      100 * o.tail);
  for (const std::string& dir : o.lams) {
    const Run r = ReadRun(dir);
    if (r.step.empty()) throw core::RuntimeError(dir + "/losses.csv: no rows");
    mse.series.push_back({r.name, r.step, r.recon});
    ppl.series.push_back({r.name, r.step, r.perplexity});
    double lowest = INFINITY;
    for (double v : r.recon)
      if (std::isfinite(v)) lowest = std::min(lowest, v);
    const std::string after =
        r.offset > 0 ? " (after " + std::to_string(std::lround(r.offset)) + ")" : "";
    std::printf("| %s | %d | %.0f%s | %.4f | %.4f |\n", dir.c_str(), r.stage2 ? 2 : 1,
                r.step.back(), after.c_str(), TailMean(r.recon, o.tail), lowest);
  }
  WritePlot(o.out, {mse, ppl});
  std::printf("\nwrote %s\n", o.out.c_str());
  return 0;
}

}  // namespace

void RegisterLamCurves(CLI::App* lam) {
  auto o = std::make_shared<CurvesOptions>();
  auto* sub = lam->add_subcommand("curves", "Training curves of several folders on one plot");
  sub->add_option("--lam", o->lams, "`train lam` output folders")
      ->required()
      ->check(CLI::ExistingDirectory);
  sub->add_option("--out", o->out, "PNG to write")->capture_default_str();
  sub->add_option("--tail", o->tail, "share of the last log windows the table averages")
      ->capture_default_str()
      ->check(CLI::Range(1e-6, 1.0));
  SetAction(sub, [o] { return RunCurves(*o); });
}

}  // namespace anyact::tools
