// anyact echo TOPIC: print a topic's samples live, one line each (like `ros2 topic echo`).

#include <atomic>
#include <cstdio>
#include <memory>

#include "core/error.h"
#include "tools/dds_options.h"
#include "tools/stop_signals.h"
#include "tools/verbs.h"
#include "transport/describe.h"
#include "transport/transport.h"

namespace anyact::tools {
namespace {

struct EchoOptions {
  DdsOptions dds;
  std::string topic;
  std::string type;
  std::string qos;
  int count = 0;
  double timeout_s = 0;
};

std::atomic<bool>& g_stop = StopFlag();

template <typename T>
int EchoAs(const EchoOptions& o) {
  using namespace transport;
  auto participant = Participant::Create(ToConfig(o.dds, "anyact-echo"));
  std::atomic<int> seen{0};
  ReaderOptions<T> ro;
  ro.on_data = [&](const T& m) {
    std::printf("%s\n", msg::Describe(m).c_str());
    std::fflush(stdout);
    ++seen;
  };
  const Qos qos = o.qos.empty() ? TopicOf<T>::Profile() : QosByName(o.qos);
  auto reader = participant->CreateReader<T>(o.topic, qos, std::move(ro));
  std::fprintf(stderr, "echo: %s (%s) on %s domain %u, qos %s\n", o.topic.c_str(),
               msg::WireTypeName<T>(), o.dds.vendor.c_str(), o.dds.domain, qos.name.c_str());
  const int64_t start = core::SteadyNs();
  const int64_t end = o.timeout_s > 0 ? start + int64_t(o.timeout_s * 1e9) : INT64_MAX;
  bool hinted = false;
  while (!g_stop && (o.count == 0 || seen < o.count) && core::SteadyNs() < end) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    // Discovery takes well under 3 s here; a writer of another QoS never matches and says nothing.
    if (!hinted && reader->Stats().matched_writers == 0 &&
        core::SteadyNs() - start > 3'000'000'000) {
      hinted = true;
      std::fprintf(
          stderr,
          "echo: no writer matched in 3 s. If one is running, its QoS may not match "
          "%s: try --qos command, status, event, sensor or stream%s\n",
          qos.name.c_str(),
          o.qos.empty() && TopicOf<T>::kName != o.topic ? " (this is not a standard topic)" : "");
    }
  }
  const ReaderStats s = reader->Stats();
  std::fprintf(stderr, "echo: received %llu, rejected %llu, alive writers %d\n",
               static_cast<unsigned long long>(s.received),
               static_cast<unsigned long long>(s.rejected), s.alive_writers);
  return (o.count > 0 && seen < o.count) ? 1 : 0;
}

// The message type of a standard topic, or of --type; names compare as written in the IDL.
int Dispatch(const EchoOptions& o) {
  std::string type = o.type;
#define ANYACT_TOPIC_TYPE(T) \
  if (type.empty() && o.topic == transport::TopicOf<msg::T>::kName) type = #T;
  ANYACT_WIRE_TYPES(ANYACT_TOPIC_TYPE)
#undef ANYACT_TOPIC_TYPE
#define ANYACT_ECHO_TYPE(T) \
  if (type == #T) return EchoAs<msg::T>(o);
  ANYACT_WIRE_TYPES(ANYACT_ECHO_TYPE)
#undef ANYACT_ECHO_TYPE
  throw core::ConfigError("echo", o.type.empty() ? "topic" : "--type",
                          o.type.empty() ? o.topic : o.type,
                          "not a standard topic; give --type Observation|LatentAction|"
                          "EmbodimentInfo|ServerStatus|EpisodeEvent|ActionChunk|Ping");
}

}  // namespace

void RegisterEcho(CLI::App& app) {
  auto* sub = app.add_subcommand("echo", "Print the samples of a topic live, one line each");
  auto o = std::make_shared<EchoOptions>();
  sub->add_option("topic", o->topic, "topic name, e.g. anyact/v1/observation")->required();
  sub->add_option("--type", o->type, "message type, for a topic that is not a standard one");
  sub->add_option("--qos", o->qos, "QoS profile (default: the topic's own)");
  sub->add_option("--count", o->count, "exit after this many samples (0: run until Ctrl-C)")
      ->check(CLI::Range(0, 2147483647));
  sub->add_option("--timeout", o->timeout_s, "exit after this many seconds (0: no limit)")
      ->check(CLI::Range(0.0, 1e9));
  AddDdsOptions(sub, &o->dds);
  SetAction(sub, [o] {
    StopOnSignals();
    return Dispatch(*o);
  });
}

}  // namespace anyact::tools
