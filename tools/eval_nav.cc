// anyact eval nav: scores agents on R2R-style episodes with the VLN-CE metrics, in VLN-CE's
// protocol and in UniVLA's (episodes also end at oracle success), as one table.

#include <cstdio>
#include <filesystem>
#include <memory>

#include "core/error.h"
#include "core/progress.h"
#include "sim_clients/planar_nav/episode_io.h"
#include "sim_clients/planar_nav/evaluate.h"
#include "tools/nav_options.h"
#include "tools/output_paths.h"
#include "tools/verbs.h"

namespace anyact::tools {
namespace {

namespace nav = anyact::sim::nav;

struct EvalNavOptions {
  std::string episodes = "data/r2r";
  std::string split = "val_unseen";
  std::vector<std::string> agents = {"expert", "random", "forward"};
  int limit = 0;
  uint64_t seed = 1;
  std::string trajectories;  // --trajectories FILE.json
  bool force = false;
};

int Run(const EvalNavOptions& o) {
  if (!o.trajectories.empty() && std::filesystem::exists(o.trajectories) && !o.force)
    throw core::ConfigError("eval nav", "--trajectories", o.trajectories,
                            "exists: give another file, or --force to replace it");
  if (!o.trajectories.empty()) CheckOutputFile("eval nav", "--trajectories", o.trajectories);
  const nav::Split split = nav::ReadSplit(o.episodes, o.split);
  std::vector<nav::TrajectoryRecord> records;
  const size_t n =
      o.limit > 0 ? std::min<size_t>(o.limit, split.episodes.size()) : split.episodes.size();
  std::printf("| agent | protocol | episodes | NE | SR | OSR | TL | SPL | nDTW | SDTW |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|\n");
  std::vector<nav::ActionMix> mixes;
  for (const std::string& name : o.agents) {
    for (bool oracle_stop : {false, true}) {
      nav::Agent agent;
      if (name == "random")
        agent = nav::RandomAgent(o.seed);
      else if (name == "forward")
        agent = nav::ForwardOnlyAgent();
      else if (name != "expert" && name != "last-named") {
        throw core::ConfigError("eval nav", "--agents", name,
                                "expected expert, random, forward or last-named");
      }
      nav::EvalParams params;
      params.stop_at_oracle_success = oracle_stop;
      nav::Evaluator evaluator(params);
      nav::MetricsSummary summary;
      {
        core::Progress progress(name + (oracle_stop ? " (oracle stop)" : ""), n);
        for (size_t i = 0; i < n; ++i) {
          const nav::Episode& e = split.episodes[i];
          nav::TrajectoryRecord r{.agent = name,
                                  .protocol = oracle_stop ? "univla_oracle_stop" : "vln_ce",
                                  .episode = &e};
          const nav::GroundTruth& gt = split.ground_truth.at(e.episode_id);
          r.metrics =
              name == "last-named"
                  ? evaluator.RunLastNamedObject(e, gt, &r.trajectory)
                  : evaluator.Run(e, gt, name == "expert" ? nullptr : &agent, &r.trajectory);
          summary.Add(r.metrics);
          if (!o.trajectories.empty()) records.push_back(std::move(r));
          progress.Update(static_cast<int64_t>(i + 1));
        }
      }
      const nav::MetricsMeans m = summary.Means();
      std::printf("| %s | %s | %zu | %.2f | %.3f | %.3f | %.2f | %.3f | %.3f | %.3f |\n",
                  name.c_str(), oracle_stop ? "UniVLA (ends at oracle success)" : "VLN-CE", m.count,
                  m.navigation_error, m.success, m.oracle_success, m.trajectory_length, m.spl,
                  m.ndtw, m.sdtw);
      if (name == "expert" && !oracle_stop) mixes.push_back(evaluator.expert_mix());
      std::fflush(stdout);
    }
  }
  if (!o.trajectories.empty()) {
    nav::WriteTrajectories(o.trajectories, o.split, records);
    std::printf("\nwrote %zu trajectories to %s\n", records.size(), o.trajectories.c_str());
  }
  for (const nav::ActionMix& x : mixes) {
    const double acts = std::max<long>(1, x.actions()), e = std::max(1, x.episodes);
    std::printf(
        "\nexpert actions (VLN-CE protocol): forward %.1f%%, left %.1f%%, right %.1f%%, stop "
        "%.1f%%; episodes with a turn-forward-opposite-turn zigzag %.1f%%, with a blocked or "
        "deflected forward step %.1f%% (%ld steps)\n",
        100 * x.forward / acts, 100 * x.left / acts, 100 * x.right / acts, 100 * x.stop / acts,
        100 * x.zigzag_episodes / e, 100 * x.blocked_episodes / e, x.blocked);
  }
  return 0;
}

}  // namespace

void RegisterEval(CLI::App& app) {
  auto* eval = app.add_subcommand("eval", "Evaluate agents and report tables");
  eval->require_subcommand(1);
  auto* sub = eval->add_subcommand("nav", "VLN-CE metrics of agents on navigation episodes");
  auto o = std::make_shared<EvalNavOptions>();
  AddEpisodeOptions(sub, &o->episodes, &o->split);
  sub->add_option("--agents", o->agents,
                  "expert, random, forward, last-named (the expert's path to the furniture the "
                  "instruction names last: what an instruction asks beyond finding one object)")
      ->capture_default_str();
  // --trials, the count every eval verb takes; --limit is its older name.
  sub->add_option("--trials,--limit", o->limit, "only the first N episodes (0: all)")
      ->check(CLI::Range(0, 100000000));
  sub->add_option("--seed", o->seed, "seed of the random agent")->capture_default_str();
  sub->add_option("--trajectories", o->trajectories,
                  "write every scored episode's positions, geodesic distance to the goal per step "
                  "and stop flag as JSON, so outside tools can recompute the metrics");
  sub->add_flag("--force", o->force, "replace an existing --trajectories file");
  SetAction(sub, [o] { return Run(*o); });
  RegisterEvalArm(eval);
  RegisterEvalOffline(eval);
  RegisterEvalOpenLoop(eval);
  RegisterEvalLive(eval);
}

}  // namespace anyact::tools
