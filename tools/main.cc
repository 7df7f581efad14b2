// anyact: the one command-line entry point. Each verb lives in its own file and registers itself
// here; errors in user input end the program with the message, never a crash.

#include <signal.h>

#include <CLI/CLI.hpp>

#include "core/allocator.h"
#include "core/error.h"
#include "core/log.h"
#include "tools/new_robot.h"
#include "tools/verbs.h"

int main(int argc, char** argv) {
  anyact::core::KeepFreedMemory();
  CLI::App app{"anyact: a generalist latent-action policy over DDS, with simulated robots"};
  app.require_subcommand(1);
  std::string log_level = "info";
  app.add_option("--log-level", log_level, "debug, info, warn or error")->capture_default_str();
  anyact::tools::RegisterEcho(app);
  anyact::tools::RegisterBench(app);
  anyact::tools::RegisterSim(app);
  anyact::tools::RegisterDatagen(app);
  anyact::tools::RegisterEval(app);
  anyact::tools::RegisterTrainLam(app);
  anyact::tools::RegisterTrainPolicy(app.get_subcommand("train"));
  anyact::tools::RegisterTrainActions(app.get_subcommand("train"));
  anyact::tools::RegisterLabel(app);
  anyact::tools::RegisterFeatures(app);
  anyact::tools::RegisterLamInspect(app);
  anyact::tools::RegisterServe(app);
  anyact::tools::RegisterClient(app);
  anyact::tools::RegisterModels(app);
  anyact::tools::RegisterLaunch(app);
  anyact::tools::RegisterTop(app);
  anyact::tools::RegisterNew(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help is 0; any bad command line is a configuration error, as a bad value found later is.
    return app.exit(e) == 0 ? 0 : 2;
  }
  anyact::core::InitLogging("anyact", log_level);
  try {
    return anyact::tools::RunSelected(app);
  } catch (const anyact::core::ConfigError& e) {
    std::fprintf(stderr, "anyact: bad configuration: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "anyact: %s\n", e.what());
    return 1;
  }
}
