#pragma once
// The interface each DDS vendor implements. Internal to transport/: users see transport.h only.

#include <chrono>
#include <memory>
#include <string>

#include "core/status.h"
#include "transport/messages.h"
#include "transport/participant_config.h"
#include "transport/qos.h"
#include "transport/reader_core.h"

namespace anyact::transport::detail {

template <typename T>
struct Tag {};

template <typename T>
class WriterBackend {
 public:
  virtual ~WriterBackend() = default;
  // The sample is already validated; returns the vendor's failure, if any.
  virtual core::Status Write(const T& sample) = 0;
  virtual int MatchedReaders() const = 0;
  // Blocks until every matched reliable reader acknowledged every sample written, or the timeout;
  // true when they all did (at once when none is matched).
  virtual bool WaitForAcknowledgments(std::chrono::nanoseconds timeout) = 0;
};

// A reader delivers into its ReaderCore from the vendor's threads until it is destroyed.
class ReaderBackend {
 public:
  virtual ~ReaderBackend() = default;
};

class ParticipantBackend {
 public:
  virtual ~ParticipantBackend() = default;
#define ANYACT_BACKEND_METHODS(T)                                                                  \
  virtual std::unique_ptr<WriterBackend<msg::T>> MakeWriter(Tag<msg::T>, const std::string& topic, \
                                                            const Qos& qos) = 0;                   \
  virtual std::unique_ptr<ReaderBackend> MakeReader(Tag<msg::T>, const std::string& topic,         \
                                                    const Qos& qos,                                \
                                                    std::shared_ptr<ReaderCore<msg::T>> core) = 0;
  ANYACT_WIRE_TYPES(ANYACT_BACKEND_METHODS)
#undef ANYACT_BACKEND_METHODS
};

// Each throws core::RuntimeError when the vendor cannot create the participant.
std::shared_ptr<ParticipantBackend> MakeFastDdsParticipant(const ParticipantConfig& config);
std::shared_ptr<ParticipantBackend> MakeCycloneDdsParticipant(const ParticipantConfig& config);

}  // namespace anyact::transport::detail
