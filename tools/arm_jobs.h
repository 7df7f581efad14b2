#pragma once
// The arm verbs' work lists: (embodiment, suite, task, initial state) jobs, split across worker
// processes (`--shard k/n` re-runs the same verb on every n-th job), so both cores are used.

#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "sim_clients/mujoco_arm/arm_scene.h"
#include "sim_clients/mujoco_arm/perturbation.h"
#include "sim_clients/mujoco_arm/scripted_expert.h"

namespace anyact::tools {

struct ArmJob {
  std::string embodiment, suite;
  int task = 0, init = 0;
};

struct ArmJobOptions {
  std::vector<std::string> embodiments{"arm7"};  // or "all"
  std::vector<std::string> suites{"spatial"};    // or "all"
  std::vector<int> tasks;                        // empty: all ten
  int inits = 50;      // initial states of each task: 0..inits-1, or the demo states' first inits
  bool demos = false;  // jobs start from the demo states (kDemoStateBase..), never an eval state
  int workers = 2;
  std::string shard;     // "k/n": this process does jobs k, k+n, ... (set by the parent)
  double variation = 0;  // of the expert's demos (ExpertParams::variation)
  uint64_t seed = 0;     // of that variation, mixed with each job's key
  double perturb = 0;    // share of the expert's executed steps in a recovery excursion
  double perturb_size = sim::arm::PerturbationParams{}.magnitude;
};

// `--inits` (evaluation states) or, with o->demos, `--demos` (demo states) is the per-task count.
void AddArmJobOptions(CLI::App* sub, ArmJobOptions* o);
// All jobs, in a fixed order (embodiment, suite, task, init). Throws ConfigError for bad names.
std::vector<ArmJob> ListArmJobs(const ArmJobOptions& o);
// The jobs of this process's shard (all of them when there is no shard).
std::vector<ArmJob> ShardJobs(const std::vector<ArmJob>& jobs, const std::string& shard);

// The expert of a job: its variation draws seeded from the job's key and the options' seed, so
// a worker split or a resumed run gives the same demos.
sim::arm::ExpertParams ExpertParamsFor(const ArmJob& job, const ArmJobOptions& o);
// The recovery excursions of a job, drawn apart from the expert's variation.
sim::arm::PerturbationParams PerturbationFor(const ArmJob& job, const ArmJobOptions& o);

// Re-runs this program's command line once per worker with `--shard k/n` appended, each
// worker's stdout to out_prefix + ".k", their stderr on this terminal. One progress bar, `label`,
// counts the `jobs` jobs over every worker: the lines a worker prints beginning with "job ".
// Returns 0 when every worker succeeded; otherwise the first failing worker's exit code, after
// stopping the others and saying which worker ended how.
int RunShards(int workers, const std::string& out_prefix, const std::string& label, int64_t jobs);

// Makes *scene the job's embodiment and task, rebuilding it only when they change (jobs come
// sorted, so a worker builds each task's model once). Returns true when it was rebuilt.
bool SceneForJob(const ArmJob& job, std::unique_ptr<sim::arm::ArmScene>* scene);

}  // namespace anyact::tools
