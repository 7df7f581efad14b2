#pragma once
// The options every navigation verb shares: which episode folder and which split.

#include <string>

#include <CLI/CLI.hpp>

namespace anyact::tools {

inline void AddEpisodeOptions(CLI::App* sub, std::string* episodes, std::string* split) {
  sub->add_option("--episodes", *episodes, "folder from `anyact datagen nav-episodes`")
      ->capture_default_str();
  sub->add_option("--split", *split, "train, val_seen or val_unseen")->capture_default_str();
}

}  // namespace anyact::tools
