// anyact bench liveliness: how long after a writer's process is killed its readers see it not
// alive, for every vendor pair. This is the time a robot or server takes to notice a dead peer;
// the tests assert only that it is noticed.

#include <signal.h>

#include <cstdio>
#include <thread>

#include <fmt/format.h>

#include "core/error.h"
#include "core/stats.h"
#include "core/subprocess.h"
#include "tools/transport_round_trips.h"
#include "tools/verbs.h"
#include "transport/transport.h"

namespace anyact::tools {
namespace {

using namespace std::chrono_literals;
using transport::Vendor;

constexpr char kTopic[] = "bench/alive";
constexpr int kPairs = 4;

struct LivelinessOptions {
  int kills = 5;
  uint32_t domain = 200;  // the first of kPairs consecutive domains
  std::string role;       // internal: the writer side
  std::string vendor;
};

// The writer side: one sample once a reader matched, then alive until killed.
int RunWriter(const LivelinessOptions& o) {
  auto p =
      transport::Participant::Create(BenchParticipant(transport::ParseVendor(o.vendor), o.domain));
  auto writer = p->CreateWriter<msg::Ping>(kTopic, transport::StreamQos());
  if (writer->WaitForReaders(1, 60s)) (void)writer->Write(msg::Ping{});
  for (;;) std::this_thread::sleep_for(1h);
}

template <typename Done>
bool WaitFor(Done done, core::Duration limit) {
  const auto end = std::chrono::steady_clock::now() + limit;
  while (!done()) {
    if (std::chrono::steady_clock::now() > end) return false;
    std::this_thread::sleep_for(1ms);
  }
  return true;
}

struct Row {
  std::string pair;
  std::vector<double> ms;  // kill to not-alive, one per kill that was seen
  int missed = 0;          // kills not seen within the guard
};

Row MeasurePair(Vendor writer, Vendor reader, uint32_t domain, const LivelinessOptions& o) {
  Row row{fmt::format("{} -> {}", transport::VendorName(writer), transport::VendorName(reader))};
  auto p = transport::Participant::Create(BenchParticipant(reader, domain));
  auto r = p->CreateReader<msg::Ping>(kTopic, transport::StreamQos());
  for (int k = 0; k < o.kills; ++k) {
    auto child = core::Subprocess::Start(
        {core::SelfExecutable(), "bench", "liveliness", "--role", "writer", "--vendor",
         std::string(transport::VendorName(writer)), "--domain", std::to_string(domain)});
    if (!WaitFor([&] { return r->Stats().alive_writers == 1; }, 30s)) {
      ++row.missed;
      continue;
    }
    child.Signal(SIGKILL);
    const int64_t killed = core::SteadyNs();
    if (WaitFor([&] { return r->Stats().alive_writers == 0; }, 20s)) {
      row.ms.push_back(static_cast<double>(core::SteadyNs() - killed) / 1e6);
    } else {
      ++row.missed;
    }
    // The dead writer must also be unmatched before the next one, or alive counts would mix.
    WaitFor([&] { return r->Stats().matched_writers == 0; }, 30s);
  }
  return row;
}

int RunLiveliness(const LivelinessOptions& o) {
  if (o.role == "writer") return RunWriter(o);
  if (o.domain + kPairs - 1 > transport::kMaxDomainId) {
    throw core::ConfigError("bench liveliness", "--domain", std::to_string(o.domain),
                            fmt::format("uses {} domains from it, so it must be at most {}", kPairs,
                                        transport::kMaxDomainId - kPairs + 1));
  }
  const Vendor kVendors[] = {Vendor::kFastDds, Vendor::kCycloneDds};
  std::vector<Row> rows;
  uint32_t domain = o.domain;
  for (Vendor w : kVendors) {
    for (Vendor r : kVendors) {
      fmt::print(stderr, "bench liveliness: {} -> {}\n", transport::VendorName(w),
                 transport::VendorName(r));
      rows.push_back(MeasurePair(w, r, domain++, o));
    }
  }
  const double lease =
      std::chrono::duration<double, std::milli>(transport::StreamQos().liveliness_lease).count();
  std::printf(
      "\na killed writer seen not alive, %d kills per pair, lease %.0f ms, milliseconds\n\n",
      o.kills, lease);
  std::printf("| %-28s | %6s | %8s | %8s | %8s | %11s |\n", "writer -> reader", "seen", "p50",
              "p99", "max", "p50 / lease");
  std::printf("|%s|%s|%s|%s|%s|%s|\n", std::string(30, '-').c_str(), std::string(8, '-').c_str(),
              std::string(10, '-').c_str(), std::string(10, '-').c_str(),
              std::string(10, '-').c_str(), std::string(13, '-').c_str());
  for (const Row& r : rows) {
    if (r.ms.empty()) {
      std::printf("| %-28s | %2zu / %d | %8s | %8s | %8s | %11s |\n", r.pair.c_str(), r.ms.size(),
                  o.kills, "-", "-", "-", "-");
      continue;
    }
    const double p50 = core::Percentile(r.ms, 50);
    std::printf("| %-28s | %2zu / %d | %8.0f | %8.0f | %8.0f | %10.2fx |\n", r.pair.c_str(),
                r.ms.size(), o.kills, p50, core::Percentile(r.ms, 99), core::Percentile(r.ms, 100),
                p50 / lease);
  }
  return 0;
}

}  // namespace

void RegisterBenchLiveliness(CLI::App* bench) {
  auto* sub = bench->add_subcommand(
      "liveliness", "How soon a killed writer is seen not alive, for every DDS vendor pair");
  auto o = std::make_shared<LivelinessOptions>();
  sub->add_option("--kills", o->kills, "writers killed per vendor pair")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000));
  sub->add_option("--domain", o->domain, "first of the 4 DDS domain ids used (one per pair)")
      ->capture_default_str()
      ->check(CLI::Range(0, 229));
  sub->add_option("--role", o->role)->group("");  // internal: the writer processes
  sub->add_option("--vendor", o->vendor)->group("");
  SetAction(sub, [o] { return RunLiveliness(*o); });
}

}  // namespace anyact::tools
