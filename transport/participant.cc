#include <fmt/format.h>

#include "core/error.h"
#include "transport/transport.h"

namespace anyact::transport {

Vendor ParseVendor(std::string_view text) {
  if (text == "fastdds") return Vendor::kFastDds;
  if (text == "cyclonedds") return Vendor::kCycloneDds;
  throw core::ConfigError("dds", "vendor", std::string(text), "expected fastdds or cyclonedds");
}

std::string_view VendorName(Vendor vendor) {
  return vendor == Vendor::kFastDds ? "fastdds" : "cyclonedds";
}

Discovery ParseDiscovery(std::string_view text) {
  if (text == "loopback") return Discovery::kLoopback;
  if (text == "network") return Discovery::kNetwork;
  throw core::ConfigError("dds", "discovery", std::string(text), "expected loopback or network");
}

void Validate(const ParticipantConfig& config) {
  if (config.domain_id > kMaxDomainId) {
    throw core::ConfigError("dds", "domain_id", std::to_string(config.domain_id),
                            "must be in 0..229");
  }
  if (!(config.test_loss >= 0.0 && config.test_loss < 1.0)) {
    throw core::ConfigError("dds", "test_loss", fmt::format("{}", config.test_loss),
                            "must be in [0, 1)");
  }
}

std::unique_ptr<Participant> Participant::Create(const ParticipantConfig& config) {
  Validate(config);
  auto backend = config.vendor == Vendor::kFastDds ? detail::MakeFastDdsParticipant(config)
                                                   : detail::MakeCycloneDdsParticipant(config);
  return std::unique_ptr<Participant>(new Participant(config, std::move(backend)));
}

}  // namespace anyact::transport
