// anyact datagen arm: expert demonstrations of the arm suites as the shared HDF5 dataset, the way
// OpenVLA regenerates LIBERO: run the expert, drop no-op actions, replay the rest from the same
// initial state with the camera on, and keep the demo only if the replay succeeds. Workers write
// part files next to the output; a rerun skips the jobs already done (kept or failed), then the
// parts are merged into the output in job order.

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <set>
#include <tuple>

#include "core/error.h"
#include "learning/datasets/hdf5_dataset.h"
#include "sim_clients/mujoco_arm/expert_episode.h"
#include "sim_clients/mujoco_arm/suites.h"
#include "tools/arm_jobs.h"
#include "tools/arm_options.h"
#include "tools/dataset_settings.h"
#include "tools/output_paths.h"
#include "tools/verbs.h"
#include "transport/messages.h"

namespace anyact::tools {
namespace {

namespace arm = anyact::sim::arm;
namespace fs = std::filesystem;

struct DatagenArmOptions {
  ArmJobOptions jobs;
  std::string out;
  int size = 128;
  bool shadows = false;
  bool wrist = false;  // also the hand's camera, as obs/wristview_rgb
  FrameMotionOptions motion;
};

using Key = std::tuple<std::string, std::string, int, int>;  // embodiment, suite, task, init

Key KeyOf(const ArmJob& j) { return {j.embodiment, j.suite, j.task, j.init}; }
Key KeyOf(const learning::Demo& d) {
  return {d.embodiment, d.attributes.at("suite"), std::stoi(d.attributes.at("task_id")),
          std::stoi(d.attributes.at("init_index"))};
}

std::string PartPath(const std::string& out, int k) { return out + ".part-" + std::to_string(k); }

std::string Join(const std::vector<std::string>& v) {
  std::string s;
  for (const std::string& x : v) s += (s.empty() ? "" : ",") + x;
  return s;
}

// What makes two demos of one file comparable; recorded in the file, checked on every resume.
Settings SettingsOf(const DatagenArmOptions& o) {
  std::vector<std::string> tasks;
  for (int t : o.jobs.tasks) tasks.push_back(std::to_string(t));
  return {{"generator", "anyact datagen arm"},
          {"embodiment", Join(o.jobs.embodiments)},
          {"suite", Join(o.jobs.suites)},
          {"task", tasks.empty() ? "all" : Join(tasks)},
          {"demo-states", "from " + std::to_string(arm::kDemoStateBase)},
          {"size", std::to_string(o.size)},
          {"shadows", o.shadows ? "true" : "false"},
          {"wrist", o.wrist ? "true" : "false"},
          {"variation", std::to_string(o.jobs.variation)},
          {"perturb", std::to_string(o.jobs.perturb)},
          {"perturb-size", std::to_string(o.jobs.perturb_size)},
          {"seed", std::to_string(o.jobs.seed)},
          {"camera-motion", std::to_string(o.motion.camera_motion)},
          {"distractors", std::to_string(o.motion.distractors)},
          {"distractor-size", std::to_string(o.motion.distractor_size)},
          {"distractor-motion", o.motion.distractor_motion}};
}

// Jobs already held by a dataset file (kept demos), and jobs listed in its .failed sidecar.
void ReadDone(const std::string& path, std::set<Key>* done) {
  if (fs::exists(path)) {
    const auto reader = learning::DatasetReader::Open(path);
    for (int i = 0; i < reader.size(); ++i) done->insert(KeyOf(reader.Read(i)));
  }
  std::ifstream failed(path + ".failed");
  std::string e, s;
  int t, i;
  while (failed >> e >> s >> t >> i) done->insert({e, s, t, i});
}

// A worker: its shard of the jobs not done yet, appended to its part file.
int RunWorker(const DatagenArmOptions& o, int k) {
  const std::string part = PartPath(o.out, k);
  std::set<Key> done;
  ReadDone(o.out, &done);
  ReadDone(part, &done);
  std::vector<ArmJob> todo;
  for (const ArmJob& j : ShardJobs(ListArmJobs(o.jobs), o.jobs.shard)) {
    if (!done.count(KeyOf(j))) todo.push_back(j);
  }
  if (todo.empty()) return 0;
  auto writer = fs::exists(part) ? learning::DatasetWriter::Append(part)
                                 : learning::DatasetWriter::Create(part, SettingsOf(o));
  std::ofstream failed(part + ".failed", std::ios::app);
  std::unique_ptr<arm::ArmScene> scene;
  std::unique_ptr<arm::OffscreenRenderer> renderer;
  for (const ArmJob& j : todo) {
    if (SceneForJob(j, &scene)) {
      renderer.reset();  // one GL context at a time
      renderer = std::make_unique<arm::OffscreenRenderer>(
          scene->robot().model(), arm::RenderParams{o.size, o.size, o.shadows});
    }
    const arm::ExpertParams expert = ExpertParamsFor(j, o.jobs);
    arm::EpisodeResult r =
        arm::RunExpertEpisode(scene.get(), j.init, expert, PerturbationFor(j, o.jobs));
    learning::Demo demo;
    if (r.success) {
      // The camera's path has its own draws, apart from the expert's.
      const arm::CameraMotion camera(o.motion.camera_motion, expert.seed ^ 0x5bd1e995u);
      const arm::Distractors distractors = MakeDistractors(o.motion, expert.seed ^ 0x27d4eb2fu);
      const size_t expert_steps = r.actions.size();
      arm::DropNoOps(&r.actions, &r.labels);
      demo = arm::ReplayAndRecord(scene.get(), j.init, r.actions, renderer.get(), camera,
                                  distractors, r.labels, o.wrist);
      demo.attributes["expert_steps"] = std::to_string(expert_steps);
    }
    if (r.success && demo.success) {
      demo.embodiment_id = msg::EmbodimentIdFromName(demo.embodiment);
      demo.attributes["variation"] = std::to_string(expert.variation);
      demo.attributes["perturbed_steps"] = std::to_string(r.perturbed_steps);
      writer.Write(demo);
    } else {
      // Why it was dropped, for the summary: the expert failed, or its replay without no-ops did.
      failed << j.embodiment << ' ' << j.suite << ' ' << j.task << ' ' << j.init << ' '
             << (r.success ? "replay" : "expert") << std::endl;
    }
    // The parent's progress bar counts these lines.
    std::printf("job %s %s %d %d %s\n", j.embodiment.c_str(), j.suite.c_str(), j.task, j.init,
                r.success && demo.success ? "kept" : "dropped");
    std::fflush(stdout);
  }
  writer.Close();
  return 0;
}

int Run(const DatagenArmOptions& o) {
  if (o.out.empty())
    throw core::ConfigError("datagen arm", "--out", "", "an output file is needed");
  CheckImageSize(o.size, "datagen arm");
  if (!o.jobs.shard.empty()) {
    int k = 0, n = 1;
    std::sscanf(o.jobs.shard.c_str(), "%d/%d", &k, &n);
    return RunWorker(o, k);
  }
  const std::vector<ArmJob> jobs = ListArmJobs(o.jobs);
  // The output's folder is made here, as the other verbs do, not left for a worker to fail on.
  CheckOutputFile("datagen arm", "--out", o.out);
  const Settings settings = SettingsOf(o);
  CheckSettings("datagen arm", o.out, settings);
  for (int k = 0; k < 64; ++k) CheckSettings("datagen arm", PartPath(o.out, k), settings);
  std::set<Key> done;
  ReadDone(o.out, &done);
  for (int k = 0; k < 64; ++k) ReadDone(PartPath(o.out, k), &done);
  int already = 0;
  for (const ArmJob& j : jobs) already += done.count(KeyOf(j)) ? 1 : 0;
  if (already > 0) {
    std::printf("datagen arm: resuming, %d of %zu jobs were already done\n", already, jobs.size());
  }
  const auto start = std::chrono::steady_clock::now();
  if (const int code = RunShards(o.jobs.workers, o.out + ".log", "datagen arm",
                                 static_cast<int64_t>(jobs.size()) - already);
      code != 0) {
    // A bad setting fails the same way again; an interrupted or crashed worker resumes.
    if (code == 2) return 2;
    std::fprintf(stderr,
                 "datagen arm: the demos written so far are kept in the part files beside %s; "
                 "rerun the same command to resume\n",
                 o.out.c_str());
    return 1;
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  // Merge: the existing output and every part, in job order, into a new file, then swap it in.
  std::vector<std::string> sources;
  if (fs::exists(o.out)) sources.push_back(o.out);
  for (int k = 0; k < 64; ++k) {
    if (fs::exists(PartPath(o.out, k))) sources.push_back(PartPath(o.out, k));
  }
  std::vector<std::tuple<Key, int, int>> order;  // key, source, index
  std::vector<learning::DatasetReader> readers;
  for (size_t s = 0; s < sources.size(); ++s) {
    readers.push_back(learning::DatasetReader::Open(sources[s]));
    for (int i = 0; i < readers.back().size(); ++i) {
      order.emplace_back(KeyOf(readers.back().Read(i)), static_cast<int>(s), i);
    }
  }
  std::sort(order.begin(), order.end());
  const std::string tmp = o.out + ".merging";
  {
    Settings attributes = settings;
    attributes["env"] = "mujoco_arm";
    auto writer = learning::DatasetWriter::Create(tmp, attributes);
    for (const auto& [key, s, i] : order) writer.Write(readers[s].Read(i));
    writer.Close();
  }
  // Failures of this run and earlier ones, by reason.
  std::map<std::string, int> failures;
  std::vector<std::string> failed_lines;
  for (const std::string& src : sources) {
    std::ifstream in(src + ".failed");
    std::string line;
    while (std::getline(in, line)) {
      failed_lines.push_back(line);
      ++failures[line.substr(line.rfind(' ') + 1)];
    }
  }
  readers.clear();
  fs::rename(tmp, o.out);
  {
    std::ofstream failed(o.out + ".failed");
    for (const std::string& line : failed_lines) failed << line << '\n';
  }
  for (int k = 0; k < 64; ++k) {
    fs::remove(PartPath(o.out, k));
    fs::remove(PartPath(o.out, k) + ".failed");
    fs::remove(o.out + ".log." + std::to_string(k));
  }
  std::printf(
      "datagen arm: %zu jobs, %zu demos kept in %s; dropped %d (expert failed) + %d "
      "(replay without no-ops failed); %.1f s\n",
      jobs.size(), order.size(), o.out.c_str(), failures["expert"], failures["replay"], seconds);
  return 0;
}

}  // namespace

void RegisterDatagenArm(CLI::App* datagen) {
  auto* sub = datagen->add_subcommand(
      "arm", "Expert demonstrations of the arm suites (frames, proprio, actions) as HDF5");
  auto o = std::make_shared<DatagenArmOptions>();
  o->jobs.demos = true;
  o->jobs.perturb = 0.15;  // training data teaches recovery unless told otherwise
  AddArmJobOptions(sub, &o->jobs);
  sub->add_option("--out", o->out, "output HDF5 file (resumed if it exists)")->required();
  sub->add_option("--size", o->size, "camera image size in pixels")->capture_default_str();
  sub->add_flag("--shadows,!--no-shadows", o->shadows,
                "render with shadows (about 2.5x the cost) or not (default)");
  sub->add_flag("--wrist", o->wrist,
                "also record the camera on the hand (obs/wristview_rgb, LIBERO's eye-in-hand)");
  AddFrameMotionOptions(sub, &o->motion);
  SetAction(sub, [o] { return Run(*o); });
}

}  // namespace anyact::tools
