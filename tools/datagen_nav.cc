// anyact datagen nav-episodes: the R2R-style splits (train, val_seen, val_unseen) as VLN-CE
// episode files, with progress and a statistics table.

#include <algorithm>
#include <cstdio>
#include <map>
#include <memory>
#include <set>

#include "core/error.h"
#include "core/progress.h"
#include "sim_clients/planar_nav/episode_io.h"
#include "sim_clients/planar_nav/instructions.h"
#include "tools/datagen_robot.h"
#include "tools/output_paths.h"
#include "tools/verbs.h"

namespace anyact::tools {
namespace {

namespace nav = anyact::sim::nav;

struct NavEpisodeOptions {
  std::string out = "data/r2r";
  double scale = 1.0;
};

void PrintStats(const std::vector<nav::Split>& splits) {
  std::printf(
      "\n| split | episodes | paths | expert failed | houses | path m mean (min-max) | "
      "expert steps mean | forward share | words mean / median | vocabulary |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|\n");
  for (const nav::Split& s : splits) {
    std::set<uint64_t> houses;
    std::vector<size_t> words;
    std::set<std::string> vocab;
    double len = 0, lo = 1e9, hi = 0, steps = 0, forward = 0;
    for (const nav::Episode& e : s.episodes) {
      houses.insert(e.house_seed);
      len += e.geodesic_distance;
      lo = std::min(lo, e.geodesic_distance);
      hi = std::max(hi, e.geodesic_distance);
      const nav::GroundTruth& gt = s.ground_truth.at(e.episode_id);
      steps += gt.actions.size();
      forward += gt.forward_steps;
      const auto w = nav::Words(e.instruction);
      words.push_back(w.size());
      vocab.insert(w.begin(), w.end());
    }
    const double n = static_cast<double>(std::max<size_t>(s.episodes.size(), 1));
    std::sort(words.begin(), words.end());
    double mean_words = 0;
    for (size_t w : words) mean_words += w;
    std::printf(
        "| %s | %zu | %d | %d | %zu | %.2f (%.1f-%.1f) | %.1f | %.2f | %.1f / %zu | %zu |\n",
        s.name.c_str(), s.episodes.size(), s.paths, s.rejected_paths, houses.size(), len / n, lo,
        hi, steps / n, forward / std::max(steps, 1.0), mean_words / n,
        words.empty() ? 0 : words[words.size() / 2], vocab.size());
  }
}

int Run(const NavEpisodeOptions& o) {
  if (!(o.scale > 0 && o.scale <= 1.0)) {
    throw core::ConfigError("datagen nav-episodes", "--scale", std::to_string(o.scale),
                            "must be in (0, 1]");
  }
  CheckOutputFolder("datagen nav-episodes", "--out", o.out);
  std::vector<nav::Split> splits;
  for (const nav::SplitSpec& spec : nav::DefaultSplits(o.scale)) {
    core::Progress progress(spec.name + " paths", (spec.episodes + 2) / 3);
    splits.push_back(nav::GenerateSplit(spec, [&](int done, int) { progress.Update(done); }));
  }
  // One vocabulary, from the training instructions, as VLN-CE's.
  const nav::Vocabulary vocab = nav::Vocabulary::Build(splits[0].episodes);
  for (const nav::Split& s : splits) nav::WriteSplit(s, vocab, o.out);
  PrintStats(splits);
  std::printf("\nwrote %s/{train,val_seen,val_unseen}; vocabulary of %zu entries\n", o.out.c_str(),
              vocab.words().size());
  return 0;
}

}  // namespace

void RegisterDatagen(CLI::App& app) {
  auto* datagen = app.add_subcommand("datagen", "Generate episodes and datasets");
  datagen->require_subcommand(1);
  auto* sub = datagen->add_subcommand(
      "nav-episodes",
      "R2R-style navigation episodes (VLN-CE layout) for train, val_seen, val_unseen");
  auto o = std::make_shared<NavEpisodeOptions>();
  sub->add_option("--out", o->out, "output folder")->capture_default_str();
  sub->add_option("--scale", o->scale, "share of R2R's split sizes (10,819 / 778 / 1,839)")
      ->capture_default_str()
      ->check(CLI::Range(1e-6, 1.0));
  SetAction(sub, [o] { return Run(*o); });
  RegisterDatagenNav(datagen);
  RegisterDatagenArm(datagen);
  RegisterDatagenRobot(datagen);
}

}  // namespace anyact::tools
