// The Fast DDS 2.9 backend of the bus.

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/log/Log.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <fastdds/dds/topic/Topic.hpp>

#include <cstdlib>
#include <map>
#include <mutex>
#include <string>
#include <vector>

#include "../backends.hpp"
#include "../dds_config.hpp"
#include "discovery.hpp"
#include "type_hooks.hpp"

namespace windpitch::bus::detail {
namespace {

namespace dds = eprosima::fastdds::dds;
using eprosima::fastrtps::Duration_t;

Duration_t duration(std::chrono::nanoseconds ns) {
  if (ns.count() <= 0) return eprosima::fastrtps::c_TimeInfinite;
  return Duration_t(static_cast<int32_t>(ns.count() / 1000000000),
                    static_cast<uint32_t>(ns.count() % 1000000000));
}

template <class EndpointQos>
void apply(const TopicQos& t, EndpointQos& q) {
  q.reliability().kind =
      t.reliability == Reliability::reliable ? dds::RELIABLE_RELIABILITY_QOS : dds::BEST_EFFORT_RELIABILITY_QOS;
  q.durability().kind =
      t.durability == Durability::transient_local ? dds::TRANSIENT_LOCAL_DURABILITY_QOS : dds::VOLATILE_DURABILITY_QOS;
  q.history().kind = t.history == History::keep_all ? dds::KEEP_ALL_HISTORY_QOS : dds::KEEP_LAST_HISTORY_QOS;
  q.history().depth = t.depth;
  // Fast DDS defaults to 10 instances and 400 samples each: too few for a
  // wind farm and for a 1000-sample history. Non-positive means unlimited.
  q.resource_limits().max_instances = 0;
  q.resource_limits().max_samples = 0;
  q.resource_limits().max_samples_per_instance = t.history == History::keep_last ? t.depth : 0;
  q.deadline().period = duration(t.deadline);
  q.liveliness().kind = dds::AUTOMATIC_LIVELINESS_QOS;
  q.liveliness().lease_duration = duration(t.liveliness_lease);
  q.liveliness().announcement_period =
      t.liveliness_lease.count() > 0 ? duration(t.liveliness_lease / 4) : eprosima::fastrtps::c_TimeInfinite;
  q.ownership().kind = t.ownership == Ownership::exclusive ? dds::EXCLUSIVE_OWNERSHIP_QOS : dds::SHARED_OWNERSHIP_QOS;
}

// Fast DDS's log messages, kept (its log thread calls Consume).
class ComplaintLog : public dds::LogConsumer {
 public:
  void Consume(const dds::Log::Entry& entry) override {
    std::lock_guard<std::mutex> lock(mutex_);
    messages_.push_back(entry.message);
  }
  std::vector<std::string> taken() {
    std::lock_guard<std::mutex> lock(mutex_);
    return messages_;
  }

 private:
  std::mutex mutex_;
  std::vector<std::string> messages_;
};

// Runs `f` with Fast DDS's log captured; returns what it said meanwhile.
template <class F>
std::vector<std::string> with_log_captured(F f) {
  auto capture = std::make_unique<ComplaintLog>();
  ComplaintLog* complaints = capture.get();
  dds::Log::RegisterConsumer(std::move(capture));
  f();
  dds::Log::Flush();
  std::vector<std::string> said = complaints->taken();
  dds::Log::Reset();  // the default consumer again, ours gone
  return said;
}

// Fast DDS falls back to its defaults (every interface, multicast) when the
// profiles file does not parse. Parse it again to find out, and refuse.
void require_profiles(dds::DomainParticipantFactory* factory) {
  check_config_files(Vendor::fastdds);
  factory->load_profiles();
  const char* file = std::getenv(config_variable(Vendor::fastdds));
  if (file == nullptr || *file == '\0' ||
      factory->load_XML_profiles_file(file) == eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
    return;
  }
  // Read it once more with Fast DDS's log captured, to say what is wrong where.
  refuse_config(Vendor::fastdds, with_log_captured([&] { factory->load_XML_profiles_file(file); }));
}

// The DDS entities of one participant, shared with its endpoints so that
// they may be destroyed in any order.
class Session {
 public:
  explicit Session(const ParticipantConfig& config) {
    auto* factory = dds::DomainParticipantFactory::get_instance();
    require_profiles(factory);
    dds::DomainParticipantQos qos = factory->get_default_participant_qos();
    qos.name(config.name.empty() ? "windpitch" : config.name);
    secure_ = config.security.enabled();
    if (config.observe_discovery) discovery_ = std::make_unique<DiscoveryListener>();
    if (secure_) {
      for (auto& [name, value] : security_properties(Vendor::fastdds, config.security)) {
        qos.properties().properties().emplace_back(name, value);
      }
      create_secure(factory, config, qos);
    } else {
      participant_ = create_participant(factory, config, qos);
    }
    if (participant_ == nullptr) {
      throw BusError("Fast DDS could not create a participant on domain " + std::to_string(config.domain_id) +
                     " (check the profile in FASTRTPS_DEFAULT_PROFILES_FILE)");
    }
    publisher_ = participant_->create_publisher(dds::PUBLISHER_QOS_DEFAULT);
    subscriber_ = participant_->create_subscriber(dds::SUBSCRIBER_QOS_DEFAULT);
    if (publisher_ == nullptr || subscriber_ == nullptr) {
      destroy();
      throw BusError("Fast DDS could not create a publisher or subscriber");
    }
  }
  ~Session() { destroy(); }
  // Why an endpoint could not be made, where security may be the reason.
  std::string refusal_hint() const { return secure_ ? " (DDS Security: this identity's grant may not allow it)" : ""; }

