#pragma once
// The DDS options every `anyact` verb shares: --dds, --domain, --discovery, and --dds-loss (fault
// injection).

#include <string>

#include <CLI/CLI.hpp>

#include "transport/participant_config.h"

namespace anyact::tools {

struct DdsOptions {
  std::string vendor = "cyclonedds";
  uint32_t domain = 0;
  std::string discovery = "loopback";
  double loss = 0;  // share of the datagrams this process sends that are dropped (fault injection)
};

inline void AddDdsOptions(CLI::App* app, DdsOptions* o) {
  app->add_option("--dds", o->vendor, "DDS vendor: fastdds or cyclonedds")
      ->envname("ANYACT_DDS")
      ->capture_default_str()
      ->check(CLI::IsMember({"fastdds", "cyclonedds"}));
  app->add_option("--domain", o->domain, "DDS domain id (0..229)")
      ->envname("ANYACT_DOMAIN")
      ->capture_default_str()
      ->check(CLI::Range(0, 229));
  app->add_option("--discovery", o->discovery,
                  "loopback (unicast on 127.0.0.1) or network (multicast on the interfaces)")
      ->envname("ANYACT_DISCOVERY")
      ->capture_default_str()
      ->check(CLI::IsMember({"loopback", "network"}));
  app->add_option("--dds-loss", o->loss,
                  "fault injection: drop this share of the datagrams the process sends (0 to 0.9)")
      ->envname("ANYACT_DDS_LOSS")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 0.9));
}

inline transport::ParticipantConfig ToConfig(const DdsOptions& o, const std::string& name) {
  transport::ParticipantConfig c;
  c.vendor = transport::ParseVendor(o.vendor);
  c.domain_id = o.domain;
  c.discovery = transport::ParseDiscovery(o.discovery);
  c.name = name;
  c.test_loss = o.loss;
  return c;
}

}  // namespace anyact::tools
