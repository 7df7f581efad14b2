#include "tools/verbs.h"

#include <fstream>
#include <map>

namespace anyact::tools {
namespace {

std::map<const CLI::App*, std::function<int()>>& Actions() {
  static std::map<const CLI::App*, std::function<int()>> actions;
  return actions;
}

}  // namespace

void SetAction(CLI::App* sub, std::function<int()> action) { Actions()[sub] = std::move(action); }

int RunSelected(CLI::App& app) {
  // The deepest parsed subcommand with an action wins ("bench transport" over "bench").
  const CLI::App* node = &app;
  std::function<int()> action;
  while (node) {
    if (auto it = Actions().find(node); it != Actions().end()) action = it->second;
    const auto subs = node->get_subcommands();
    node = subs.empty() ? nullptr : subs.front();
  }
  if (!action) {
    std::fprintf(stderr, "anyact: nothing to run; see --help\n");
    return 2;
  }
  return action();
}

std::vector<std::string> CommandLine() {
  std::ifstream in("/proc/self/cmdline", std::ios::binary);
  std::vector<std::string> args;
  std::string arg;
  while (std::getline(in, arg, '\0')) args.push_back(arg);
  return args;
}

}  // namespace anyact::tools
