// The Cyclone DDS backend: one dds participant per anyact Participant, one topic per name, and a
// listener per reader that takes loaned samples, converts them and hands them to the ReaderCore.

#include <algorithm>
#include <map>
#include <mutex>

#include <dds/dds.h>
#include <fmt/format.h>

#include "core/error.h"
#include "core/log.h"
#include "transport/backend.h"
#include "transport/cyclonedds/convert.h"
#include "transport/cyclonedds/domain.h"
#include "transport/cyclonedds/drop_counter.h"

namespace anyact::transport::detail {
namespace {

using cyclone::WireOf;

dds_duration_t ToDds(core::Duration d) { return d == kInfinite ? DDS_INFINITY : d.count(); }

dds_qos_t* MakeQos(const Qos& q) {
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos,
                       q.reliability == Reliability::kReliable ? DDS_RELIABILITY_RELIABLE
                                                               : DDS_RELIABILITY_BEST_EFFORT,
                       ToDds(q.max_blocking));
  dds_qset_history(
      qos, q.history == HistoryKind::kKeepAll ? DDS_HISTORY_KEEP_ALL : DDS_HISTORY_KEEP_LAST,
      q.depth);
  dds_qset_durability(qos, q.durability == Durability::kTransientLocal
                               ? DDS_DURABILITY_TRANSIENT_LOCAL
                               : DDS_DURABILITY_VOLATILE);
  dds_qset_resource_limits(qos, q.max_samples, q.max_instances, q.max_samples_per_instance);
  dds_qset_liveliness(qos, DDS_LIVELINESS_AUTOMATIC, ToDds(q.liveliness_lease));
  dds_qset_deadline(qos, ToDds(q.deadline));
  dds_qset_ownership(qos, DDS_OWNERSHIP_SHARED);
  dds_qset_destination_order(qos, DDS_DESTINATIONORDER_BY_RECEPTION_TIMESTAMP);
  dds_qset_latency_budget(qos, 0);
  dds_qset_lifespan(qos, DDS_INFINITY);
  dds_qset_writer_data_lifecycle(qos, true);
  const dds_data_representation_id_t xcdr1 = DDS_DATA_REPRESENTATION_XCDR1;
  dds_qset_data_representation(qos, 1, &xcdr1);
  return qos;
}

struct QosDeleter {
  void operator()(dds_qos_t* q) const { dds_delete_qos(q); }
};
using QosPtr = std::unique_ptr<dds_qos_t, QosDeleter>;

class CycloneParticipant;

template <typename T>
class CycloneWriter : public WriterBackend<T> {
 public:
  CycloneWriter(std::shared_ptr<CycloneParticipant> owner, dds_entity_t writer)
      : owner_(std::move(owner)), writer_(writer) {}
  ~CycloneWriter() override { dds_delete(writer_); }

  core::Status Write(const T& sample) override {
    std::lock_guard lock(mu_);  // the scratch space is shared by all calls
    typename WireOf<T>::type wire{};
    cyclone::ToWire(sample, &wire, &scratch_);
    const dds_return_t rc = dds_write(writer_, &wire);
    if (rc < 0) return core::Status::Unavailable(fmt::format("dds_write: {}", dds_strretcode(rc)));
    return {};
  }

  int MatchedReaders() const override {
    dds_publication_matched_status_t st{};
    dds_get_publication_matched_status(writer_, &st);
    return static_cast<int>(st.current_count);
  }

  bool WaitForAcknowledgments(std::chrono::nanoseconds timeout) override {
    return dds_wait_for_acks(writer_, std::max<int64_t>(0, timeout.count())) == DDS_RETCODE_OK;
  }

 private:
  std::shared_ptr<CycloneParticipant> owner_;
  dds_entity_t writer_;
  std::mutex mu_;
  cyclone::Scratch scratch_;
};

template <typename T>
class CycloneReader : public ReaderBackend {
 public:
  CycloneReader(std::shared_ptr<CycloneParticipant> owner, std::shared_ptr<ReaderCore<T>> core)
      : owner_(std::move(owner)), core_(std::move(core)) {}
  ~CycloneReader() override {
    cyclone::StopCountingDropsFor(core_.get());
    if (reader_ > 0) dds_delete(reader_);  // waits for running listeners
  }

  void Start(dds_entity_t topic, dds_entity_t participant, const Qos& q) {
    dds_listener_t* l = dds_create_listener(this);
    dds_lset_data_available(l, &OnData);
    dds_lset_liveliness_changed(l, &OnLiveliness);
    dds_lset_requested_deadline_missed(l, &OnDeadline);
    dds_lset_subscription_matched(l, &OnMatched);
    QosPtr qos(MakeQos(q));
    reader_ = dds_create_reader(participant, topic, qos.get(), l);
    dds_delete_listener(l);
    if (reader_ < 0) {
      throw core::RuntimeError(fmt::format("cyclonedds: cannot create a reader on {}: {}",
                                           core_->topic(), dds_strretcode(reader_)));
    }
    cyclone::CountDropsFor(core_->topic(), core_.get());
  }

 private:
  static constexpr int kBatch = 16;