  // With Fast DDS's log captured: a file its security plugins refuse is the
  // user's to mend (exit status 2), with the plugin's reason.
  void create_secure(dds::DomainParticipantFactory* factory, const ParticipantConfig& config,
                     const dds::DomainParticipantQos& qos) {
    const std::vector<std::string> said =
        with_log_captured([&] { participant_ = create_participant(factory, config, qos); });
    if (participant_ == nullptr) refuse_security(Vendor::fastdds, config.security.identity_certificate, said);
  }
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  dds::Topic* topic(const TopicDescriptor& d) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (auto it = topics_.find(d.topic_name); it != topics_.end()) return it->second;
    dds::TypeSupport type = d.fastdds->make_type_support();
    // Cyclone 0.10 drops endpoints that announce Fast DDS type information.
    type->auto_fill_type_information(false);
    type->auto_fill_type_object(false);
    if (participant_->find_type(d.type_name).empty() && type.register_type(participant_) != ReturnCode_t::RETCODE_OK) {
      throw BusError(std::string("Fast DDS could not register type ") + d.type_name);
    }
    dds::Topic* t = participant_->create_topic(d.topic_name, d.type_name, dds::TOPIC_QOS_DEFAULT);
    if (t == nullptr) throw BusError(std::string("Fast DDS could not create topic ") + d.topic_name);
    topics_.emplace(d.topic_name, t);
    return t;
  }

  dds::Publisher* publisher() const { return publisher_; }
  dds::Subscriber* subscriber() const { return subscriber_; }

  DomainGraph discovered() { return discovery_->graph(prefix_hex(participant_->guid())); }

 private:
  using ReturnCode_t = eprosima::fastrtps::types::ReturnCode_t;
  // With the discovery listener, when there is one, from the first event on
  // (the mask: no status callback, discovery's are not masked).
  dds::DomainParticipant* create_participant(dds::DomainParticipantFactory* factory, const ParticipantConfig& config,
                                             const dds::DomainParticipantQos& qos) {
    return factory->create_participant(static_cast<dds::DomainId_t>(config.domain_id), qos, discovery_.get(),
                                       dds::StatusMask::none());
  }

  void destroy() {
    if (participant_ == nullptr) return;
    participant_->delete_contained_entities();
    dds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
    participant_ = nullptr;
  }

  std::unique_ptr<DiscoveryListener> discovery_;  // outlives participant_ (destroy() runs first)
  dds::DomainParticipant* participant_ = nullptr;
  bool secure_ = false;
  dds::Publisher* publisher_ = nullptr;
  dds::Subscriber* subscriber_ = nullptr;
  std::mutex mutex_;
  std::map<std::string, dds::Topic*> topics_;
};

// The fastddsgen sample an endpoint converts through, made once with it.
class VendorSample {
 public:
  explicit VendorSample(const FastddsTypeHooks& hooks) : hooks_(hooks), sample_(hooks.new_vendor_sample()) {}
  ~VendorSample() { hooks_.delete_vendor_sample(sample_); }
  VendorSample(const VendorSample&) = delete;
  VendorSample& operator=(const VendorSample&) = delete;
  void* get() const { return sample_; }
  const FastddsTypeHooks& hooks() const { return hooks_; }

 private:
  const FastddsTypeHooks& hooks_;
  void* sample_;
};

class FastddsWriter final : public RawWriter {
 public:
  FastddsWriter(std::shared_ptr<Session> session, const TopicDescriptor& d, const TopicQos& t,
                const WriterOptions& options)
      : session_(std::move(session)), sample_(*d.fastdds) {
    dds::DataWriterQos q = session_->publisher()->get_default_datawriter_qos();
    apply(t, q);
    q.ownership_strength().value = static_cast<uint32_t>(options.ownership_strength);
    // Fast DDS heartbeats every 3 s by default, and a late-joining reader of
    // a transient-local topic (a console, `windpitch alarms`) gets the
    // history only after a heartbeat: up to 3 s late. Cyclone's writers
    // heartbeat adaptively, within 100 ms.
    q.reliable_writer_qos().times.heartbeatPeriod = duration(std::chrono::milliseconds(100));
    writer_ = session_->publisher()->create_datawriter(session_->topic(d), q);
    if (writer_ == nullptr) {
      throw BusError(std::string("Fast DDS could not create a writer of ") + d.topic_name + session_->refusal_hint());
    }
  }
  ~FastddsWriter() override { session_->publisher()->delete_datawriter(writer_); }

