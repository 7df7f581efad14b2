#include "tools/arm_jobs.h"

#include <signal.h>

#include <cstdio>
#include <fstream>
#include <memory>
#include <thread>

#include "core/error.h"
#include "core/progress.h"
#include "core/random.h"
#include "core/subprocess.h"
#include "sim_clients/mujoco_arm/arm_design.h"
#include "sim_clients/mujoco_arm/suites.h"
#include "tools/verbs.h"

namespace anyact::tools {

namespace arm = anyact::sim::arm;

void AddArmJobOptions(CLI::App* sub, ArmJobOptions* o) {
  sub->add_option("--embodiment", o->embodiments, "arm7, arm6, arm5, hand, or all")
      ->capture_default_str();
  sub->add_option("--suite", o->suites, "spatial, object, goal, long, or all")
      ->capture_default_str();
  sub->add_option("--task", o->tasks, "tasks in the suite (default: all ten)")
      ->check(CLI::Range(0, 9));
  if (o->demos) {
    sub->add_option("--demos", o->inits,
                    "demos per task, from initial states disjoint from the evaluation's")
        ->capture_default_str();
  } else {
    // --trials, as eval offline, eval live and client name the evaluation states per task.
    sub->add_option("--trials,--inits", o->inits, "evaluation initial states 0..N-1 of each task")
        ->capture_default_str();
  }
  sub->add_option("--workers", o->workers, "worker processes")
      ->capture_default_str()
      ->check(CLI::Range(1, 64));
  sub->add_option("--shard", o->shard, "k/n: run every n-th job from k (set for workers)")
      ->group("");  // internal: the workers' own option, kept out of --help
  sub->add_option("--variation", o->variation,
                  "demonstrator variation of the expert, 0 (exact plans) to 1")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1.0));
  sub->add_option("--seed", o->seed, "seed of the variation and the perturbations")
      ->capture_default_str();
  sub->add_option("--perturb", o->perturb,
                  "share of the expert's steps pushed off course (recovery excursions), 0 to 0.5")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 0.5));
  sub->add_option("--perturb-size", o->perturb_size,
                  "an excursion's offset of the motion commands (norm, in command units)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1.0));
}

arm::PerturbationParams PerturbationFor(const ArmJob& job, const ArmJobOptions& o) {
  arm::PerturbationParams p;
  p.share = o.perturb;
  p.magnitude = o.perturb_size;
  p.seed = ExpertParamsFor(job, o).seed ^ 0xa5a5a5a5deadbeefull;
  return p;
}

arm::ExpertParams ExpertParamsFor(const ArmJob& job, const ArmJobOptions& o) {
  arm::ExpertParams p;
  p.variation = o.variation;
  uint64_t h = core::Fnv(&o.seed, sizeof o.seed);
  h = core::Fnv(job.embodiment, h);
  h = core::Fnv(job.suite, h);
  h = core::Fnv(&job.task, sizeof job.task, h);
  p.seed = core::Fnv(&job.init, sizeof job.init, h);
  return p;
}

std::vector<ArmJob> ListArmJobs(const ArmJobOptions& o) {
  std::vector<std::string> embodiments = o.embodiments, suites = o.suites;
  if (embodiments == std::vector<std::string>{"all"}) {
    embodiments.clear();
    for (const arm::ArmDesign& d : arm::ArmDesigns()) embodiments.push_back(d.name);
  }
  if (suites == std::vector<std::string>{"all"}) suites = arm::SuiteNames();
  const int most = o.demos ? arm::kDemoStatesPerTask : arm::kInitialStatesPerTask;
  if (o.inits < 1 || o.inits > most) {
    throw core::ConfigError("arm jobs", o.demos ? "--demos" : "--trials/--inits",
                            std::to_string(o.inits),
                            o.demos ? "must be in 1.." + std::to_string(most)
                                    : "must be in 1..50 (the fixed evaluation states of a task)");
  }
  if (o.workers < 1 || o.workers > 64) {
    throw core::ConfigError("arm jobs", "--workers", std::to_string(o.workers), "must be in 1..64");
  }
  std::vector<ArmJob> jobs;
  for (const std::string& e : embodiments) {
    arm::ArmDesignByName(e);  // throws for an unknown name
    for (const std::string& s : suites) {
      std::vector<int> tasks = o.tasks;
      if (tasks.empty()) {
        for (size_t t = 0; t < arm::Suite(s).size(); ++t) tasks.push_back(static_cast<int>(t));
      }
      for (int t : tasks) {
        arm::Task(s, t);  // throws for a task out of range
        const int first = o.demos ? arm::kDemoStateBase : 0;
        for (int i = 0; i < o.inits; ++i) jobs.push_back({e, s, t, first + i});
      }
    }
  }
  return jobs;
}

std::vector<ArmJob> ShardJobs(const std::vector<ArmJob>& jobs, const std::string& shard) {
  if (shard.empty()) return jobs;
  int k = -1, n = 0;
  if (std::sscanf(shard.c_str(), "%d/%d", &k, &n) != 2 || n < 1 || k < 0 || k >= n) {
    throw core::ConfigError("arm jobs", "--shard", shard, "must be k/n with 0 <= k < n");
  }
  std::vector<ArmJob> mine;
  for (size_t i = k; i < jobs.size(); i += n) mine.push_back(jobs[i]);
  return mine;
}

namespace {

int64_t CountJobLines(const std::string& path) {
  std::ifstream in(path);
  int64_t n = 0;
  for (std::string line; std::getline(in, line);) n += line.rfind("job ", 0) == 0 ? 1 : 0;
  return n;
}

}  // namespace

int RunShards(int workers, const std::string& out_prefix, const std::string& label, int64_t jobs) {
  std::vector<std::string> args = CommandLine();
  args[0] = core::SelfExecutable();
  std::vector<core::Subprocess> children;
  for (int k = 0; k < workers; ++k) {
    std::vector<std::string> a = args;
    a.push_back("--shard");
    a.push_back(std::to_string(k) + "/" + std::to_string(workers));
    children.push_back(core::Subprocess::Start(a, out_prefix + "." + std::to_string(k)));
  }
  auto bar = std::make_unique<core::Progress>(label, jobs);
  int failed = -1, code = 0;
  for (bool running = true; running;) {
    running = false;
    int64_t done = 0;
    for (int k = 0; k < workers; ++k) {
      if (children[k].Running()) {
        running = true;
      } else if (const int c = children[k].Wait(std::chrono::seconds(0)); c != 0 && failed < 0) {
        failed = k;
        code = c;
        for (auto& other : children) other.Signal(SIGTERM);  // the run has failed: stop the rest
      }
      done += CountJobLines(out_prefix + "." + std::to_string(k));
    }
    bar->Update(done);
    if (running) std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
  bar.reset();  // ends the bar's line before anything else is said
  if (failed >= 0) {
    const std::string how =
        code > 128 ? "was killed by signal " + std::to_string(code - 128)
                   : "ended with exit code " + std::to_string(code) + " (its error is above)";
    std::fprintf(stderr, "%s: worker %d of %d %s; the others were stopped\n", label.c_str(), failed,
                 workers, how.c_str());
  }
  return code;
}

bool SceneForJob(const ArmJob& job, std::unique_ptr<arm::ArmScene>* scene) {
  const auto& s = *scene;
  if (s && s->robot().design().name == job.embodiment && s->task().suite == job.suite &&
      s->task().id == job.task) {
    return false;
  }
  *scene = std::make_unique<arm::ArmScene>(arm::ArmDesignByName(job.embodiment),
                                           arm::Task(job.suite, job.task));
  return true;
}

}  // namespace anyact::tools