  static void OnData(dds_entity_t reader, void* arg) {
    auto* self = static_cast<CycloneReader*>(arg);
    void* samples[kBatch] = {nullptr};
    dds_sample_info_t infos[kBatch];
    for (;;) {
      const int n = dds_take(reader, samples, infos, kBatch, kBatch);
      if (n <= 0) return;
      for (int i = 0; i < n; ++i) {
        if (!infos[i].valid_data) continue;
        T msg;
        std::string why;
        if (cyclone::FromWire(*static_cast<const typename WireOf<T>::type*>(samples[i]), &msg,
                              &why)) {
          self->core_->Deliver(std::move(msg));
        } else {
          self->core_->Reject(why);
        }
      }
      dds_return_loan(reader, samples, n);
      if (n < kBatch) return;
    }
  }
  static void OnLiveliness(dds_entity_t, const dds_liveliness_changed_status_t st, void* arg) {
    static_cast<CycloneReader*>(arg)->core_->SetLiveliness(static_cast<int>(st.alive_count));
  }
  static void OnDeadline(dds_entity_t, const dds_requested_deadline_missed_status_t, void* arg) {
    static_cast<CycloneReader*>(arg)->core_->DeadlineMissed();
  }
  static void OnMatched(dds_entity_t, const dds_subscription_matched_status_t st, void* arg) {
    static_cast<CycloneReader*>(arg)->core_->SetMatched(static_cast<int>(st.current_count));
  }

  std::shared_ptr<CycloneParticipant> owner_;
  std::shared_ptr<ReaderCore<T>> core_;
  dds_entity_t reader_ = 0;
};

class CycloneParticipant : public ParticipantBackend,
                           public std::enable_shared_from_this<CycloneParticipant> {
 public:
  explicit CycloneParticipant(const ParticipantConfig& config) {
    cyclone::EnsureDomain(config);
    QosPtr qos(dds_create_qos());
    dds_qset_entity_name(qos.get(), config.name.c_str());
    participant_ = dds_create_participant(config.domain_id, qos.get(), nullptr);
    if (participant_ < 0) {
      throw core::RuntimeError(
          fmt::format("cyclonedds: cannot create a participant on domain {}: {}", config.domain_id,
                      dds_strretcode(participant_)));
    }
  }
  ~CycloneParticipant() override { dds_delete(participant_); }

#define ANYACT_CYCLONE_METHODS(T)                                                                  \
  std::unique_ptr<WriterBackend<msg::T>> MakeWriter(Tag<msg::T>, const std::string& topic,         \
                                                    const Qos& qos) override {                     \
    return MakeWriterOf<msg::T>(topic, qos);                                                       \
  }                                                                                                \
  std::unique_ptr<ReaderBackend> MakeReader(Tag<msg::T>, const std::string& topic, const Qos& qos, \
                                            std::shared_ptr<ReaderCore<msg::T>> core) override {   \
    auto reader = std::make_unique<CycloneReader<msg::T>>(shared_from_this(), std::move(core));    \
    reader->Start(TopicFor<msg::T>(topic), participant_, qos);                                     \
    return reader;                                                                                 \
  }
  ANYACT_WIRE_TYPES(ANYACT_CYCLONE_METHODS)
#undef ANYACT_CYCLONE_METHODS

 private:
  template <typename T>
  std::unique_ptr<WriterBackend<T>> MakeWriterOf(const std::string& topic, const Qos& q) {
    QosPtr qos(MakeQos(q));
    // A transient-local writer keeps for late-joining readers what DURABILITY_SERVICE says, not
    // HISTORY; Cyclone's default is the last sample per instance, so a reader that matched late
    // (Fast DDS <-> Cyclone discovery takes about a second) lost all but a robot's last
    // EpisodeEvent. Keep what the history keeps, up to the per-instance limit for keep-all.
    dds_qset_durability_service(
        qos.get(), 0, DDS_HISTORY_KEEP_LAST,
        q.history == HistoryKind::kKeepAll ? q.max_samples_per_instance : q.depth, q.max_samples,
        q.max_instances, q.max_samples_per_instance);
    const dds_entity_t w = dds_create_writer(participant_, TopicFor<T>(topic), qos.get(), nullptr);
    if (w < 0) {
      throw core::RuntimeError(
          fmt::format("cyclonedds: cannot create a writer on {}: {}", topic, dds_strretcode(w)));
    }
    return std::make_unique<CycloneWriter<T>>(shared_from_this(), w);
  }

  // One topic entity per name; a second type on the same name is a bug in the caller.
  template <typename T>
  dds_entity_t TopicFor(const std::string& name) {
    std::lock_guard lock(mu_);
    auto it = topics_.find(name);
    if (it != topics_.end()) {
      if (it->second.type != msg::WireTypeName<T>()) {
        throw core::RuntimeError(fmt::format("topic {} already carries {}, not {}", name,
                                             it->second.type, msg::WireTypeName<T>()));
      }
      return it->second.handle;
    }
    const dds_entity_t t =
        dds_create_topic(participant_, WireOf<T>::Descriptor(), name.c_str(), nullptr, nullptr);
    if (t < 0) {
      throw core::RuntimeError(
          fmt::format("cyclonedds: cannot create topic {}: {}", name, dds_strretcode(t)));
    }
    topics_[name] = {t, msg::WireTypeName<T>()};
    return t;
  }

  struct TopicEntry {
    dds_entity_t handle;
    std::string type;
  };
  dds_entity_t participant_ = 0;
  std::mutex mu_;
  std::map<std::string, TopicEntry> topics_;
};

}  // namespace

std::shared_ptr<ParticipantBackend> MakeCycloneDdsParticipant(const ParticipantConfig& config) {
  return std::make_shared<CycloneParticipant>(config);
}

}  // namespace anyact::transport::detail
