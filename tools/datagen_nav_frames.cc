// anyact datagen nav: replays the expert of each episode of a split with the camera on, and
// writes the shared HDF5 dataset (frames, actions, instruction, embodiment). Resumable: an
// existing file is appended to from the first episode it does not hold yet. `--distractors N`
// draws N walkers (walkers.h) into the frames: task-irrelevant motion that the actions never see.
// `--depth` also stores each frame's depth (metres, float16) beside it, as VLN-CE's depth sensor.

#include <cstdio>
#include <filesystem>
#include <memory>

#include "core/error.h"
#include "core/progress.h"
#include "learning/datasets/hdf5_dataset.h"
#include "sim_clients/planar_nav/camera.h"
#include "sim_clients/planar_nav/episode_io.h"
#include "sim_clients/planar_nav/house.h"
#include "sim_clients/planar_nav/walkers.h"
#include "tools/dataset_settings.h"
#include "tools/nav_options.h"
#include "tools/output_paths.h"
#include "tools/verbs.h"
#include "transport/messages.h"

namespace anyact::tools {
namespace {

namespace nav = anyact::sim::nav;

struct DatagenNavOptions {
  std::string episodes = "data/r2r";
  std::string split = "train";
  std::string out;
  int limit = 0;
  int size = 128;
  int distractors = 0;
  bool depth = false;
};

// One demo: the frame before each action, and the action taken (VLN-CE's gt actions).
learning::Demo Record(const nav::Episode& e, const nav::GroundTruth& gt, nav::World* world,
                      const nav::Camera& camera, const nav::Walkers& walkers) {
  learning::Demo d;
  d.instruction = e.instruction;
  d.embodiment = "planar_nav";
  d.embodiment_id = msg::EmbodimentIdFromName(d.embodiment);
  d.control_rate_hz = nav::kControlRateHz;
  d.camera = "egocentric";
  d.num_steps = static_cast<int>(gt.actions.size());
  d.height = d.width = camera.params().width;
  d.action_dim = 1;
  d.attributes = {{"episode_id", std::to_string(e.episode_id)},
                  {"trajectory_id", std::to_string(e.trajectory_id)},
                  {"house_seed", std::to_string(e.house_seed)},
                  {"distractors", std::to_string(walkers.count())}};
  world->Reset(e.start);
  nav::Frame frame;
  for (size_t t = 0; t < gt.actions.size(); ++t) {
    const nav::Action a = gt.actions[t];
    const nav::Pose pose = world->pose();
    camera.Render(*world, pose, &frame,
                  walkers.At(static_cast<double>(t) / nav::kControlRateHz, pose));
    d.frames.insert(d.frames.end(), frame.rgb.begin(), frame.rgb.end());
    d.depth.insert(d.depth.end(), frame.depth.begin(), frame.depth.end());
    d.actions.push_back(static_cast<float>(a));
    world->Step(a);
  }
  d.success = Distance(world->pose().position, e.goal) < 3.0;
  return d;
}

int Run(const DatagenNavOptions& o) {
  if (o.out.empty())
    throw core::ConfigError("datagen nav", "--out", "", "an output file is needed");
  if (o.size < 16 || o.size > 512) {
    throw core::ConfigError("datagen nav", "--size", std::to_string(o.size), "must be in 16..512");
  }
  const nav::Split split = nav::ReadSplit(o.episodes, o.split);
  const size_t n =
      o.limit > 0 ? std::min<size_t>(o.limit, split.episodes.size()) : split.episodes.size();
  // What makes two demos of one file comparable; a resume with other values is refused.
  const Settings settings = {{"generator", "anyact datagen nav"},
                             {"split", o.split},
                             {"episodes", o.episodes},
                             {"size", std::to_string(o.size)},
                             {"distractors", std::to_string(o.distractors)},
                             {"depth", o.depth ? "1" : "0"}};
  CheckSettings("datagen nav", o.out, settings);
  CheckOutputFile("datagen nav", "--out", o.out);
  Settings attributes = settings;
  attributes["env"] = "planar_nav";
  auto writer = std::filesystem::exists(o.out) ? learning::DatasetWriter::Append(o.out)
                                               : learning::DatasetWriter::Create(o.out, attributes);
  const size_t first = static_cast<size_t>(writer.size());
  if (first > 0)
    std::fprintf(stderr, "datagen nav: %s holds %zu demos; resuming\n", o.out.c_str(), first);
  nav::CameraParams cp;
  cp.width = cp.height = o.size;
  cp.depth = o.depth;
  const nav::Camera camera(cp);
  std::map<uint64_t, std::unique_ptr<nav::House>> houses;
  core::Progress progress("datagen nav " + o.split, static_cast<int64_t>(n - std::min(first, n)));
  for (size_t i = first; i < n; ++i) {
    const nav::Episode& e = split.episodes[i];
    auto& house = houses[e.house_seed];
    if (!house) house = std::make_unique<nav::House>(e.house_seed);
    const auto walkers = nav::Walkers::ForEpisode(o.distractors, e.episode_id);
    writer.Write(Record(e, split.ground_truth.at(e.episode_id), &house->world, camera, walkers));
    progress.Update(static_cast<int64_t>(i + 1 - first));
  }
  writer.Close();
  std::printf("wrote %zu demos of %s to %s\n", n - std::min(first, n), o.split.c_str(),
              o.out.c_str());
  return 0;
}

}  // namespace

void RegisterDatagenNav(CLI::App* datagen) {
  auto* sub = datagen->add_subcommand(
      "nav", "Frames and expert actions of navigation episodes, as an HDF5 dataset");
  auto o = std::make_shared<DatagenNavOptions>();
  AddEpisodeOptions(sub, &o->episodes, &o->split);
  sub->add_option("--out", o->out, "output HDF5 file (appended to if it exists)")->required();
  // --demos, the count every datagen verb takes; --limit is its older name.
  sub->add_option("--demos,--limit", o->limit, "demos of the split's first N episodes (0: all)")
      ->check(CLI::Range(0, 100000000));
  sub->add_option("--size", o->size, "camera image size in pixels")->capture_default_str();
  AddWalkersOption(sub, &o->distractors);
  sub->add_flag("--depth", o->depth, "also store each frame's depth (metres) beside it");
  SetAction(sub, [o] { return Run(*o); });
}

}  // namespace anyact::tools
