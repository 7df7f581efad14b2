#pragma once
// `anyact datagen robot`: demos of any robot whose binding has an expert.

#include <CLI/CLI.hpp>

namespace anyact::tools {

void RegisterDatagenRobot(CLI::App* datagen);

}  // namespace anyact::tools
