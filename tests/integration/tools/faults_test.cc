// Faults of the running system, with real `anyact serve` and `anyact client` processes, each case
// on its own domain: the server SIGKILLed mid-episode and restarted, a client SIGKILLed, stale and
// foreign replies injected by this process, and malformed Observations (invalid by anyact's rules,
// and raw bytes Fast CDR cannot read). Assertions are on what the processes publish (EpisodeEvent,
// ServerStatus, LatentAction, ActionChunk, Observation) and print; none is on a duration.

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <mutex>
#include <optional>
#include <regex>
#include <set>
#include <sstream>
#include <thread>
#include <tuple>

#include <gtest/gtest.h>

#include "core/subprocess.h"
#include "tests/integration/transport/samples.h"
#include "tests/support/anyact_runs.h"
#include "transport/transport.h"

namespace anyact::tools {
namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;
using transport::Vendor;

using anyact::testing::ReadFile;

std::string Models() { return anyact::testing::SeededModels(3); }

std::string CaseDir(const std::string& name) {
  const std::string d = ::testing::TempDir() + "faults_" + name + "_" + std::to_string(getpid());
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// `anyact ARGS --domain D` with its stdout and stderr in `log`; exec keeps the pid anyact's own.
core::Subprocess Start(std::vector<std::string> args, uint32_t domain, const std::string& log) {
  std::vector<std::string> argv = {"/bin/sh", "-c", "exec \"$0\" \"$@\" 2>&1", ANYACT_BIN};
  argv.insert(argv.end(), args.begin(), args.end());
  argv.insert(argv.end(), {"--domain", std::to_string(domain)});
  return core::Subprocess::Start(argv, log);
}

core::Subprocess StartServer(const char* dds, uint32_t domain, const std::string& log) {
  return Start({"serve", "--models", Models(), "--dds", dds, "--max-batch", "4", "--threads", "1"},
               domain, log);
}

// A client with the common options; `more` names the robot's episodes and clock.
core::Subprocess StartClient(const char* embodiment, const char* dds, uint32_t domain,
                             std::vector<std::string> more, const std::string& log) {
  std::vector<std::string> args = {"client",   "--embodiment", embodiment,      "--dds", dds,
                                   "--models", Models(),       "--deadline-ms", "300"};
  args.insert(args.end(), more.begin(), more.end());
  return Start(args, domain, log);
}

// Polls `done` every 50 ms until it holds or `timeout` passes; returns its last value.
bool WaitUntil(core::Duration timeout, const std::function<bool()>& done) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  while (!done()) {
    if (std::chrono::steady_clock::now() > end) return done();
    std::this_thread::sleep_for(50ms);
  }
  return true;
}

bool LogHas(const std::string& log, const std::string& text) {
  return ReadFile(log).find(text) != std::string::npos;
}

// "stopped: ... N rejected by the transport, M by the model host", from the server's last line.
std::optional<uint64_t> TransportRejected(const std::string& server_log) {
  std::smatch m;
  const std::string text = ReadFile(server_log);
  if (!std::regex_search(text, m, std::regex(R"((\d+) rejected by the transport)"))) return {};
  return std::stoull(m[1]);
}

float Metric(const msg::EpisodeEvent& e, const std::string& name) {
  for (const msg::Metric& m : e.metrics)
    if (m.name == name) return m.value;
  ADD_FAILURE() << "no metric " << name << " in the end event of " << e.embodiment_id;
  return -1;
}

const uint32_t kArm7 = msg::EmbodimentIdFromName("arm7");
const uint32_t kArm6 = msg::EmbodimentIdFromName("arm6");
const uint32_t kNav = msg::EmbodimentIdFromName("planar_nav");
constexpr char kInjected[] = "injected-by-faults-test";

// What this test process sees on the domain: episode ends, server status and replies.
class Observer {
 public:
  Observer(Vendor vendor, uint32_t domain) {
    transport::ParticipantConfig cfg;
    cfg.vendor = vendor;
    cfg.domain_id = domain;
    cfg.name = "faults-test";
    participant_ = transport::Participant::Create(cfg);
    transport::ReaderOptions<msg::EpisodeEvent> eo;
    eo.on_data = [this](const msg::EpisodeEvent& e) {
      if (e.event != msg::EpisodeEventKind::kEnd) return;
      std::lock_guard lock(mu_);
      ends_[e.embodiment_id].push_back(e);
    };
    events_ = participant_->CreateReader<msg::EpisodeEvent>(transport::kEpisodeEventTopic,
                                                            transport::EventQos(), std::move(eo));
    transport::ReaderOptions<msg::ServerStatus> so;
    so.on_data = [this](const msg::ServerStatus& s) {
      std::lock_guard lock(mu_);
      auto& [served, rejected] = servers_[s.server_id];
      served = std::max(served, s.requests_served);
      rejected = std::max(rejected, s.requests_rejected);
    };
    status_ = participant_->CreateReader<msg::ServerStatus>(transport::kServerStatusTopic,
                                                            transport::StatusQos(), std::move(so));
    transport::ReaderOptions<msg::LatentAction> lo;
    lo.on_data = [this](const msg::LatentAction& a) {
      std::function<void(const msg::LatentAction&)> hook;
      {
        std::lock_guard lock(mu_);
        if (a.model_version == kInjected) return;
        ++replies_[a.embodiment_id];
        hook = on_reply_;
      }
      if (hook) hook(a);
    };
    replies_reader_ = participant_->CreateReader<msg::LatentAction>(
        transport::kLatentActionTopic, transport::CommandQos(), std::move(lo));
  }

