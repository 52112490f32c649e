// The Cyclone DDS 0.10 backend of the bus (C API). Samples are written and
// taken in place: the neutral structs have idlc's memory layout (checked at
// compile time in the generated cyclonedds_hooks.cpp).

#include <dds/dds.h>

#include <cstdlib>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "../backends.hpp"
#include "../dds_config.hpp"
#include "discovery.hpp"
#include "type_hooks.hpp"

namespace windpitch::bus::detail {
namespace {

dds_duration_t duration(std::chrono::nanoseconds ns) { return ns.count() <= 0 ? DDS_INFINITY : ns.count(); }

std::string error_text(dds_return_t rc) { return dds_strretcode(rc); }

// A dds_qos_t that frees itself.
class Qos {
 public:
  Qos() : qos_(dds_create_qos()) {}
  ~Qos() { dds_delete_qos(qos_); }
  Qos(const Qos&) = delete;
  Qos& operator=(const Qos&) = delete;
  dds_qos_t* get() const { return qos_; }

 private:
  dds_qos_t* qos_;
};

void apply(const TopicQos& t, dds_qos_t* q) {
  dds_qset_reliability(q, t.reliability == Reliability::reliable ? DDS_RELIABILITY_RELIABLE : DDS_RELIABILITY_BEST_EFFORT,
                       DDS_MSECS(100));
  dds_qset_durability(q, t.durability == Durability::transient_local ? DDS_DURABILITY_TRANSIENT_LOCAL
                                                                     : DDS_DURABILITY_VOLATILE);
  dds_qset_history(q, t.history == History::keep_all ? DDS_HISTORY_KEEP_ALL : DDS_HISTORY_KEEP_LAST, t.depth);
  dds_qset_deadline(q, duration(t.deadline));
  dds_qset_liveliness(q, DDS_LIVELINESS_AUTOMATIC, duration(t.liveliness_lease));
  dds_qset_ownership(q, t.ownership == Ownership::exclusive ? DDS_OWNERSHIP_EXCLUSIVE : DDS_OWNERSHIP_SHARED);
}

// The participant and its topics, shared with its endpoints so that they may
// be destroyed in any order.
void keep_complaint(void* complaints, const dds_log_data_t* d) {
  static_cast<std::vector<std::string>*>(complaints)->emplace_back(d->message, d->size);
}

class Session {
 public:
  explicit Session(const ParticipantConfig& config) {
    Qos qos;
    const std::string name = config.name.empty() ? "windpitch" : config.name;
    dds_qset_entity_name(qos.get(), name.c_str());
    if (config.security.enabled()) {
      for (const auto& [key, value] : security_properties(Vendor::cyclonedds, config.security)) {
        dds_qset_prop(qos.get(), key.c_str(), value.c_str());
      }
    }
    check_config_files(Vendor::cyclonedds);
    if (config.batch_writes) batch_writes(config.domain_id);
    participant_ = dds_create_participant(static_cast<dds_domainid_t>(config.domain_id), qos.get(), nullptr);
    if (participant_ < 0 && std::getenv(config_variable(Vendor::cyclonedds)) != nullptr) {
      // Once more with Cyclone's log captured: a configuration it refuses is
      // the user's to mend (exit status 2), with the file, line and key.
      std::vector<std::string> complaints;
      dds_set_log_sink(&keep_complaint, &complaints);
      participant_ = dds_create_participant(static_cast<dds_domainid_t>(config.domain_id), qos.get(), nullptr);
      dds_set_log_sink(nullptr, nullptr);
      if (participant_ < 0 && config.security.enabled()) {
        refuse_security(Vendor::cyclonedds, config.security.identity_certificate, complaints);
      }
      if (participant_ < 0 && !complaints.empty()) refuse_config(Vendor::cyclonedds, complaints);
    }
    if (participant_ < 0) {
      throw BusError("Cyclone DDS could not create a participant on domain " + std::to_string(config.domain_id) +
                     ": " + error_text(participant_) + " (check the configuration in CYCLONEDDS_URI)");
    }
    if (config.observe_discovery) discovery_ = std::make_unique<DiscoveryReaders>(participant_);
  }
  ~Session() {
    discovery_.reset();
    dds_delete(participant_);
    if (domain_ > 0) dds_delete(domain_);
  }
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  dds_entity_t participant() const { return participant_; }

  DomainGraph discovered() { return discovery_->graph(); }

  dds_entity_t topic(const TopicDescriptor& d) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (auto it = topics_.find(d.topic_name); it != topics_.end()) return it->second;
    const dds_entity_t t = dds_create_topic(participant_, d.cyclonedds->descriptor, d.topic_name, nullptr, nullptr);
    if (t < 0) throw BusError(std::string("Cyclone DDS could not create topic ") + d.topic_name + ": " + error_text(t));
    topics_.emplace(d.topic_name, t);
    return t;
  }

 private:
  // Makes this process's domain with the user's configuration and
  // Internal/WriteBatch on. When this process has the domain already (one
  // made by another participant), its writes stay unbatched: slower, never
  // lost.
  void batch_writes(int domain_id) {
    const char* user = std::getenv(config_variable(Vendor::cyclonedds));
    std::string config = user != nullptr && *user != '\0' ? std::string(user) + "," : std::string();
    config += "<CycloneDDS><Domain Id=\"any\"><Internal><WriteBatch>true</WriteBatch></Internal></Domain></CycloneDDS>";
    const dds_entity_t domain = dds_create_domain(static_cast<dds_domainid_t>(domain_id), config.c_str());
    if (domain > 0) domain_ = domain;
  }

