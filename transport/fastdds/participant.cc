// The Fast DDS backend: one DomainParticipant per anyact Participant, with explicit transports
// (UDP only, so that SIGKILLed processes leave no shared-memory segments behind), and a listener
// per reader that takes samples, converts them and hands them to the ReaderCore.

#include <algorithm>
#include <exception>
#include <map>
#include <mutex>

#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>
#include <fmt/format.h>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include "core/error.h"
#include "core/log.h"
#include "transport/backend.h"
#include "transport/fastdds/convert.h"
#include "transport/fastdds/lossy_transport.h"

namespace anyact::transport::detail {
namespace {

namespace dds = eprosima::fastdds::dds;
using eprosima::fastrtps::Duration_t;
using eprosima::fastrtps::rtps::IPLocator;
using eprosima::fastrtps::rtps::Locator_t;
using fast::WireOf;

Duration_t ToFast(core::Duration d) {
  if (d == kInfinite) return eprosima::fastrtps::c_TimeInfinite;
  const int64_t ns = d.count();
  return Duration_t(static_cast<int32_t>(ns / 1'000'000'000),
                    static_cast<uint32_t>(ns % 1'000'000'000));
}

Locator_t Loopback() {
  Locator_t l;
  l.kind = LOCATOR_KIND_UDPv4;
  IPLocator::setIPv4(l, "127.0.0.1");
  return l;
}

dds::DomainParticipantQos ParticipantQos(const ParticipantConfig& c) {
  dds::DomainParticipantQos q = dds::PARTICIPANT_QOS_DEFAULT;
  q.name(c.name);
  auto& discovery = q.wire_protocol().builtin.discovery_config;
  discovery.leaseDuration = Duration_t(3, 0);
  discovery.leaseDuration_announcementperiod = Duration_t(1, 0);
  auto udp = std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>();
  udp->sendBufferSize = udp->receiveBufferSize = 4 << 20;
  if (c.discovery == Discovery::kLoopback) {
    // Unicast discovery on 127.0.0.1, probing as many participant ids as Cyclone's index range.
    udp->interfaceWhiteList.emplace_back("127.0.0.1");
    udp->maxInitialPeersRange = kMaxLoopbackParticipants;
    q.wire_protocol().builtin.initialPeersList.push_back(Loopback());
    q.wire_protocol().builtin.metatrafficUnicastLocatorList.push_back(Loopback());
    q.wire_protocol().default_unicast_locator_list.push_back(Loopback());
  } else {
    if (!c.interface.empty()) udp->interfaceWhiteList.push_back(c.interface);
    for (const auto& p : c.peers) {
      Locator_t l;
      l.kind = LOCATOR_KIND_UDPv4;
      IPLocator::setIPv4(l, p);
      q.wire_protocol().builtin.initialPeersList.push_back(l);
    }
  }
  q.transport().use_builtin_transports = false;
  q.transport().user_transports.push_back(
      c.test_loss > 0 ? fast::MakeLossyTransport(udp, c.test_loss) : udp);
  return q;
}

template <typename Q>
void ApplyCommon(const Qos& p, Q* q) {
  q->reliability().kind = p.reliability == Reliability::kReliable
                              ? dds::RELIABLE_RELIABILITY_QOS
                              : dds::BEST_EFFORT_RELIABILITY_QOS;
  q->reliability().max_blocking_time = ToFast(p.max_blocking);
  q->history().kind =
      p.history == HistoryKind::kKeepAll ? dds::KEEP_ALL_HISTORY_QOS : dds::KEEP_LAST_HISTORY_QOS;
  q->history().depth = p.depth;
  q->durability().kind = p.durability == Durability::kTransientLocal
                             ? dds::TRANSIENT_LOCAL_DURABILITY_QOS
                             : dds::VOLATILE_DURABILITY_QOS;
  q->resource_limits().max_samples = p.max_samples;
  q->resource_limits().max_instances = p.max_instances;
  q->resource_limits().max_samples_per_instance = p.max_samples_per_instance;
  q->resource_limits().allocated_samples = std::min(p.max_samples, 16);
  q->liveliness().kind = dds::AUTOMATIC_LIVELINESS_QOS;
  q->liveliness().lease_duration = ToFast(p.liveliness_lease);
  q->liveliness().announcement_period = ToFast(p.liveliness_lease / 4);
  q->deadline().period = ToFast(p.deadline);
  q->ownership().kind = dds::SHARED_OWNERSHIP_QOS;
  // Samples of up to several MiB: allocate per sample instead of preallocating the type's maximum.
  q->endpoint().history_memory_policy = eprosima::fastrtps::rtps::DYNAMIC_REUSABLE_MEMORY_MODE;
  q->data_sharing().off();
}

dds::DataWriterQos WriterQos(const Qos& p) {
  dds::DataWriterQos q = dds::DATAWRITER_QOS_DEFAULT;
  ApplyCommon(p, &q);
  q.reliable_writer_qos().times.heartbeatPeriod = ToFast(p.heartbeat);
  q.publish_mode().kind = dds::SYNCHRONOUS_PUBLISH_MODE;
  q.representation().m_value = {dds::XCDR_DATA_REPRESENTATION};
  return q;
}

dds::DataReaderQos ReaderQos(const Qos& p) {
  dds::DataReaderQos q = dds::DATAREADER_QOS_DEFAULT;
  ApplyCommon(p, &q);
  q.type_consistency().representation.m_value = {dds::XCDR_DATA_REPRESENTATION};
  return q;
}

// A sample whose bytes Fast CDR cannot read is rejected and counted, never fatal. The generated
// TopicDataType::deserialize catches only NotEnoughMemoryException (and returns false); any other
// Fast CDR exception, e.g. BadParamException for a boolean byte that is not 0 or 1, escaped into
// Fast DDS and aborted the process (std::terminate on its UDP receive thread): for keyed types the
// reader's history deserializes each sample once on arrival to compute its key, and again in
// take_next_sample. This wrapper turns every exception into `false`, on which Fast DDS 2.9 drops
// the sample silently (the key computation goes on with the fields read so far; the take skips to
// the next sample). So the wrapper itself counts the failure as the reader's reject when it
// happens inside a FastReader's take; the arrival-time failure is not counted (the take sees the
// same sample again).
struct TakeScope {
  ReaderCoreBase* core = nullptr;
  bool last_ok = true;  // the last sample deserialized in this take was read in full
};
thread_local TakeScope* t_take = nullptr;

template <typename PubSub>
class GuardedPubSubType : public PubSub {
 public:
  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* payload, void* data) override {
    std::string why;
    try {
      if (PubSub::deserialize(payload, data)) {
        if (t_take) t_take->last_ok = true;
        return true;
      }
      why = "the payload ends before the sample does";
    } catch (const std::exception& e) {
      why = e.what();
    } catch (...) {
      why = "unknown exception";
    }
    if (t_take) {
      t_take->last_ok = false;
      t_take->core->Reject("malformed CDR: " + why);
    }
    return false;
  }
};

class FastParticipant;

template <typename T>
class FastWriter : public WriterBackend<T> {
 public:
  FastWriter(std::shared_ptr<FastParticipant> owner, dds::Publisher* pub, dds::DataWriter* w)
      : owner_(std::move(owner)), publisher_(pub), writer_(w) {}
  ~FastWriter() override { publisher_->delete_datawriter(writer_); }

  core::Status Write(const T& sample) override {
    std::lock_guard lock(mu_);  // the wire sample is reused across calls
    fast::ToWire(sample, &wire_);
    if (!writer_->write(&wire_)) return core::Status::Unavailable("DataWriter::write failed");
    return {};
  }

  int MatchedReaders() const override {
    dds::PublicationMatchedStatus st;
    writer_->get_publication_matched_status(st);
    return st.current_count;
  }

  bool WaitForAcknowledgments(std::chrono::nanoseconds timeout) override {
    const int64_t ns = std::max<int64_t>(0, timeout.count());
    const eprosima::fastrtps::Duration_t wait(static_cast<int32_t>(ns / 1000000000),
                                              static_cast<uint32_t>(ns % 1000000000));
    return writer_->wait_for_acknowledgments(wait) == ReturnCode_t::RETCODE_OK;
  }

 private:
  std::shared_ptr<FastParticipant> owner_;
  dds::Publisher* publisher_;
  dds::DataWriter* writer_;
  std::mutex mu_;
  typename WireOf<T>::type wire_;
};

template <typename T>
class FastReader : public ReaderBackend, public dds::DataReaderListener {
 public:
  FastReader(std::shared_ptr<FastParticipant> owner, std::shared_ptr<ReaderCore<T>> core)
      : owner_(std::move(owner)), core_(std::move(core)) {}
  ~FastReader() override {
    if (reader_) {
      reader_->set_listener(nullptr);
      subscriber_->delete_datareader(reader_);
    }
  }

  void Start(dds::Subscriber* sub, dds::Topic* topic, const Qos& q) {
    subscriber_ = sub;
    reader_ = sub->create_datareader(topic, ReaderQos(q), this, dds::StatusMask::all());
    if (!reader_) {
      throw core::RuntimeError("fastdds: cannot create a reader on " + core_->topic());
    }
  }

  void on_data_available(dds::DataReader* reader) override {
    dds::SampleInfo info;
    TakeScope scope{core_.get()};
    while (true) {
      scope.last_ok = true;
      ReturnCode_t rc;
      t_take = &scope;
      try {
        rc = reader->take_next_sample(&wire_, &info);
      } catch (const std::exception& e) {  // not expected with GuardedPubSubType; never fatal
        t_take = nullptr;
        core_->Reject(fmt::format("take failed: {}", e.what()));
        return;
      }
      t_take = nullptr;
      if (rc != ReturnCode_t::RETCODE_OK) break;
      if (!info.valid_data) continue;
      // A Fast DDS that hands out a sample it could not read: already counted, never delivered.
      if (!scope.last_ok) continue;
      T msg;
      std::string why;
      if (fast::FromWire(wire_, &msg, &why)) {
        core_->Deliver(std::move(msg));
      } else {
        core_->Reject(why);
      }
    }
  }
  void on_liveliness_changed(dds::DataReader*, const dds::LivelinessChangedStatus& s) override {
    core_->SetLiveliness(s.alive_count);
  }
  void on_requested_deadline_missed(dds::DataReader*,
                                    const dds::RequestedDeadlineMissedStatus&) override {
    core_->DeadlineMissed();
  }
  void on_subscription_matched(dds::DataReader*, const dds::SubscriptionMatchedStatus& s) override {
    core_->SetMatched(s.current_count);
  }

 private:
  std::shared_ptr<FastParticipant> owner_;
  std::shared_ptr<ReaderCore<T>> core_;
  dds::Subscriber* subscriber_ = nullptr;
  dds::DataReader* reader_ = nullptr;
  typename WireOf<T>::type wire_;  // touched only by the listener thread
};

class FastParticipant : public ParticipantBackend,
                        public std::enable_shared_from_this<FastParticipant> {
 public:
  explicit FastParticipant(const ParticipantConfig& config) : lossy_(config.test_loss > 0) {
    auto* factory = dds::DomainParticipantFactory::get_instance();
    participant_ = factory->create_participant(config.domain_id, ParticipantQos(config));
    if (!participant_) {
      throw core::RuntimeError(
          fmt::format("fastdds: cannot create a participant on domain {}", config.domain_id));
    }
    publisher_ = participant_->create_publisher(dds::PUBLISHER_QOS_DEFAULT);
    subscriber_ = participant_->create_subscriber(dds::SUBSCRIBER_QOS_DEFAULT);
  }
  ~FastParticipant() override {
    participant_->delete_contained_entities();
    dds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
    if (lossy_) {
      const fast::LossyCounts n = fast::LossyTransportCounts();
      core::LogInfo("fastdds: fault injection dropped {} of {} datagrams sent", n.dropped, n.sent);
    }
  }

#define ANYACT_FAST_METHODS(T)                                                                     \
  std::unique_ptr<WriterBackend<msg::T>> MakeWriter(Tag<msg::T>, const std::string& topic,         \
                                                    const Qos& qos) override {                     \
    dds::DataWriter* w =                                                                           \
        publisher_->create_datawriter(TopicFor<msg::T>(topic), WriterQos(qos), nullptr);           \
    if (!w) throw core::RuntimeError("fastdds: cannot create a writer on " + topic);               \
    return std::make_unique<FastWriter<msg::T>>(shared_from_this(), publisher_, w);                \
  }                                                                                                \
  std::unique_ptr<ReaderBackend> MakeReader(Tag<msg::T>, const std::string& topic, const Qos& qos, \
                                            std::shared_ptr<ReaderCore<msg::T>> core) override {   \
    auto reader = std::make_unique<FastReader<msg::T>>(shared_from_this(), std::move(core));       \
    reader->Start(subscriber_, TopicFor<msg::T>(topic), qos);                                      \
    return reader;                                                                                 \
  }
  ANYACT_WIRE_TYPES(ANYACT_FAST_METHODS)
#undef ANYACT_FAST_METHODS

 private:
  // One registered type per type name and one Topic per topic name.
  template <typename T>
  dds::Topic* TopicFor(const std::string& name) {
    std::lock_guard lock(mu_);
    const char* type = msg::WireTypeName<T>();
    if (!participant_->find_type(type).get()) {
      dds::TypeSupport ts(new GuardedPubSubType<typename WireOf<T>::pubsub>());
      ts->auto_fill_type_information(false);  // no TypeObject: Cyclone rejects it
      ts->auto_fill_type_object(false);
      if (ts.register_type(participant_) != ReturnCode_t::RETCODE_OK) {
        throw core::RuntimeError(fmt::format("fastdds: cannot register type {}", type));
      }
    }
    auto it = topics_.find(name);
    if (it != topics_.end()) {
      if (it->second->get_type_name() != type) {
        throw core::RuntimeError(fmt::format("topic {} already carries {}, not {}", name,
                                             it->second->get_type_name(), type));
      }
      return it->second;
    }
    dds::Topic* t = participant_->create_topic(name, type, dds::TOPIC_QOS_DEFAULT);
    if (!t) throw core::RuntimeError("fastdds: cannot create topic " + name);
    topics_[name] = t;
    return t;
  }

  bool lossy_;  // with the fault-injecting transport: say what it dropped at the end
  dds::DomainParticipant* participant_ = nullptr;
  dds::Publisher* publisher_ = nullptr;
  dds::Subscriber* subscriber_ = nullptr;
  std::mutex mu_;
  std::map<std::string, dds::Topic*> topics_;
};

}  // namespace

std::shared_ptr<ParticipantBackend> MakeFastDdsParticipant(const ParticipantConfig& config) {
  return std::make_shared<FastParticipant>(config);
}

}  // namespace anyact::transport::detail