  transport::Participant& participant() { return *participant_; }
  // Called on a transport thread for every reply a server published (not the injected ones).
  void OnReply(std::function<void(const msg::LatentAction&)> hook) {
    std::lock_guard lock(mu_);
    on_reply_ = std::move(hook);
  }

  size_t Ends(uint32_t embodiment) {
    std::lock_guard lock(mu_);
    return ends_[embodiment].size();
  }
  std::vector<msg::EpisodeEvent> EndEvents(uint32_t embodiment) {
    std::lock_guard lock(mu_);
    return ends_[embodiment];
  }
  // Replies the servers published for this embodiment.
  uint64_t Replies(uint32_t embodiment) {
    std::lock_guard lock(mu_);
    return replies_[embodiment];
  }
  // The largest requests_rejected any server reported.
  uint64_t Rejected() {
    std::lock_guard lock(mu_);
    uint64_t r = 0;
    for (const auto& [id, counts] : servers_) r = std::max(r, counts.second);
    return r;
  }
  // Servers (by id) whose status arrived.
  int SeenServers() {
    std::lock_guard lock(mu_);
    return static_cast<int>(servers_.size());
  }
  // Servers (by id) that reported serving requests.
  int ServingServers() {
    std::lock_guard lock(mu_);
    return static_cast<int>(std::count_if(servers_.begin(), servers_.end(),
                                          [](const auto& s) { return s.second.first > 0; }));
  }
  std::string Summary() {
    std::lock_guard lock(mu_);
    std::string s = "observed:";
    for (const auto& [id, e] : ends_) {
      s += " " + std::to_string(id) + ":" + std::to_string(e.size()) + " ends (episodes";
      for (const msg::EpisodeEvent& x : e) s += " " + std::to_string(x.episode_id & 0xffffffff);
      s += ")";
    }
    for (const auto& [id, n] : replies_)
      s += " " + std::to_string(id) + ":" + std::to_string(n) + " replies";
    for (const auto& [id, c] : servers_)
      s += " server " + std::to_string(id) + " served " + std::to_string(c.first) + " rejected " +
           std::to_string(c.second);
    return s;
  }

