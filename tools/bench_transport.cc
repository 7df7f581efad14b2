// anyact bench transport: round-trip latency through anyact's transport for every vendor pair,
// beside a bare UDP ping-pong and a bare Cyclone DDS C ping-pong of the same payload, all
// measured in this run. Each pong side is its own process.

#include <condition_variable>
#include <cstdio>
#include <mutex>
#include <thread>

#include <fmt/format.h>

#include "core/error.h"
#include "core/stats.h"
#include "core/subprocess.h"
#include "tools/dds_options.h"
#include "tools/transport_round_trips.h"
#include "tools/udp_pingpong.h"
#include "tools/verbs.h"
#include "transport/raw_cyclone_pingpong.h"
#include "transport/transport.h"

namespace anyact::tools {
namespace {

using namespace std::chrono_literals;
using transport::Vendor;

struct BenchOptions {
  int samples = 2000;
  int warmup = 200;
  std::vector<size_t> payloads = {100, 64000};
  uint32_t domain = 200;  // the first of the domains this bench uses
  std::vector<std::string> vendors = {"fastdds", "cyclonedds"};  // paired both ways
  std::string discovery = "loopback";                            // of the anyact rows
  std::string role;                                              // internal: the pong side
  std::string vendor;
};

transport::Qos BenchQos() {
  transport::Qos q = transport::CommandQos();
  q.name = "bench";
  q.depth = 1;
  return q;
}

// The pong side of the anyact ping-pong: replies from the listener thread, as a server would.
int RunPong(const BenchOptions& o) {
  auto p = transport::Participant::Create(BenchParticipant(
      transport::ParseVendor(o.vendor), o.domain, transport::ParseDiscovery(o.discovery)));
  auto writer = p->CreateWriter<msg::Ping>(transport::kPongTopic, BenchQos());
  transport::ReaderOptions<msg::Ping> ro;
  ro.on_data = [&](const msg::Ping& m) { (void)writer->Write(m); };
  auto reader = p->CreateReader<msg::Ping>(transport::kPingTopic, BenchQos(), std::move(ro));
  for (;;) std::this_thread::sleep_for(1h);
}

std::vector<double> RawCyclone(uint32_t domain, size_t payload, const BenchOptions& o) {
  auto child = core::Subprocess::Start({core::SelfExecutable(), "bench", "transport", "--role",
                                        "raw-pong", "--domain", std::to_string(domain)});
  return transport::RawCycloneRoundTrips(domain, payload, o.samples, o.warmup);
}

struct Row {
  std::string path;
  size_t payload;
  std::vector<double> rtts;
};

int RunBench(const BenchOptions& o) {
  if (o.role == "pong") return RunPong(o);
  if (o.role == "raw-pong") {
    transport::RunRawCyclonePong(o.domain);
    return 0;
  }
  for (size_t payload : o.payloads) {
    if (payload == 0 || payload > 65507) {
      throw core::ConfigError("bench transport", "--payloads", std::to_string(payload),
                              "must be in 1..65507 (one UDP datagram, for the UDP baseline)");
    }
  }
  std::vector<Vendor> vendors;
  for (const std::string& v : o.vendors) vendors.push_back(transport::ParseVendor(v));
  const transport::Discovery discovery = transport::ParseDiscovery(o.discovery);
  // Every row has a domain of its own: the raw Cyclone row and one per vendor pair, per payload.
  const size_t used = o.payloads.size() * (1 + vendors.size() * vendors.size());
  if (o.domain + used - 1 > transport::kMaxDomainId) {
    throw core::ConfigError(
        "bench transport", "--domain", std::to_string(o.domain),
        fmt::format("this run uses {} domains from it, so it must be at most {}", used,
                    transport::kMaxDomainId + 1 - used));
  }
  std::vector<Row> rows;
  uint32_t domain = o.domain;
  for (size_t payload : o.payloads) {
    std::fprintf(stderr, "bench transport: %zu B: udp", payload);
    rows.push_back({"bare UDP", payload, UdpRoundTrips(payload, o.samples, o.warmup)});
    std::fprintf(stderr, ", raw cyclone");
    rows.push_back({"bare Cyclone C", payload, RawCyclone(domain++, payload, o)});
    for (Vendor a : vendors) {
      for (Vendor b : vendors) {
        const std::string name =
            fmt::format("anyact {} -> {}", transport::VendorName(a), transport::VendorName(b));
        std::fprintf(stderr, ", %s", name.c_str());
        rows.push_back({name, payload,
                        AnyactRoundTrips(a, b, domain++, payload, o.samples, o.warmup, discovery)});
      }
    }
    std::fprintf(stderr, "\n");
  }
  std::printf("\nround trip on loopback, %d samples each (after %d warm-up), microseconds\n\n",
              o.samples, o.warmup);
  std::printf("| %-32s | %8s | %8s | %8s | %6s | %10s | %13s |\n", "path", "payload", "p50", "p99",
              "lost", "p50 / UDP", "p50 / Cyclone");
  std::printf("|%s|%s|%s|%s|%s|%s|%s|\n", std::string(34, '-').c_str(),
              std::string(10, '-').c_str(), std::string(10, '-').c_str(),
              std::string(10, '-').c_str(), std::string(8, '-').c_str(),
              std::string(12, '-').c_str(), std::string(15, '-').c_str());
  double udp = 0, raw = 0;
  for (const Row& r : rows) {
    const double p50 = core::Percentile(r.rtts, 50), p99 = core::Percentile(r.rtts, 99);
    if (r.path == "bare UDP") udp = p50;
    if (r.path == "bare Cyclone C") raw = p50;
    const std::string vs_raw = r.path == "bare UDP" ? "-" : fmt::format("{:.2f}x", p50 / raw);
    std::printf("| %-32s | %8zu | %8.1f | %8.1f | %6d | %9.2fx | %13s |\n", r.path.c_str(),
                r.payload, p50, p99, o.samples - static_cast<int>(r.rtts.size()), p50 / udp,
                vs_raw.c_str());
  }
  return 0;
}

}  // namespace

std::vector<double> AnyactRoundTrips(Vendor ping, Vendor pong, uint32_t domain, size_t payload,
                                     int samples, int warmup, transport::Discovery discovery) {
  const std::string discovery_name =
      discovery == transport::Discovery::kNetwork ? "network" : "loopback";
  auto child =
      core::Subprocess::Start({core::SelfExecutable(), "bench", "transport", "--role", "pong",
                               "--vendor", std::string(transport::VendorName(pong)), "--domain",
                               std::to_string(domain), "--discovery", discovery_name});
  auto p = transport::Participant::Create(BenchParticipant(ping, domain, discovery));
  std::mutex mu;
  std::condition_variable cv;
  uint64_t last = UINT64_MAX;
  transport::ReaderOptions<msg::Ping> ro;
  ro.on_data = [&](const msg::Ping& m) {
    std::lock_guard lock(mu);
    last = m.seq;
    cv.notify_one();
  };
  auto reader = p->CreateReader<msg::Ping>(transport::kPongTopic, BenchQos(), std::move(ro));
  auto writer = p->CreateWriter<msg::Ping>(transport::kPingTopic, BenchQos());
  std::vector<double> rtts;
  if (!writer->WaitForReaders(1, 20s)) return rtts;
  for (int i = 0; i < 2000 && reader->Stats().matched_writers < 1; ++i) {
    std::this_thread::sleep_for(10ms);
  }
  msg::Ping ping_msg;
  ping_msg.sender_id = 1;
  ping_msg.payload.assign(payload, 0x5a);
  for (int i = 0; i < warmup + samples; ++i) {
    ping_msg.seq = static_cast<uint64_t>(i);
    const int64_t t0 = core::SteadyNs();
    if (!writer->Write(ping_msg).ok()) continue;
    std::unique_lock lock(mu);
    if (!cv.wait_for(lock, 2s, [&] { return last == ping_msg.seq; })) continue;
    if (i >= warmup) rtts.push_back(static_cast<double>(core::SteadyNs() - t0) / 1e3);
  }
  return rtts;
}

void RegisterBench(CLI::App& app) {
  auto* bench = app.add_subcommand("bench", "Benchmarks that print tables");
  bench->require_subcommand(1);
  auto* sub = bench->add_subcommand(
      "transport", "Round-trip latency for every DDS vendor pair beside bare UDP and Cyclone");
  auto o = std::make_shared<BenchOptions>();
  sub->add_option("--samples", o->samples, "round trips per row")
      ->capture_default_str()
      ->check(CLI::Range(1, 10000000));
  sub->add_option("--warmup", o->warmup, "round trips before measuring")
      ->capture_default_str()
      ->check(CLI::Range(0, 10000000));
  sub->add_option("--payloads", o->payloads, "payload sizes in bytes (at most 65507)")
      ->capture_default_str()
      ->check(CLI::Range(1, 65507));
  sub->add_option("--domain", o->domain, "first DDS domain id used (one per row)")
      ->capture_default_str()
      ->check(CLI::Range(0, 229));
  sub->add_option("--dds", o->vendors, "DDS vendors, each paired with each: fastdds, cyclonedds")
      ->capture_default_str()
      ->check(CLI::IsMember({"fastdds", "cyclonedds"}));
  sub->add_option("--discovery", o->discovery,
                  "anyact rows: loopback (unicast on 127.0.0.1) or network (multicast)")
      ->capture_default_str();
  sub->add_option("--role", o->role)->group("");  // internal: the pong processes
  sub->add_option("--vendor", o->vendor)->group("");
  SetAction(sub, [o] { return RunBench(*o); });
  RegisterBenchE2e(bench);
  RegisterBenchLiveliness(bench);
}

}  // namespace anyact::tools
