// anyact launch FILE.yaml: the server and several robots as separate processes, their logs
// prefixed and kept, a clean stop of all on Ctrl-C, on a failure or when every robot is done,
// and the results table from the EpisodeEvents seen on the wire.

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <thread>

#include <fmt/format.h>

#include "core/error.h"
#include "core/log.h"
#include "core/subprocess.h"
#include "tools/dds_options.h"
#include "tools/launch_file.h"
#include "tools/stop_signals.h"
#include "tools/verbs.h"
#include "transport/transport.h"

namespace anyact::tools {
namespace {

std::atomic<bool>& g_stop = StopFlag();
std::mutex g_print;

struct LaunchOptions {
  DdsOptions dds;
  std::string file;
  std::string logs = "runs/launch";
  double timeout_s = 0;
};

// One child with its stdout and stderr on a pipe, printed line by line behind its name.
struct Child {
  LaunchProcess spec;
  pid_t pid = -1;
  int status = -1;  // exit code once reaped, 128 + signal for a signal
  std::thread pump;
};

void Pump(int fd, std::string name, std::string log_path) {
  std::ofstream log(log_path);
  std::string pending;
  char buf[4096];
  ssize_t n;
  auto flush_line = [&](const std::string& line) {
    log << line << "\n";
    std::lock_guard lock(g_print);
    std::printf("[%s] %s\n", name.c_str(), line.c_str());
    std::fflush(stdout);
  };
  while ((n = read(fd, buf, sizeof(buf))) > 0) {
    pending.append(buf, size_t(n));
    size_t pos;
    while ((pos = pending.find('\n')) != std::string::npos) {
      flush_line(pending.substr(0, pos));
      pending.erase(0, pos + 1);
    }
  }
  if (!pending.empty()) flush_line(pending);
  close(fd);
}

void Start(Child* c, const LaunchOptions& o, const std::string& logs) {
  std::vector<std::string> argv = {core::SelfExecutable()};
  std::string verb = c->spec.verb;
  for (size_t p; (p = verb.find(' ')) != std::string::npos; verb.erase(0, p + 1))
    argv.push_back(verb.substr(0, p));
  argv.push_back(verb);
  argv.insert(argv.end(), c->spec.args.begin(), c->spec.args.end());
  for (const std::string& a :
       {std::string("--dds"), c->spec.dds, std::string("--domain"), std::to_string(o.dds.domain),
        std::string("--discovery"), o.dds.discovery, std::string("--dds-loss"),
        fmt::format("{}", o.dds.loss)})
    argv.push_back(a);
  int fds[2];
  if (pipe(fds) != 0) throw core::RuntimeError("launch: pipe failed");
  const pid_t pid = fork();
  if (pid < 0) throw core::RuntimeError("launch: fork failed");
  if (pid == 0) {
    setpgid(0, 0);  // the terminal's Ctrl-C reaches the launcher only; it stops children in order
    dup2(fds[1], 1);
    dup2(fds[1], 2);
    close(fds[0]);
    close(fds[1]);
    std::vector<char*> args;
    for (auto& a : argv) args.push_back(a.data());
    args.push_back(nullptr);
    execv(args[0], args.data());
    _exit(127);
  }
  close(fds[1]);
  c->pid = pid;
  c->pump = std::thread(Pump, fds[0], c->spec.name, logs + "/" + c->spec.name + ".log");
}

bool Reap(Child* c) {
  if (c->pid < 0) return true;
  int st = 0;
  if (waitpid(c->pid, &st, WNOHANG) != c->pid) return false;
  c->status = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
  c->pid = -1;
  if (c->pump.joinable()) c->pump.join();
  return true;
}

// SIGINT, then SIGKILL after `grace` for whatever still runs.
void StopAll(std::vector<Child>& children, bool servers_only, double grace_s) {
  for (auto& c : children)
    if (c.pid > 0 && (!servers_only || c.spec.server)) kill(c.pid, SIGINT);
  const int64_t end = core::SteadyNs() + int64_t(grace_s * 1e9);
  while (core::SteadyNs() < end) {
    bool all = true;
    for (auto& c : children) all &= (servers_only && !c.spec.server) || Reap(&c);
    if (all) return;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  for (auto& c : children) {
    if (c.pid > 0 && (!servers_only || c.spec.server)) {
      core::LogWarn("launch: {} did not stop in {:.0f} s: killed", c.spec.name, grace_s);
      kill(c.pid, SIGKILL);
      waitpid(c.pid, nullptr, 0);
      c.status = 128 + SIGKILL;
      c.pid = -1;
      if (c.pump.joinable()) c.pump.join();
    }
  }
}

struct Tally {
  int episodes = 0, successes = 0;
  double steps = 0;
  std::map<std::string, double> metric_sums;
  std::string suite;
};

void PrintResults(const std::map<uint32_t, std::string>& names,
                  const std::map<uint32_t, Tally>& t) {
  std::printf(
      "\n| embodiment | suite | episodes | success rate | mean steps | metrics |\n"
      "|---|---|---|---|---|---|\n");
  for (const auto& [id, r] : t) {
    std::string metrics;
    for (const auto& [name, sum] : r.metric_sums) {
      // Counts and a hash are not means a reader wants; the clients print them per episode.
      if (name == "held_steps" || name == "stale_replies" || name == "state_hash") continue;
      metrics += fmt::format("{}{} {:.2f}", metrics.empty() ? "" : ", ", name, sum / r.episodes);
    }
    const auto it = names.find(id);
    std::printf("| %s | %s | %d | %.1f%% (%d) | %.1f | %s |\n",
                it == names.end() ? std::to_string(id).c_str() : it->second.c_str(),
                r.suite.c_str(), r.episodes, 100.0 * r.successes / std::max(1, r.episodes),
                r.successes, r.steps / std::max(1, r.episodes), metrics.c_str());
  }
}

int Launch(const LaunchOptions& o) {
  const LaunchFile file = ReadLaunchFile(o.file);
  std::filesystem::create_directories(o.logs);
  // The launcher listens to the wire for the results, as `anyact top` would.
  auto participant = transport::Participant::Create(ToConfig(o.dds, "anyact-launch"));
  std::mutex mutex;
  std::map<uint32_t, std::string> names;
  std::map<uint32_t, Tally> tally;
  transport::ReaderOptions<msg::EpisodeEvent> eo;
  eo.on_data = [&](const msg::EpisodeEvent& e) {
    if (e.event != msg::EpisodeEventKind::kEnd) return;
    std::lock_guard lock(mutex);
    Tally& t = tally[e.embodiment_id];
    t.suite = e.suite, ++t.episodes, t.successes += e.success, t.steps += e.steps;
    for (const auto& m : e.metrics) t.metric_sums[m.name] += m.value;
  };
  auto events = participant->CreateReader<msg::EpisodeEvent>(transport::kEpisodeEventTopic,
                                                             transport::EventQos(), std::move(eo));
  transport::ReaderOptions<msg::EmbodimentInfo> io;
  io.on_data = [&](const msg::EmbodimentInfo& i) {
    std::lock_guard lock(mutex);
    names[i.embodiment_id] = i.name;
  };
  auto infos = participant->CreateReader<msg::EmbodimentInfo>(
      transport::kEmbodimentInfoTopic, transport::StatusQos(), std::move(io));
  std::vector<Child> children(file.processes.size());
  for (size_t i = 0; i < children.size(); ++i) {
    children[i].spec = file.processes[i];
    Start(&children[i], o, o.logs);
    core::LogInfo("launch: started {} ({} {}, {}), pid {}", children[i].spec.name,
                  children[i].spec.verb, fmt::join(children[i].spec.args, " "),
                  children[i].spec.dds, children[i].pid);
  }
  int rc = 0;
  const int64_t end = o.timeout_s > 0 ? core::SteadyNs() + int64_t(o.timeout_s * 1e9) : INT64_MAX;
  while (true) {
    bool robots_done = true, any_robot = false;
    for (auto& c : children) {
      const bool was_running = c.pid > 0;
      if (Reap(&c) && was_running) {
        core::LogInfo("launch: {} exited with {}", c.spec.name, c.status);
        if (c.status != 0) {
          rc = 1;
          if (file.stop_on_failure) {
            core::LogError("launch: {} failed: stopping every process (on_failure: stop)",
                           c.spec.name);
            g_stop = true;
          }
        }
      }
      if (!c.spec.server) any_robot = true, robots_done &= c.pid < 0;
    }
    if (g_stop || core::SteadyNs() > end) {
      if (!g_stop) core::LogError("launch: --timeout reached: stopping every process");
      rc = rc ? rc : (g_stop ? 130 : 1);
      StopAll(children, false, 5.0);
      break;
    }
    if (any_robot && robots_done) {
      StopAll(children, true, 10.0);
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  for (auto& c : children) {
    if (c.spec.server && c.status != 0 && c.status != 128 + SIGINT) rc = rc ? rc : 1;
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(200));  // last events in flight
  {
    std::lock_guard lock(mutex);
    PrintResults(names, tally);
  }
  std::printf("\nlogs: %s/\n", o.logs.c_str());
  return rc;
}

}  // namespace

void RegisterLaunch(CLI::App& app) {
  auto* sub = app.add_subcommand("launch", "Start the server and robots of a launch file");
  auto o = std::make_shared<LaunchOptions>();
  sub->add_option("file", o->file, "launch file, e.g. launch/demo.yaml")->required();
  sub->add_option("--logs", o->logs, "folder for each process's log")->capture_default_str();
  sub->add_option("--timeout", o->timeout_s, "stop everything after this many seconds (0: none)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1e9));
  AddDdsOptions(sub, &o->dds);
  SetAction(sub, [o] {
    StopOnSignals();
    return Launch(*o);
  });
}

}  // namespace anyact::tools