 private:
  std::unique_ptr<transport::Participant> participant_;
  std::mutex mu_;
  std::map<uint32_t, std::vector<msg::EpisodeEvent>> ends_;
  std::map<uint32_t, std::pair<uint64_t, uint64_t>> servers_;  // served, rejected
  std::map<uint32_t, uint64_t> replies_;
  std::function<void(const msg::LatentAction&)> on_reply_;
  std::unique_ptr<transport::Reader<msg::EpisodeEvent>> events_;
  std::unique_ptr<transport::Reader<msg::ServerStatus>> status_;
  std::unique_ptr<transport::Reader<msg::LatentAction>> replies_reader_;
};

// The server dies (SIGKILL) mid-episode: a wall-clock robot holds (held steps) and a sim-clock
// robot waits holding; a new server on the same domain answers their resent requests, they
// resume, and every episode ends. The kill comes in the wall-clock robot's second episode, so
// that its start-up (requests sent before discovery) cannot account for the holds.
TEST(FaultsTest, ServerKilledMidEpisodeClientsHoldThenResumeWithANewServer) {
  const uint32_t domain = testing::TestDomain(70);
  const std::string dir = CaseDir("server_killed");
  const std::string arm_log = dir + "/arm7.log", sim_log = dir + "/arm6.log";
  Observer observer(Vendor::kCycloneDds, domain);
  auto server = StartServer("fastdds", domain, dir + "/server1.log");
  // 100 acting steps at 20 Hz: 5 s of wall clock per episode, longer than the outage.
  auto arm = StartClient("arm7", "fastdds", domain,
                         {"--suite", "spatial", "--tasks", "0", "--trials", "3", "--max-steps",
                          "110", "--clock", "wall"},
                         arm_log);
  auto sim = StartClient(
      "arm6", "fastdds", domain,
      {"--suite", "goal", "--tasks", "1", "--trials", "3", "--max-steps", "210", "--clock", "sim"},
      sim_log);
  uint64_t first_episode_replies = 0;
  ASSERT_TRUE(WaitUntil(120s,
                        [&] {
                          if (observer.Ends(kArm7) == 0) return false;
                          if (first_episode_replies == 0)
                            first_episode_replies = observer.Replies(kArm7);
                          return observer.Replies(kArm7) >= first_episode_replies + 5;
                        }))
      << observer.Summary() << ReadFile(dir + "/server1.log");
  ASSERT_EQ(observer.Ends(kArm7), 1u) << "the wall-clock robot's second episode must be running";
  ASSERT_LT(observer.Ends(kArm6), 3u) << "the sim-clock robot must still have steps to run";
  server.Signal(SIGKILL);
  EXPECT_EQ(server.Wait(10s), 128 + SIGKILL);
  // What the robots print from now on.
  const size_t arm_from = ReadFile(arm_log).size(), sim_from = ReadFile(sim_log).size();
  auto since = [](const std::string& log, size_t from) { return ReadFile(log).substr(from); };
  // Both notice: no reply within the deadline.
  const char* kHolding = "holding until a server answers";
  EXPECT_TRUE(WaitUntil(60s,
                        [&] {
                          return since(arm_log, arm_from).find(kHolding) != std::string::npos &&
                                 since(sim_log, sim_from).find(kHolding) != std::string::npos;
                        }))
      << ReadFile(arm_log) << ReadFile(sim_log);
  auto server2 = StartServer("cyclonedds", domain, dir + "/server2.log");
  EXPECT_TRUE(
      WaitUntil(150s, [&] { return observer.Ends(kArm7) == 3 && observer.Ends(kArm6) == 3; }))
      << observer.Summary() << "\n"
      << ReadFile(arm_log) << ReadFile(sim_log) << ReadFile(dir + "/server2.log");
  EXPECT_EQ(arm.Wait(60s), 0) << ReadFile(arm_log);
  EXPECT_EQ(sim.Wait(60s), 0) << ReadFile(sim_log);
  // They resumed with the new server's replies.
  const std::string arm_after = since(arm_log, arm_from), sim_after = since(sim_log, sim_from);
  const char* kResuming = "the server answers again; resuming";
  EXPECT_NE(arm_after.find(kResuming), std::string::npos) << arm_after;
  EXPECT_NE(sim_after.find(kResuming), std::string::npos) << sim_after;
  EXPECT_EQ(observer.ServingServers(), 2) << observer.Summary();
  // The wall-clock robot executed the safe hold for the steps without a reply, after the kill.
  float held_after_kill = 0;
  for (const msg::EpisodeEvent& e : observer.EndEvents(kArm7))
    if (e.trial > 0) held_after_kill += Metric(e, "held_steps");
  EXPECT_GT(held_after_kill, 0) << arm_after;
  for (const msg::EpisodeEvent& e : observer.EndEvents(kArm6)) EXPECT_EQ(e.steps, 200u);
  server2.Signal(SIGTERM);
  EXPECT_EQ(server2.Wait(30s), 0) << ReadFile(dir + "/server2.log");
}

// One robot dies (SIGKILL) mid-episode: the server and the other robots carry on to the end.
TEST(FaultsTest, ClientKilledMidEpisodeOthersFinish) {
  const uint32_t domain = testing::TestDomain(71);
  const std::string dir = CaseDir("client_killed");
  Observer observer(Vendor::kFastDds, domain);
  auto server = StartServer("fastdds", domain, dir + "/server.log");
  auto victim =
      StartClient("arm6", "cyclonedds", domain,
                  {"--suite", "goal", "--tasks", "1", "--trials", "3", "--max-steps", "110"},
                  dir + "/arm6.log");
  auto arm =
      StartClient("arm7", "cyclonedds", domain,
                  {"--suite", "spatial", "--tasks", "0", "--trials", "2", "--max-steps", "110"},
                  dir + "/arm7.log");
  // Navigation episodes end early (the untrained policy stops): many of them.
  auto nav = StartClient(
      "planar_nav", "fastdds", domain,
      {"--nav", "val_unseen", "--nav-scale", "0.01", "--trials", "12", "--max-steps", "25"},
      dir + "/nav.log");
  ASSERT_TRUE(WaitUntil(120s, [&] { return observer.Replies(kArm6) >= 3; }))
      << observer.Summary() << ReadFile(dir + "/server.log");
  victim.Signal(SIGKILL);
  EXPECT_EQ(victim.Wait(10s), 128 + SIGKILL);
  const uint64_t arm_replies = observer.Replies(kArm7), nav_replies = observer.Replies(kNav);
  ASSERT_LT(observer.Ends(kArm7), 2u) << "the others must still have episodes to run";
  ASSERT_LT(observer.Ends(kNav), 12u) << "the others must still have episodes to run";
  EXPECT_TRUE(
      WaitUntil(150s, [&] { return observer.Ends(kArm7) == 2 && observer.Ends(kNav) == 12; }))
      << observer.Summary() << "\n"
      << ReadFile(dir + "/arm7.log") << ReadFile(dir + "/nav.log") << ReadFile(dir + "/server.log");
  EXPECT_EQ(arm.Wait(60s), 0) << ReadFile(dir + "/arm7.log");
  EXPECT_EQ(nav.Wait(60s), 0) << ReadFile(dir + "/nav.log");
  // The server kept answering the others after the kill, and is still up.
  EXPECT_GT(observer.Replies(kArm7), arm_replies);
  EXPECT_GT(observer.Replies(kNav), nav_replies);
  EXPECT_LT(observer.Ends(kArm6), 3u);
  ASSERT_TRUE(server.Running()) << ReadFile(dir + "/server.log");
  server.Signal(SIGTERM);
  EXPECT_EQ(server.Wait(30s), 0);
  EXPECT_TRUE(LogHas(dir + "/server.log", "requests served")) << ReadFile(dir + "/server.log");
}

// Episodes of one step each, back to back, all on Fast DDS: every instruction differs in length
// from the last. Fast DDS's fixed_string kept a longer instruction's tail, so a shorter one failed
// to serialize and the robot held forever on its 4th episode.
TEST(FaultsTest, OneStepEpisodesBackToBackAllFinishOnFastDds) {
  const uint32_t domain = testing::TestDomain(75);
  const std::string dir = CaseDir("one_step");
  auto server = StartServer("fastdds", domain, dir + "/server.log");
  auto nav = StartClient(
      "planar_nav", "fastdds", domain,
      {"--nav", "val_unseen", "--nav-scale", "0.01", "--trials", "12", "--max-steps", "1"},
      dir + "/nav.log");
  // The robot's own account: it exits when all are done, within a second of waiting for the
  // server; an observer here could match it only after its last EpisodeEvent.
  EXPECT_EQ(nav.Wait(120s), 0) << ReadFile(dir + "/nav.log") << ReadFile(dir + "/server.log");
  const std::string log = ReadFile(dir + "/nav.log");
  size_t ends = 0;
  for (size_t at = 0; (at = log.find(" in 1 steps (", at)) != std::string::npos; ++at) ++ends;
  EXPECT_EQ(ends, 12u) << log;
  EXPECT_FALSE(LogHas(dir + "/nav.log", "write failed")) << ReadFile(dir + "/nav.log");
  server.Signal(SIGTERM);
  EXPECT_EQ(server.Wait(30s), 0) << ReadFile(dir + "/server.log");
}

// A fifth of every datagram lost, both ways (the server and the robot each drop 20% of what they
// send): every episode ends, and each one that held no step ends exactly as without loss (outcome,
// steps and final state), so no step executed a reply meant for another step. Fast DDS counts what
// its fault-injecting transport dropped; Cyclone's own lossiness does not report.
class LossTest : public ::testing::TestWithParam<const char*> {};

TEST_P(LossTest, EpisodesUnderTwentyPercentLossEndAsWithoutIt) {
  const char* dds = GetParam();
  const bool fast = std::string(dds) == "fastdds";
  const uint32_t domain = testing::TestDomain(fast ? 78 : 77);
  const std::string dir = CaseDir(std::string("loss_") + dds);
  std::map<bool, std::vector<msg::EpisodeEvent>> ends;  // by lossy
  for (bool lossy : {false, true}) {
    const std::vector<std::string> loss = {"--dds-loss", lossy ? "0.2" : "0"};
    Observer observer(fast ? Vendor::kFastDds : Vendor::kCycloneDds, domain);
    const std::string tag = lossy ? "_lossy" : "";
    std::vector<std::string> serve = {
        "serve", "--models", Models(), "--max-batch", "4", "--threads", "1", "--dds", dds};
    serve.insert(serve.end(), loss.begin(), loss.end());
    auto server = Start(serve, domain, dir + "/server" + tag + ".log");
    std::vector<std::string> more = {"--suite", "spatial",  "--tasks", "0",
                                     "1",       "--trials", "1",       "--max-steps",
                                     "50",      "--clock",  "sim"};
    more.insert(more.end(), loss.begin(), loss.end());
    auto arm = StartClient("arm7", dds, domain, more, dir + "/arm" + tag + ".log");
    EXPECT_EQ(arm.Wait(240s), 0) << ReadFile(dir + "/arm" + tag + ".log");
    EXPECT_TRUE(WaitUntil(10s, [&] { return observer.Ends(kArm7) == 2; })) << observer.Summary();
    ends[lossy] = observer.EndEvents(kArm7);
    server.Signal(SIGTERM);
    EXPECT_EQ(server.Wait(30s), 0) << ReadFile(dir + "/server" + tag + ".log");
    if (fast && lossy) {  // the loss was there: the server's transport dropped datagrams
      std::smatch m;
      const std::string log = ReadFile(dir + "/server" + tag + ".log");
      ASSERT_TRUE(std::regex_search(log, m, std::regex(R"(dropped (\d+) of (\d+) datagrams)")))
          << log;
      const uint64_t dropped = std::stoull(m[1]), sent = std::stoull(m[2]);
      EXPECT_GT(dropped, sent / 10) << m[0];
      EXPECT_LT(dropped, sent * 3 / 10) << m[0];
    }
  }
  ASSERT_EQ(ends[false].size(), 2u);
  ASSERT_EQ(ends[true].size(), 2u);
  int compared = 0;
  for (const msg::EpisodeEvent& lossy : ends[true]) {
    const auto clean = std::find_if(ends[false].begin(), ends[false].end(), [&](const auto& e) {
      return e.episode_id == lossy.episode_id;
    });
    ASSERT_NE(clean, ends[false].end()) << "episode " << lossy.episode_id;
    EXPECT_EQ(Metric(*clean, "held_steps"), 0) << "the lossless run held";
    if (Metric(lossy, "held_steps") > 0) continue;  // a hold is a step of its own: not comparable
    ++compared;
    EXPECT_EQ(lossy.success, clean->success) << lossy.episode_id;
    EXPECT_EQ(lossy.steps, clean->steps) << lossy.episode_id;
    EXPECT_EQ(Metric(lossy, "state_hash"), Metric(*clean, "state_hash")) << lossy.episode_id;
  }
  EXPECT_GE(compared, 1) << "every lossy episode held: nothing was compared";
}

INSTANTIATE_TEST_SUITE_P(Vendors, LossTest, ::testing::Values("cyclonedds", "fastdds"),
                         [](const auto& p) { return std::string(p.param); });

// Replies injected by this process for every request the robot sends, while that request is
// outstanding: the same robot's id with an older request id, with another step, and another
// robot's id with the outstanding request's exact ids. None may be executed: no ActionChunk for
// an id the server did not answer, and the robot's next Observation never carries the injected
// tokens as its history. The same-robot ones are counted as stale.
TEST(FaultsTest, StaleAndForeignRepliesAreNeverExecuted) {
  const uint32_t domain = testing::TestDomain(72);
  const std::string dir = CaseDir("stale_replies");
  // What the callbacks share; declared first, so that it outlives every reader.
  using Key = std::tuple<uint64_t, uint32_t, uint64_t>;  // episode, step, request id
  std::mutex mu;
  std::optional<msg::LatentAction> genuine;  // the server's last reply to arm7, as a template
  std::set<Key> served;                      // what the server answered for arm7
  std::set<msg::Tokens> genuine_tokens, injected_tokens;
  std::vector<msg::Observation> requests;  // arm7's, without their images
  std::map<Key, int> chunks;               // arm7's executed chunks, by the ids they echo
  uint64_t injected = 0;
  uint8_t next_marker = 0;
  Observer observer(Vendor::kCycloneDds, domain);
  transport::Participant& p = observer.participant();
  auto inject =
      p.CreateWriter<msg::LatentAction>(transport::kLatentActionTopic, transport::CommandQos());
  observer.OnReply([&](const msg::LatentAction& a) {
    if (a.embodiment_id != kArm7) return;
    std::lock_guard lock(mu);
    genuine = a;
    served.insert({a.episode_id, a.step, a.request_id});
    genuine_tokens.insert(a.tokens);
  });
  transport::ReaderOptions<msg::Observation> oo;
  oo.on_data = [&](const msg::Observation& o) {
    if (o.embodiment_id != kArm7) return;
    std::lock_guard lock(mu);
    const uint64_t previous = requests.empty() ? 0 : requests.back().request_id;
    msg::Observation copy = o;
    copy.image.clear();
    requests.push_back(std::move(copy));
    if (!genuine) return;
    // Tokens the server never gave this robot, so that executing them shows in its history.
    msg::LatentAction a = *genuine;
    do {
      ++next_marker;
      a.tokens = {uint8_t(next_marker % 16), uint8_t((next_marker / 16) % 16), 15, 15};
    } while (genuine_tokens.count(a.tokens));
    injected_tokens.insert(a.tokens);
    a.model_version = kInjected;
    a.episode_id = o.episode_id;
    auto put = [&](uint32_t embodiment, uint32_t step, uint64_t request_id) {
      a.embodiment_id = embodiment;
      a.step = step;
      a.request_id = request_id;
      if (inject->Write(a).ok()) ++injected;
    };
    if (previous != 0 && previous < o.request_id) put(kArm7, o.step, previous);  // older request
    put(kArm7, o.step + 1, o.request_id);                                        // another step
    put(msg::EmbodimentIdFromName("someone_else"), o.step, o.request_id);        // another robot
  };
  auto requests_reader = p.CreateReader<msg::Observation>(transport::kObservationTopic,
                                                          transport::CommandQos(), std::move(oo));
  transport::ReaderOptions<msg::ActionChunk> co;
  co.on_data = [&](const msg::ActionChunk& c) {
    if (c.embodiment_id != kArm7) return;
    std::lock_guard lock(mu);
    ++chunks[{c.episode_id, c.step, c.request_id}];
  };
  auto chunks_reader = p.CreateReader<msg::ActionChunk>(transport::kActionChunkTopic,
                                                        transport::SensorQos(), std::move(co));
  // The robot first: it waits for a server, and this process's readers and writer match it
  // meanwhile, so that they see (and answer) its first request on.
  auto arm = StartClient("arm7", "fastdds", domain,
                         {"--suite", "spatial", "--tasks", "0", "--trials", "2", "--max-steps",
                          "40", "--clock", "sim"},
                         dir + "/arm7.log");
  ASSERT_TRUE(WaitUntil(60s, [&] {
    return requests_reader->Stats().matched_writers > 0 &&
           chunks_reader->Stats().matched_writers > 0 && inject->MatchedReaders() > 0;
  })) << ReadFile(dir + "/arm7.log");
  auto server = StartServer("cyclonedds", domain, dir + "/server.log");
  EXPECT_TRUE(WaitUntil(150s, [&] { return observer.Ends(kArm7) == 2; }))
      << observer.Summary() << "\n"
      << ReadFile(dir + "/arm7.log") << ReadFile(dir + "/server.log");
  EXPECT_EQ(arm.Wait(60s), 0) << ReadFile(dir + "/arm7.log");
  std::this_thread::sleep_for(300ms);  // the last chunks
  std::lock_guard lock(mu);
  EXPECT_GE(injected, 40u);
  // Counted: the same robot's injected replies are stale.
  float stale = 0;
  for (const msg::EpisodeEvent& e : observer.EndEvents(kArm7)) stale += Metric(e, "stale_replies");
  EXPECT_GT(stale, 0) << ReadFile(dir + "/arm7.log");
  // Never executed: every chunk answers a request the server answered, once.
  EXPECT_GT(chunks.size(), 10u);
  for (const auto& [key, n] : chunks) {
    const auto& [episode, step, request_id] = key;
    EXPECT_TRUE(served.count(key)) << "executed a reply the server never sent: episode " << episode
                                   << " step " << step << " request " << request_id;
    EXPECT_EQ(n, 1) << "executed two replies for step " << step << " request " << request_id;
  }
  // ... and the tokens the robot reports as executed are always the server's.
  int with_history = 0;
  for (const msg::Observation& o : requests) {
    if (!o.has_history) continue;
    ++with_history;
    EXPECT_FALSE(injected_tokens.count(o.history_tokens) && !genuine_tokens.count(o.history_tokens))
        << "step " << o.step << " request " << o.request_id << " reports injected tokens";
  }
  EXPECT_GT(with_history, 10);
  server.Signal(SIGTERM);
  EXPECT_EQ(server.Wait(30s), 0);
}

// Observations that anyact's validation rejects, written with validation off (a history token
// out of range, a raw image of the wrong size): the server counts them as rejected, never answers
// them, and keeps serving the robots next to them.
TEST(FaultsTest, InvalidObservationsAreRejectedAndCounted) {
  const uint32_t domain = testing::TestDomain(73);
  const std::string dir = CaseDir("invalid_observations");
  Observer observer(Vendor::kFastDds, domain);
  const uint32_t intruder = msg::EmbodimentIdFromName("intruder");
  auto server = StartServer("cyclonedds", domain, dir + "/server.log");
  auto arm = StartClient("arm6", "fastdds", domain,
                         {"--suite", "goal", "--tasks", "1", "--trials", "2", "--max-steps", "110"},
                         dir + "/arm6.log");
  auto nav = StartClient(
      "planar_nav", "cyclonedds", domain,
      {"--nav", "val_unseen", "--nav-scale", "0.01", "--trials", "8", "--max-steps", "25"},
      dir + "/nav.log");
  auto bad = observer.participant().CreateWriter<msg::Observation>(
      transport::kObservationTopic, transport::CommandQos(), {.validate = false});
  ASSERT_TRUE(
      WaitUntil(120s, [&] { return observer.Replies(kArm6) >= 2 && observer.Replies(kNav) >= 2; }))
      << observer.Summary() << ReadFile(dir + "/server.log");
  // A reader can drop what a new writer of the other vendor sends before their handshake is
  // through: the server answering a valid probe from this writer shows that it is.
  const uint32_t probe = msg::EmbodimentIdFromName("intruder_probe");
  ASSERT_TRUE(WaitUntil(60s, [&, n = uint32_t{0}]() mutable {
    msg::Observation o = testing::SampleObservation(probe, n);
    o.request_id = 1000 + n++;
    EXPECT_TRUE(bad->Write(o).ok());
    return WaitUntil(500ms, [&] { return observer.Replies(probe) > 0; });
  })) << observer.Summary();
  constexpr int kBad = 20;
  for (int i = 0; i < kBad; ++i) {
    msg::Observation o = testing::SampleObservation(intruder, static_cast<uint32_t>(i));
    o.request_id = 5000 + i;
    if (i % 2 == 0) {
      o.history_tokens[1] = static_cast<uint8_t>(msg::kNumCodes + i);  // not a token id
    } else {
      o.image.pop_back();  // 16 x 8 x 3 expected
    }
    ASSERT_TRUE(bad->Write(o).ok());
    std::this_thread::sleep_for(50ms);
  }
  const uint64_t replies = observer.Replies(kArm6) + observer.Replies(kNav);
  EXPECT_TRUE(WaitUntil(30s, [&] { return observer.Rejected() >= kBad; })) << observer.Summary();
  EXPECT_TRUE(
      WaitUntil(150s, [&] { return observer.Ends(kArm6) == 2 && observer.Ends(kNav) == 8; }))
      << observer.Summary() << "\n"
      << ReadFile(dir + "/arm6.log") << ReadFile(dir + "/nav.log") << ReadFile(dir + "/server.log");
  EXPECT_EQ(arm.Wait(60s), 0) << ReadFile(dir + "/arm6.log");
  EXPECT_EQ(nav.Wait(60s), 0) << ReadFile(dir + "/nav.log");
  // Served after the bad ones, never answered them, still up.
  EXPECT_GT(observer.Replies(kArm6) + observer.Replies(kNav), replies);
  EXPECT_EQ(observer.Replies(intruder), 0u);
  ASSERT_TRUE(server.Running()) << ReadFile(dir + "/server.log");
  server.Signal(SIGTERM);
  EXPECT_EQ(server.Wait(30s), 0);
  const std::string log = ReadFile(dir + "/server.log");
  EXPECT_NE(log.find("rejected a sample"), std::string::npos) << log;
  EXPECT_EQ(TransportRejected(dir + "/server.log").value_or(0), uint64_t{kBad}) << log;
}

// Bytes that Fast CDR cannot read, from a raw Fast DDS peer (a boolean byte of 2; a sequence
// longer than the payload): a Fast DDS server used to abort on the first. It must reject and
// count each one exactly once, answer none, and keep serving the robots.
TEST(FaultsTest, RawMalformedObservationsDoNotKillAFastDdsServer) {
  const uint32_t domain = testing::TestDomain(74);
  const std::string dir = CaseDir("raw_malformed");
  Observer observer(Vendor::kCycloneDds, domain);
  const uint32_t raw_peer = msg::EmbodimentIdFromName("raw_observation_peer");
  auto server = StartServer("fastdds", domain, dir + "/server.log");
  auto arm =
      StartClient("arm7", "cyclonedds", domain,
                  {"--suite", "spatial", "--tasks", "0", "--trials", "3", "--max-steps", "110"},
                  dir + "/arm7.log");
  auto nav = StartClient(
      "planar_nav", "fastdds", domain,
      {"--nav", "val_unseen", "--nav-scale", "0.01", "--trials", "8", "--max-steps", "25"},
      dir + "/nav.log");
  ASSERT_TRUE(
      WaitUntil(120s, [&] { return observer.Replies(kArm7) >= 2 && observer.Replies(kNav) >= 2; }))
      << observer.Summary() << ReadFile(dir + "/server.log");
  // 10 with a bad boolean, 10 with a bad sequence length, 10 with a text beyond its bound (which
  // Fast DDS cuts to the bound), then 30 back to back, 2 bad in 3.
  const std::pair<const char*, int> runs[] = {
      {"bool2", 10}, {"seqlen", 10}, {"longtext", 10}, {"mixed", 30}};
  constexpr int kBad = 10 + 10 + 10 + 20;
  for (const auto& [mode, count] : runs) {
    const std::string out = dir + "/peer_" + mode + ".log";
    auto peer = core::Subprocess::Start(
        {ANYACT_RAW_PEER, mode, std::to_string(domain), std::to_string(count)}, out);
    EXPECT_EQ(peer.Wait(90s), 0) << ReadFile(out);
    EXPECT_TRUE(LogHas(out, "raw peer: sent " + std::to_string(count))) << ReadFile(out);
    ASSERT_TRUE(server.Running()) << "the server died on " << mode << ":\n"
                                  << ReadFile(dir + "/server.log");
  }
  const uint64_t replies = observer.Replies(kArm7) + observer.Replies(kNav);
  EXPECT_TRUE(WaitUntil(30s, [&] { return observer.Rejected() >= kBad; })) << observer.Summary();
  EXPECT_TRUE(
      WaitUntil(150s, [&] { return observer.Ends(kArm7) == 3 && observer.Ends(kNav) == 8; }))
      << observer.Summary() << "\n"
      << ReadFile(dir + "/arm7.log") << ReadFile(dir + "/nav.log") << ReadFile(dir + "/server.log");
  EXPECT_EQ(arm.Wait(60s), 0) << ReadFile(dir + "/arm7.log");
  EXPECT_EQ(nav.Wait(60s), 0) << ReadFile(dir + "/nav.log");
  EXPECT_GT(observer.Replies(kArm7) + observer.Replies(kNav), replies) << "served after them";
  // No malformed sample was answered: the mixed run's sample i came as robot raw_peer + i, and
  // every third one (i % 3 == 0) was well formed.
  EXPECT_EQ(observer.Replies(raw_peer), 1u);  // mixed sample 0; bool2, seqlen, longtext: none
  for (uint32_t i = 1; i < 30; ++i)
    EXPECT_EQ(observer.Replies(raw_peer + i), i % 3 == 0 ? 1u : 0u) << "mixed sample " << i;
  ASSERT_TRUE(server.Running()) << ReadFile(dir + "/server.log");
  server.Signal(SIGTERM);
  EXPECT_EQ(server.Wait(30s), 0);
  const std::string log = ReadFile(dir + "/server.log");
  EXPECT_NE(log.find("malformed CDR"), std::string::npos) << log;
  // Each bad sample counted once, no good one among them.
  EXPECT_EQ(TransportRejected(dir + "/server.log").value_or(0), uint64_t{kBad}) << log;
}

// Cyclone drops what it cannot deserialize before any reader sees it and only logs it; the
// server must still count each of those samples as rejected, answer none, and keep serving.
TEST(FaultsTest, SamplesCycloneDropsAreCountedByACycloneServer) {
  const uint32_t domain = testing::TestDomain(76);
  const std::string dir = CaseDir("raw_cyclone");
  Observer observer(Vendor::kFastDds, domain);
  const uint32_t raw_peer = msg::EmbodimentIdFromName("raw_observation_peer");
  const uint32_t probe = msg::EmbodimentIdFromName("raw_observation_peer_probe");
  auto server = StartServer("cyclonedds", domain, dir + "/server.log");
  // Replies are volatile: the observer must have matched the server before any is sent.
  ASSERT_TRUE(WaitUntil(60s, [&] { return observer.SeenServers() >= 1; }))
      << ReadFile(dir + "/server.log");
  const std::pair<const char*, int> runs[] = {{"bool2", 5}, {"longtext", 5}, {"good", 3}};
  for (const auto& [mode, count] : runs) {
    const std::string out = dir + "/peer_" + mode + ".log";
    auto peer = core::Subprocess::Start(
        {ANYACT_RAW_PEER, mode, std::to_string(domain), std::to_string(count)}, out);
    EXPECT_EQ(peer.Wait(90s), 0) << ReadFile(out);
    ASSERT_TRUE(server.Running()) << "the server died on " << mode << ":\n"
                                  << ReadFile(dir + "/server.log");
  }
  // The good run's samples are steps 0..2 of one robot: the last one is answered at least.
  EXPECT_TRUE(WaitUntil(30s, [&] { return observer.Replies(raw_peer) >= 1; }))
      << observer.Summary() << ReadFile(dir + "/server.log");
  EXPECT_GE(observer.Replies(probe), 1u);
  server.Signal(SIGTERM);
  EXPECT_EQ(server.Wait(30s), 0);
  const std::string log = ReadFile(dir + "/server.log");
  EXPECT_NE(log.find("dropped by Cyclone"), std::string::npos) << log;
  EXPECT_EQ(TransportRejected(dir + "/server.log").value_or(0), uint64_t{5 + 5}) << log;
}

}  // namespace
}  // namespace anyact::tools
