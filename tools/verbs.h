#pragma once
// The verbs of `anyact`. Each Register* adds a subcommand and remembers what to run; RunSelected
// runs the one the user chose, after logging is set up.

#include <functional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace anyact::tools {

void RegisterEcho(CLI::App& app);
void RegisterBench(CLI::App& app);
void RegisterBenchE2e(CLI::App* bench);         // under `bench`, by RegisterBench
void RegisterBenchLiveliness(CLI::App* bench);  // under `bench`, by RegisterBench
void RegisterSim(CLI::App& app);
void RegisterSimArm(CLI::App* sim);
void RegisterDatagen(CLI::App& app);
void RegisterDatagenNav(CLI::App* datagen);
void RegisterDatagenArm(CLI::App* datagen);
void RegisterEval(CLI::App& app);
void RegisterEvalArm(CLI::App* eval);
void RegisterEvalOffline(CLI::App* eval);
void RegisterEvalOpenLoop(CLI::App* eval);
void RegisterEvalLive(CLI::App* eval);
void RegisterTrainLam(CLI::App& app);
void RegisterTrainPolicy(CLI::App* train);
void RegisterTrainActions(CLI::App* train);
void RegisterLabel(CLI::App& app);
void RegisterFeatures(CLI::App& app);
void RegisterLamInspect(CLI::App& app);
void RegisterLamProbe(CLI::App* lam);
void RegisterLamCurves(CLI::App* lam);
void RegisterServe(CLI::App& app);
void RegisterClient(CLI::App& app);
void RegisterModels(CLI::App& app);
void RegisterLaunch(CLI::App& app);
void RegisterTop(CLI::App& app);

// The program's own command line (from /proc/self/cmdline), for verbs that re-run themselves
// as workers.
std::vector<std::string> CommandLine();

// Records the action of a parsed subcommand.
void SetAction(CLI::App* sub, std::function<int()> action);
int RunSelected(CLI::App& app);

}  // namespace anyact::tools
