// anyact sim nav: look at a generated house from the agent's camera and from above, optionally
// after a sequence of actions (F forward, L left, R right, S stop), as a PNG or an MP4.

#include <cstdio>
#include <memory>
#include <optional>

#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>

#include "core/error.h"
#include "sim_clients/planar_nav/camera.h"
#include "sim_clients/planar_nav/episode_io.h"
#include "sim_clients/planar_nav/map_view.h"
#include "sim_clients/planar_nav/walkers.h"
#include "sim_clients/planar_nav/world.h"
#include "tools/nav_options.h"
#include "tools/output_paths.h"
#include "tools/verbs.h"

namespace anyact::tools {
namespace {

namespace nav = anyact::sim::nav;

struct SimNavOptions {
  uint64_t seed = 1;
  std::string episodes;  // a folder written by `anyact datagen nav-episodes`
  std::string split = "val_unseen";
  uint64_t episode = 0;
  std::string actions;
  std::string render = "nav.png";
  int size = 128;
  int distractors = 0;
};

nav::Action ParseAction(char c) {
  switch (c) {
    case 'F':
      return nav::Action::kMoveForward;
    case 'L':
      return nav::Action::kTurnLeft;
    case 'R':
      return nav::Action::kTurnRight;
    case 'S':
      return nav::Action::kStop;
  }
  throw core::ConfigError("sim nav", "--actions", std::string(1, c), "letters are F, L, R, S");
}

int RunSimNav(const SimNavOptions& o) {
  // An episode replays the expert's actions from its start; otherwise the given actions from the
  // middle of the hallway, looking along it.
  std::optional<nav::Episode> episode;
  std::vector<nav::Action> actions;
  if (!o.episodes.empty()) {
    const nav::Split split = nav::ReadSplit(o.episodes, o.split);
    for (const nav::Episode& e : split.episodes) {
      if (e.episode_id == o.episode) episode = e;
    }
    if (!episode) {
      throw core::ConfigError("sim nav", "--episode", std::to_string(o.episode),
                              "not in " + o.episodes + "/" + o.split);
    }
    actions = split.ground_truth.at(o.episode).actions;
    std::printf("episode %llu (house %llu): %s\n", static_cast<unsigned long long>(o.episode),
                static_cast<unsigned long long>(episode->house_seed), episode->instruction.c_str());
  }
  for (char c : o.actions) actions.push_back(ParseAction(c));
  const nav::FloorPlan plan = nav::GenerateFloorPlan(episode ? episode->house_seed : o.seed);
  nav::World world(plan);
  const nav::Pose start = episode ? episode->start : nav::Pose{plan.rooms[0].bounds.Center(), 0};
  const nav::Vec2* goal = episode ? &episode->goal : nullptr;
  world.Reset(start);
  nav::CameraParams cp;
  cp.width = cp.height = o.size;
  nav::Camera camera(cp);
  // As `datagen nav --distractors` draws them for this episode (or house seed).
  const auto walkers =
      nav::Walkers::ForEpisode(o.distractors, episode ? episode->episode_id : o.seed);
  int step = 0;
  const bool video = o.render.size() > 4 && o.render.substr(o.render.size() - 4) == ".mp4";
  cv::VideoWriter writer;
  std::vector<nav::Vec2> path{start.position};
  nav::Frame frame;
  cv::Mat map, view;
  auto draw = [&] {
    const auto pillars = walkers.At(static_cast<double>(step) / nav::kControlRateHz, world.pose());
    camera.Render(world, world.pose(), &frame, pillars);
    nav::DrawMap(plan, path, goal, world.pose(), 40, &map, pillars);
    nav::ComposeView(frame, map, &view);
    if (video) {
      if (!writer.isOpened() && !writer.open(o.render, cv::VideoWriter::fourcc('m', 'p', '4', 'v'),
                                             nav::kControlRateHz, view.size())) {
        throw core::RuntimeError("cannot open video " + o.render);
      }
      writer.write(view);
    }
  };
  draw();
  int blocked = 0;
  for (nav::Action a : actions) {
    blocked += world.Step(a);
    ++step;
    path.push_back(world.pose().position);
    if (video) draw();
  }
  if (!video) {
    draw();
    nav::WritePng(o.render, view);
  }
  std::printf(
      "house %llu: %zu rooms, %zu walls, %zu pieces of furniture; %zu actions, %d blocked;"
      " wrote %s\n",
      static_cast<unsigned long long>(plan.seed), plan.rooms.size(), plan.walls.size(),
      plan.furniture.size(), actions.size(), blocked, o.render.c_str());
  return 0;
}

}  // namespace

void RegisterSim(CLI::App& app) {
  auto* sim = app.add_subcommand("sim", "Run a simulator and look at it");
  sim->require_subcommand(1);
  auto* sub = sim->add_subcommand("nav", "A generated house from the agent's camera and above");
  auto o = std::make_shared<SimNavOptions>();
  sub->add_option("--seed", o->seed, "house seed")->capture_default_str();
  AddEpisodeOptions(sub, &o->episodes, &o->split);
  auto* episode = sub->add_option("--episode", o->episode,
                                  "episode id of --episodes: replays the expert's actions");
  sub->add_option("--actions", o->actions, "actions to take: F forward, L left, R right, S stop");
  sub->add_option("--render", o->render, "output .png (last frame) or .mp4 (every step)")
      ->capture_default_str();
  sub->add_option("--size", o->size, "camera image size in pixels")
      ->capture_default_str()
      ->check(CLI::Range(16, 512));
  AddWalkersOption(sub, &o->distractors);
  SetAction(sub, [o, episode] {
    if (episode->count() > 0 && o->episodes.empty()) {
      throw core::ConfigError("sim nav", "--episode", std::to_string(o->episode),
                              "names an episode of --episodes, which is not given");
    }
    CheckOutputFile("sim nav", "--render", o->render, {".png", ".mp4"});
    return RunSimNav(*o);
  });
  RegisterSimArm(sim);
}

}  // namespace anyact::tools
