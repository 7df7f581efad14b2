// anyact bench transport: placeholder until the round-trip benchmark lands.
#include "tools/verbs.h"

namespace anyact::tools {
void RegisterBench(CLI::App& app) { app.add_subcommand("bench", "Benchmarks"); }
}  // namespace anyact::tools