  dds_entity_t participant_;
  dds_entity_t domain_ = 0;  // made here when batching writes
  std::unique_ptr<DiscoveryReaders> discovery_;  // observe_discovery
  std::mutex mutex_;
  std::map<std::string, dds_entity_t> topics_;
};

class CycloneddsWriter final : public RawWriter {
 public:
  CycloneddsWriter(std::shared_ptr<Session> session, const TopicDescriptor& d, const TopicQos& t,
                   const WriterOptions& options)
      : session_(std::move(session)) {
    Qos qos;
    apply(t, qos.get());
    dds_qset_ownership_strength(qos.get(), options.ownership_strength);
    writer_ = dds_create_writer(session_->participant(), session_->topic(d), qos.get(), nullptr);
    if (writer_ < 0) {
      throw BusError(std::string("Cyclone DDS could not create a writer of ") + d.topic_name + ": " +
                     error_text(writer_));
    }
  }
  ~CycloneddsWriter() override { dds_delete(writer_); }

  bool write(const void* sample) override { return dds_write(writer_, sample) == DDS_RETCODE_OK; }
  void flush() override { dds_write_flush(writer_); }

  bool wait_for_acknowledgments(std::chrono::nanoseconds timeout) override {
    return dds_wait_for_acks(writer_, duration(timeout)) == DDS_RETCODE_OK;
  }

  WriterStatus status() override {
    WriterStatus s;
    dds_publication_matched_status_t matched;
    if (dds_get_publication_matched_status(writer_, &matched) == DDS_RETCODE_OK) {
      s.matched_readers = static_cast<std::int32_t>(matched.current_count);
    }
    dds_offered_deadline_missed_status_t missed;
    if (dds_get_offered_deadline_missed_status(writer_, &missed) == DDS_RETCODE_OK) {
      s.deadline_missed_total = missed.total_count;
    }
    return s;
  }

 private:
  std::shared_ptr<Session> session_;
  dds_entity_t writer_;
};

class CycloneddsReader final : public RawReader {
 public:
  CycloneddsReader(std::shared_ptr<Session> session, const TopicDescriptor& d, const TopicQos& t)
      : session_(std::move(session)) {
    Qos qos;
    apply(t, qos.get());
    reader_ = dds_create_reader(session_->participant(), session_->topic(d), qos.get(), nullptr);
    if (reader_ < 0) {
      throw BusError(std::string("Cyclone DDS could not create a reader of ") + d.topic_name + ": " +
                     error_text(reader_));
    }
    waitset_ = dds_create_waitset(session_->participant());
    const dds_entity_t condition = dds_create_readcondition(reader_, DDS_ANY_STATE);
    if (waitset_ < 0 || condition < 0 || dds_waitset_attach(waitset_, condition, 0) != DDS_RETCODE_OK) {
      dds_delete(reader_);
      throw BusError(std::string("Cyclone DDS could not make a wait set for ") + d.topic_name);
    }
  }
  ~CycloneddsReader() override {
    dds_delete(waitset_);
    dds_delete(reader_);  // also deletes its read condition
  }

  bool take(void* sample, SampleInfo* info) override {
    void* buffers[1] = {sample};
    dds_sample_info_t vendor_info;
    while (dds_take(reader_, buffers, &vendor_info, 1, 1) == 1) {
      if (!vendor_info.valid_data) continue;  // an instance was disposed or lost its writers
      if (info != nullptr) {
        info->source_timestamp_ns = vendor_info.source_timestamp;
        info->writer = vendor_info.publication_handle;
      }
      return true;
    }
    return false;
  }

  bool wait(std::chrono::nanoseconds timeout) override {
    return dds_waitset_wait(waitset_, nullptr, 0, duration(timeout)) > 0;
  }

  ReaderStatus status() override {
    ReaderStatus s;
    dds_subscription_matched_status_t matched;
    if (dds_get_subscription_matched_status(reader_, &matched) == DDS_RETCODE_OK) {
      s.matched_writers = static_cast<std::int32_t>(matched.current_count);
    }
    dds_liveliness_changed_status_t liveliness;
    if (dds_get_liveliness_changed_status(reader_, &liveliness) == DDS_RETCODE_OK) {
      s.alive_writers = static_cast<std::int32_t>(liveliness.alive_count);
    }
    dds_requested_deadline_missed_status_t missed;
    if (dds_get_requested_deadline_missed_status(reader_, &missed) == DDS_RETCODE_OK) {
      s.deadline_missed_total = missed.total_count;
    }
    dds_sample_lost_status_t lost;
    if (dds_get_sample_lost_status(reader_, &lost) == DDS_RETCODE_OK) s.samples_lost_total = lost.total_count;
    return s;
  }

 private:
  std::shared_ptr<Session> session_;
  dds_entity_t reader_;
  dds_entity_t waitset_ = 0;
};

class CycloneddsParticipant final : public Participant {
 public:
  explicit CycloneddsParticipant(const ParticipantConfig& config)
      : Participant(config), session_(std::make_shared<Session>(config)) {}

  std::unique_ptr<RawWriter> create_raw_writer(const TopicDescriptor& topic, const TopicQos& qos,
                                               const WriterOptions& options) override {
    return std::make_unique<CycloneddsWriter>(session_, topic, qos, options);
  }
  std::unique_ptr<RawReader> create_raw_reader(const TopicDescriptor& topic, const TopicQos& qos) override {
    return std::make_unique<CycloneddsReader>(session_, topic, qos);
  }

 private:
  DomainGraph discovered_by_vendor() override { return session_->discovered(); }
  std::shared_ptr<Session> session_;
};

}  // namespace

std::unique_ptr<Participant> make_cyclonedds_participant(const ParticipantConfig& config) {
  return std::make_unique<CycloneddsParticipant>(config);
}

}  // namespace windpitch::bus::detail
