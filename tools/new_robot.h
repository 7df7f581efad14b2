#pragma once
// `anyact new robot NAME`: a robot folder copied from embodiments/template, registered.

#include <CLI/CLI.hpp>

namespace anyact::tools {

void RegisterNew(CLI::App& app);

}  // namespace anyact::tools