  bool write(const void* sample) override {
    sample_.hooks().to_vendor(sample, sample_.get());
    return writer_->write(sample_.get());
  }

  bool wait_for_acknowledgments(std::chrono::nanoseconds timeout) override {
    return writer_->wait_for_acknowledgments(duration(timeout)) == ReturnCode_t::RETCODE_OK;
  }

  WriterStatus status() override {
    WriterStatus s;
    dds::PublicationMatchedStatus matched;
    if (writer_->get_publication_matched_status(matched) == ReturnCode_t::RETCODE_OK) {
      s.matched_readers = matched.current_count;
    }
    dds::OfferedDeadlineMissedStatus missed;
    if (writer_->get_offered_deadline_missed_status(missed) == ReturnCode_t::RETCODE_OK) {
      s.deadline_missed_total = static_cast<std::uint64_t>(missed.total_count);
    }
    return s;
  }

 private:
  using ReturnCode_t = eprosima::fastrtps::types::ReturnCode_t;
  std::shared_ptr<Session> session_;
  VendorSample sample_;
  dds::DataWriter* writer_ = nullptr;
};

class FastddsReader final : public RawReader {
 public:
  FastddsReader(std::shared_ptr<Session> session, const TopicDescriptor& d, const TopicQos& t)
      : session_(std::move(session)), sample_(*d.fastdds) {
    dds::DataReaderQos q = session_->subscriber()->get_default_datareader_qos();
    apply(t, q);
    reader_ = session_->subscriber()->create_datareader(session_->topic(d), q);
    if (reader_ == nullptr) {
      throw BusError(std::string("Fast DDS could not create a reader of ") + d.topic_name + session_->refusal_hint());
    }
  }
  ~FastddsReader() override { session_->subscriber()->delete_datareader(reader_); }

  bool take(void* sample, SampleInfo* info) override {
    dds::SampleInfo vendor_info;
    while (reader_->take_next_sample(sample_.get(), &vendor_info) == ReturnCode_t::RETCODE_OK) {
      if (!vendor_info.valid_data) continue;  // an instance was disposed or lost its writers
      sample_.hooks().from_vendor(sample_.get(), sample);
      if (info != nullptr) {
        info->source_timestamp_ns = vendor_info.source_timestamp.to_ns();
        info->writer = writer_number(vendor_info.publication_handle);
      }
      return true;
    }
    return false;
  }

  bool wait(std::chrono::nanoseconds timeout) override { return reader_->wait_for_unread_message(duration(timeout)); }

  // The writer's 16-byte handle (its GUID) folded into a number (FNV-1a).
  static std::uint64_t writer_number(const eprosima::fastrtps::rtps::InstanceHandle_t& handle) {
    std::uint64_t h = 14695981039346656037ull;
    for (int i = 0; i < 16; ++i) h = (h ^ handle.value[i]) * 1099511628211ull;
    return h == 0 ? 1 : h;
  }

  ReaderStatus status() override {
    ReaderStatus s;
    dds::SubscriptionMatchedStatus matched;
    if (reader_->get_subscription_matched_status(matched) == ReturnCode_t::RETCODE_OK) {
      s.matched_writers = matched.current_count;
    }
    dds::LivelinessChangedStatus liveliness;
    if (reader_->get_liveliness_changed_status(liveliness) == ReturnCode_t::RETCODE_OK) {
      s.alive_writers = liveliness.alive_count;
    }
    dds::RequestedDeadlineMissedStatus missed;
    if (reader_->get_requested_deadline_missed_status(missed) == ReturnCode_t::RETCODE_OK) {
      s.deadline_missed_total = static_cast<std::uint64_t>(missed.total_count);
    }
    dds::SampleLostStatus lost;
    if (reader_->get_sample_lost_status(lost) == ReturnCode_t::RETCODE_OK) {
      s.samples_lost_total = static_cast<std::uint64_t>(lost.total_count);
    }
    return s;
  }

 private:
  using ReturnCode_t = eprosima::fastrtps::types::ReturnCode_t;
  std::shared_ptr<Session> session_;
  VendorSample sample_;
  dds::DataReader* reader_ = nullptr;
};

class FastddsParticipant final : public Participant {
 public:
  explicit FastddsParticipant(const ParticipantConfig& config)
      : Participant(config), session_(std::make_shared<Session>(config)) {}

  std::unique_ptr<RawWriter> create_raw_writer(const TopicDescriptor& topic, const TopicQos& qos,
                                               const WriterOptions& options) override {
    return std::make_unique<FastddsWriter>(session_, topic, qos, options);
  }
  std::unique_ptr<RawReader> create_raw_reader(const TopicDescriptor& topic, const TopicQos& qos) override {
    return std::make_unique<FastddsReader>(session_, topic, qos);
  }

 private:
  DomainGraph discovered_by_vendor() override { return session_->discovered(); }
  std::shared_ptr<Session> session_;
};

}  // namespace

std::unique_ptr<Participant> make_fastdds_participant(const ParticipantConfig& config) {
  return std::make_unique<FastddsParticipant>(config);
}

}  // namespace windpitch::bus::detail
