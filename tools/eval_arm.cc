// anyact eval arm-expert: the scripted expert's success under LIBERO's protocol (10 settle
// steps, the suite's step limit), per embodiment and suite over the fixed initial states, as a
// table. Workers share the jobs; each job is a fresh episode, so the split changes nothing.

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>

#include "core/error.h"
#include "sim_clients/mujoco_arm/expert_episode.h"
#include "sim_clients/mujoco_arm/suites.h"
#include "tools/arm_jobs.h"
#include "tools/output_paths.h"
#include "tools/verbs.h"

namespace anyact::tools {
namespace {

namespace arm = anyact::sim::arm;

struct EvalArmOptions {
  ArmJobOptions jobs;
  bool per_task = false;
};

struct Tally {
  int episodes = 0, successes = 0;
  long steps = 0;
};

// Runs jobs and prints one line per episode: job <embodiment> <suite> <task> <init> <ok> <steps>.
void RunJobs(const std::vector<ArmJob>& jobs, const ArmJobOptions& o) {
  std::unique_ptr<arm::ArmScene> scene;  // rebuilt when the embodiment or task changes
  for (const ArmJob& j : jobs) {
    SceneForJob(j, &scene);
    const arm::EpisodeResult r =
        arm::RunExpertEpisode(scene.get(), j.init, ExpertParamsFor(j, o), PerturbationFor(j, o));
    std::printf("job %s %s %d %d %d %d\n", j.embodiment.c_str(), j.suite.c_str(), j.task, j.init,
                r.success ? 1 : 0, r.steps);
    std::fflush(stdout);
  }
}

int Run(const EvalArmOptions& o) {
  const std::vector<ArmJob> all = ListArmJobs(o.jobs);
  if (!o.jobs.shard.empty()) {
    RunJobs(ShardJobs(all, o.jobs.shard), o.jobs);
    return 0;
  }
  std::error_code ec;
  const std::filesystem::path tmp = std::filesystem::temp_directory_path(ec);
  if (ec) {
    const char* env = std::getenv("TMPDIR");
    throw core::ConfigError("eval arm-expert", "TMPDIR", env ? env : "",
                            "the workers' results go there: " + ec.message());
  }
  CheckOutputFolder("eval arm-expert", "TMPDIR", tmp.string());
  const std::string prefix = (tmp / ("anyact-eval-arm-" + std::to_string(getpid()))).string();
  if (const int code =
          RunShards(o.jobs.workers, prefix, "eval arm-expert", static_cast<int64_t>(all.size()));
      code != 0) {
    for (int k = 0; k < o.jobs.workers; ++k)
      std::filesystem::remove(prefix + "." + std::to_string(k));
    return code == 2 ? 2 : 1;
  }
  std::map<std::string, std::map<std::string, Tally>> table;  // embodiment -> suite
  std::map<std::string, Tally> tasks;                         // "emb suite task"
  for (int k = 0; k < o.jobs.workers; ++k) {
    const std::string path = prefix + "." + std::to_string(k);
    std::ifstream in(path);
    std::string line;
    while (std::getline(in, line)) {
      std::istringstream f(line);
      std::string tag, e, s;
      int task, init, ok, steps;
      if (!(f >> tag >> e >> s >> task >> init >> ok >> steps) || tag != "job") continue;
      for (Tally* t : {&table[e][s], &tasks[e + " " + s + " " + std::to_string(task)]}) {
        ++t->episodes;
        t->successes += ok;
        t->steps += steps;
      }
    }
    std::filesystem::remove(path);
  }
  std::printf("\nscripted expert success, %d initial states per task (LIBERO protocol)\n",
              o.jobs.inits);
  std::printf("%-10s", "embodiment");
  for (const std::string& s : arm::SuiteNames()) std::printf(" %16s", s.c_str());
  std::printf("\n");
  for (const auto& [e, suites] : table) {
    std::printf("%-10s", e.c_str());
    for (const std::string& s : arm::SuiteNames()) {
      const auto it = suites.find(s);
      if (it == suites.end()) {
        std::printf(" %16s", "-");
        continue;
      }
      const Tally& t = it->second;
      std::printf("   %5.1f%% (%4d)", 100.0 * t.successes / t.episodes, t.episodes);
    }
    std::printf("\n");
  }
  if (o.per_task) {
    std::printf("\n%-26s %8s %10s\n", "embodiment suite task", "success", "mean steps");
    for (const auto& [key, t] : tasks) {
      std::printf("%-26s %7.1f%% %10.1f\n", key.c_str(), 100.0 * t.successes / t.episodes,
                  static_cast<double>(t.steps) / t.episodes);
    }
  }
  return 0;
}

}  // namespace

void RegisterEvalArm(CLI::App* eval) {
  auto* sub = eval->add_subcommand("arm-expert", "Success of the scripted arm expert, as a table");
  auto o = std::make_shared<EvalArmOptions>();
  AddArmJobOptions(sub, &o->jobs);
  sub->add_flag("--per-task", o->per_task, "also a row per task");
  SetAction(sub, [o] { return Run(*o); });
}

}  // namespace anyact::tools
