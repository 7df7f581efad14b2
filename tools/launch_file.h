#pragma once
// A launch file (like `ros2 launch`): one entry per process, each an `anyact` verb with its
// arguments and its DDS vendor. No DDS here: parsing and validation only.
//
//   # launch/demo.yaml
//   dds: cyclonedds                 # default vendor of every process
//   on_failure: stop                # stop | continue
//   processes:
//     - {name: server, verb: serve, args: [--models, models/default]}
//     - {name: arm7, verb: client, dds: fastdds, args: [--embodiment, arm7, --suite, spatial]}

#include <string>
#include <vector>

namespace anyact::tools {

struct LaunchProcess {
  std::string name;               // log prefix; unique
  std::string verb;               // serve, client, ... (may hold a subcommand: "echo")
  std::vector<std::string> args;  // after the verb
  std::string dds;                // fastdds or cyclonedds
  bool server = false;            // verb serve: stopped once every other process has finished
};

struct LaunchFile {
  std::string path;
  std::string dds = "cyclonedds";
  bool stop_on_failure = true;
  std::vector<LaunchProcess> processes;
};

// Throws core::ConfigError naming the file, the key (e.g. processes[2].dds) and the value.
LaunchFile ReadLaunchFile(const std::string& path);

}  // namespace anyact::tools
