#pragma once
// anyact's publish/subscribe API: one participant per process, typed writers and readers over
// the project's own message structs, the DDS vendor chosen at run time. No vendor header or type
// appears here.
//
//   ParticipantConfig cfg{.vendor = ParseVendor("cyclonedds"), .domain_id = 7};
//   auto participant = Participant::Create(cfg);
//   auto writer = participant->CreateWriter<msg::Observation>(kObservationTopic, CommandQos());
//   auto reader = participant->CreateReader<msg::LatentAction>(kLatentActionTopic, CommandQos());
//   if (core::Status s = writer->Write(obs); !s.ok()) { ... }   // invalid samples never leave
//   if (reader->Wait(100ms)) reader->Take(&replies);
//
// Writers and readers keep their participant's vendor state alive; destroy them in any order.

#include <chrono>
#include <functional>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "core/status.h"
#include "transport/backend.h"
#include "transport/messages.h"
#include "transport/participant_config.h"
#include "transport/qos.h"
#include "transport/reader_core.h"
#include "transport/topics.h"
#include "transport/validate.h"

namespace anyact::transport {

struct WriterOptions {
  // Fault injection for tests only: lets an invalid sample reach the wire so that the receiving
  // side's rejection can be tested. Production code never turns this off.
  bool validate = true;
};

template <typename T>
struct ReaderOptions {
  // Called on a transport thread for each valid sample; keep it short. Without it, samples queue
  // for Take() and Wait().
  std::function<void(const T&)> on_data;
  // Called on a transport thread with the number of alive writers whenever it changes.
  std::function<void(int)> on_liveliness;
  size_t queue_limit = 1024;  // oldest samples are dropped (and counted) beyond this
};

template <typename T>
class Writer {
 public:
  Writer(std::string topic, std::unique_ptr<detail::WriterBackend<T>> backend, WriterOptions o)
      : topic_(std::move(topic)), backend_(std::move(backend)), options_(o) {}

  // Validates, then writes. An invalid sample is rejected with the reason and counted.
  core::Status Write(const T& sample) {
    if (options_.validate) {
      if (core::Status s = msg::Validate(sample); !s.ok()) {
        ++rejected_;
        return s.WithContext(topic_);
      }
    }
    return backend_->Write(sample).WithContext(topic_);
  }
  int MatchedReaders() const { return backend_->MatchedReaders(); }
  // Polls until at least n readers matched; false on timeout.
  bool WaitForReaders(int n, core::Duration timeout) const {
    const auto end = std::chrono::steady_clock::now() + timeout;
    while (MatchedReaders() < n) {
      if (std::chrono::steady_clock::now() > end) return false;
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return true;
  }
  // Until every matched reliable reader has every sample written (or the timeout): what a
  // process calls before it exits, so that its last samples are not lost with it.
  bool WaitForAcknowledgments(core::Duration timeout) {
    return backend_->WaitForAcknowledgments(timeout);
  }
  uint64_t rejected() const { return rejected_; }
  const std::string& topic() const { return topic_; }

 private:
  std::string topic_;
  std::unique_ptr<detail::WriterBackend<T>> backend_;
  WriterOptions options_;
  uint64_t rejected_ = 0;
};

template <typename T>
class Reader {
 public:
  Reader(std::shared_ptr<detail::ReaderCore<T>> core, std::unique_ptr<detail::ReaderBackend> b)
      : core_(std::move(core)), backend_(std::move(b)) {}
  ~Reader() { backend_.reset(); }  // stop the vendor's deliveries before the core goes

  // Moves up to max queued samples into *out (appending); returns how many.
  size_t Take(std::vector<T>* out, size_t max = SIZE_MAX) { return core_->Take(out, max); }
  // Blocks until a sample is queued or the timeout passes; true if one is queued.
  bool Wait(core::Duration timeout) { return core_->Wait(timeout); }
  ReaderStats Stats() const { return core_->Stats(); }
  const std::string& topic() const { return core_->topic(); }

 private:
  std::shared_ptr<detail::ReaderCore<T>> core_;
  std::unique_ptr<detail::ReaderBackend> backend_;
};

class Participant {
 public:
  // Throws core::ConfigError for a bad config and core::RuntimeError if the vendor fails.
  static std::unique_ptr<Participant> Create(const ParticipantConfig& config);

  template <typename T>
  std::unique_ptr<Writer<T>> CreateWriter(const std::string& topic, const Qos& qos,
                                          WriterOptions options = {}) {
    ValidateQos(qos);
    return std::make_unique<Writer<T>>(topic, backend_->MakeWriter(detail::Tag<T>{}, topic, qos),
                                       options);
  }

  template <typename T>
  std::unique_ptr<Reader<T>> CreateReader(const std::string& topic, const Qos& qos,
                                          ReaderOptions<T> options = {}) {
    ValidateQos(qos);
    auto core = std::make_shared<detail::ReaderCore<T>>(topic, std::move(options.on_data),
                                                        options.queue_limit);
    if (options.on_liveliness) core->SetLivelinessCallback(std::move(options.on_liveliness));
    auto backend = backend_->MakeReader(detail::Tag<T>{}, topic, qos, core);
    return std::make_unique<Reader<T>>(std::move(core), std::move(backend));
  }

  const ParticipantConfig& config() const { return config_; }

 private:
  Participant(ParticipantConfig config, std::shared_ptr<detail::ParticipantBackend> backend)
      : config_(std::move(config)), backend_(std::move(backend)) {}
  ParticipantConfig config_;
  std::shared_ptr<detail::ParticipantBackend> backend_;
};

}  // namespace anyact::transport
