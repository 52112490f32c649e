#pragma once
// The vendor-neutral bus: a DDS participant with typed writers and readers of
// the IDL topics. Services use only this header; the vendor is a value chosen
// at run time.
//
// Real-time use: creating participants, writers and readers allocates and may
// block; Writer::write, Reader::take and the status calls do neither (samples
// are fixed-size and every buffer is made when the endpoint is created).
// Reader::wait blocks by design, up to its timeout. A writer or a reader is
// used by one thread at a time.

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <thread>

#include "windpitch/bus/discovery.hpp"
#include "windpitch/bus/qos.hpp"
#include "windpitch/bus/security.hpp"
#include "windpitch/bus/topic_descriptor.hpp"
#include "windpitch/bus/vendor.hpp"
#include "windpitch/msg/windpitch.hpp"

namespace windpitch::bus {

// Any failure of the DDS layer: what failed and, where known, why.
class BusError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ParticipantConfig {
  Vendor vendor = Vendor::fastdds;
  int domain_id = 0;         // 0 to kMaxDomainId
  std::string name;          // shown to other participants, e.g. "plant"
  SecurityFiles security;    // DDS Security; none when !security.enabled()
  // Writes wait for Writer::flush() (or a full datagram) and leave in as few
  // datagrams as they fill: for a process that writes a burst each cycle (a
  // farm's plant and controller), one send instead of one per sample.
  // Cyclone DDS only (its Internal/WriteBatch); Fast DDS sends each write.
  bool batch_writes = false;
  // Keep what discovery tells of the domain (Participant::discovered). Set
  // at creation: Fast DDS tells only a listener present from the start.
  bool observe_discovery = false;
};

struct SampleInfo {
  std::int64_t source_timestamp_ns = 0;  // writer's CLOCK_REALTIME at write [ns]
  // Which writer sent it: the same number for every sample of one writer as
  // this reader sees it, never 0 (not comparable across readers or vendors).
  std::uint64_t writer = 0;
};

struct ReaderStatus {
  std::int32_t matched_writers = 0;
  std::int32_t alive_writers = 0;             // writers whose liveliness holds
  std::uint64_t deadline_missed_total = 0;    // instances that went silent past the deadline
  std::uint64_t samples_lost_total = 0;
};

struct WriterStatus {
  std::int32_t matched_readers = 0;
  std::uint64_t deadline_missed_total = 0;    // instances this writer left silent too long
};

struct WriterOptions {
  std::int32_t ownership_strength = 0;        // only with exclusive ownership
  // Keep-last samples this writer keeps per instance, fewer than the topic's
  // (a reader's history stays the topic's); 0: the topic's. A farm's plant
  // keeps a second of PlantTruth, not ten (docs/benchmarks.md).
  std::int32_t history_depth = 0;
};

class RawWriter {
 public:
  virtual ~RawWriter() = default;
  virtual bool write(const void* sample) = 0;
  virtual WriterStatus status() = 0;
  // Blocks until every reliable reader has acknowledged every sample written,
  // or the timeout passes (for a clean exit: not for per-sample paths).
  virtual bool wait_for_acknowledgments(std::chrono::nanoseconds timeout) = 0;
  // Sends what batched writes left queued (ParticipantConfig::batch_writes).
  virtual void flush() {}
};

class RawReader {
 public:
  virtual ~RawReader() = default;
  // Copies the next valid sample into *sample; false when there is none.
  virtual bool take(void* sample, SampleInfo* info) = 0;
  // Blocks until a sample may be taken or the timeout passes.
  virtual bool wait(std::chrono::nanoseconds timeout) = 0;
  virtual ReaderStatus status() = 0;
};

template <class T>
class Writer {
 public:
  explicit Writer(std::unique_ptr<RawWriter> raw) : raw_(std::move(raw)) {}
  bool write(const T& sample) { return raw_->write(&sample); }
  WriterStatus status() { return raw_->status(); }
  bool wait_for_acknowledgments(std::chrono::nanoseconds timeout) { return raw_->wait_for_acknowledgments(timeout); }
  void flush() { raw_->flush(); }
  // Waits (polling, not for per-sample paths) until `count` readers match.
  bool wait_for_readers(std::int32_t count, std::chrono::nanoseconds timeout);

 private:
  std::unique_ptr<RawWriter> raw_;
};

template <class T>
class Reader {
 public:
  explicit Reader(std::unique_ptr<RawReader> raw) : raw_(std::move(raw)) {}
  bool take(T& sample, SampleInfo* info = nullptr) { return raw_->take(&sample, info); }
  bool wait(std::chrono::nanoseconds timeout) { return raw_->wait(timeout); }
  ReaderStatus status() { return raw_->status(); }
  // Waits (polling, not for per-sample paths) until `count` writers match.
  bool wait_for_writers(std::int32_t count, std::chrono::nanoseconds timeout);

 private:
  std::unique_ptr<RawReader> raw_;
};

class Participant {
 public:
  // Loads the vendor's configuration (see docs/dds-configuration.md) and joins
  // the domain. Throws BusError with the reason when that fails.
  static std::unique_ptr<Participant> create(const ParticipantConfig& config);
  virtual ~Participant() = default;

  Vendor vendor() const { return config_.vendor; }
  int domain_id() const { return config_.domain_id; }
  const std::string& name() const { return config_.name; }

  template <class T>
  Writer<T> create_writer(const WriterOptions& options = {}) {
    const TopicDescriptor& topic = msg::TopicTraits<T>::descriptor();
    TopicQos qos = topic_qos(topic);
    if (options.history_depth > 0 && qos.history == History::keep_last) {
      qos.depth = std::min(qos.depth, options.history_depth);
    }
    return Writer<T>(create_raw_writer(topic, qos, options));
  }
  template <class T>
  Reader<T> create_reader() {
    const TopicDescriptor& topic = msg::TopicTraits<T>::descriptor();
    return Reader<T>(create_raw_reader(topic, topic_qos(topic)));
  }

  virtual std::unique_ptr<RawWriter> create_raw_writer(const TopicDescriptor& topic, const TopicQos& qos,
                                                       const WriterOptions& options) = 0;
  virtual std::unique_ptr<RawReader> create_raw_reader(const TopicDescriptor& topic, const TopicQos& qos) = 0;

  // The other participants on the domain and their endpoints, as discovered
  // so far (ParticipantConfig::observe_discovery; else BusError).
  DomainGraph discovered() {
    if (!config_.observe_discovery) throw BusError("this participant was not made to observe discovery");
    return discovered_by_vendor();
  }

 protected:
  explicit Participant(ParticipantConfig config) : config_(std::move(config)) {}
  virtual DomainGraph discovered_by_vendor() = 0;  // only with observe_discovery

 private:
  ParticipantConfig config_;
};

namespace detail {
template <class Matched>
bool poll_until(Matched matched, std::chrono::nanoseconds timeout) {
  const auto until = std::chrono::steady_clock::now() + timeout;
  while (!matched()) {
    if (std::chrono::steady_clock::now() >= until) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return true;
}
}  // namespace detail

template <class T>
bool Writer<T>::wait_for_readers(std::int32_t count, std::chrono::nanoseconds timeout) {
  return detail::poll_until([&] { return status().matched_readers >= count; }, timeout);
}

template <class T>
bool Reader<T>::wait_for_writers(std::int32_t count, std::chrono::nanoseconds timeout) {
  return detail::poll_until([&] { return status().matched_writers >= count; }, timeout);
}

}  // namespace windpitch::bus
