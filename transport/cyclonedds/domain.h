#pragma once
// Cyclone DDS domain configuration: discovery mode, message sizes, heartbeat, loss injection.

#include <string>

#include "transport/participant_config.h"

namespace anyact::transport::cyclone {

// The XML configuration of a domain for this participant config.
std::string DomainXml(const ParticipantConfig& config);
// Creates the process's dds domain for config.domain_id once; the first config sets it.
// Throws core::RuntimeError if Cyclone refuses it.
void EnsureDomain(const ParticipantConfig& config);

}  // namespace anyact::transport::cyclone
