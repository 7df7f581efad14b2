#pragma once
// The options the navigation verbs share: the episode folder and split, and the walkers.

#include <string>

#include <CLI/CLI.hpp>

#include "sim_clients/planar_nav/walkers.h"

namespace anyact::tools {

inline void AddEpisodeOptions(CLI::App* sub, std::string* episodes, std::string* split) {
  sub->add_option("--episodes", *episodes, "folder from `anyact datagen nav-episodes`")
      ->capture_default_str();
  sub->add_option("--split", *split, "train, val_seen or val_unseen")->capture_default_str();
}

// `--distractors N`: walkers beside the agent, placed by `sim::nav::Walkers::ForEpisode`.
inline void AddWalkersOption(CLI::App* sub, int* count) {
  sub->add_option("--distractors", *count,
                  "walkers drawn beside the agent: task-irrelevant motion in the frames")
      ->capture_default_str()
      ->check(CLI::Range(0, sim::nav::Walkers::kMaxCount));
}

}  // namespace anyact::tools
