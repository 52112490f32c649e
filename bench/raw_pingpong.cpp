// The raw DDS round trip the loop is measured against: a Measurement-sized
// sample out and a PitchCommand-sized one back, between two processes, with
// the vendor's own API and the IDL's generated types, without windpitch's
// layers (no bus, no checks, no second topic per sample). Reliable,
// volatile, keep-last 1 out and 8 back, as the loop's topics.
//
//   windpitch_raw_pingpong fastdds|cyclonedds ping|pong DOMAIN SAMPLES PERIOD_US
//
// ping writes SAMPLES samples, one every PERIOD_US (0: back to back), each
// after the answer to the one before, and prints one line:
//   raw VENDOR: N round trips [us]: p50 X, p90 X, p99 X, p99.9 X, max X
// pong answers every sample until the last one (or 10 s of silence).
// Both need their vendor's configuration in the environment
// (FASTRTPS_DEFAULT_PROFILES_FILE, CYCLONEDDS_URI: loopback only, as
// `windpitch bench loop` sets them); neither starts on the vendor's defaults.

#include <dds/dds.h>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <time.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <thread>

#include "cyclonedds/windpitch.h"             // Cyclone's generated C types
#include "fastdds/windpitchPubSubTypes.h"     // Fast DDS's generated types
#include "windpitch/latency_histogram.hpp"

namespace {

using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

struct Options {
  bool ping = false;
  int domain = 0;
  long samples = 0;
  long period_us = 0;
};

void sleep_until(timespec& next, long period_us) {
  next.tv_nsec += period_us * 1000;
  while (next.tv_nsec >= 1000000000L) {
    next.tv_nsec -= 1000000000L;
    ++next.tv_sec;
  }
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &next, nullptr) != 0) {
  }
}

void print(const char* vendor, const windpitch::LatencyHistogram& h) {
  const windpitch::LatencyPercentiles p = h.percentiles();
  std::printf("raw %s: %llu round trips [us]: p50 %.1f, p90 %.1f, p99 %.1f, p99.9 %.1f, max %.1f\n", vendor,
              static_cast<unsigned long long>(p.count), p.p50_s * 1e6, p.p90_s * 1e6, p.p99_s * 1e6, p.p999_s * 1e6,
              p.max_s * 1e6);
}

// The ping side's loop, for either vendor: write(k), wait for answer k.
template <class Write, class AwaitAnswer>
int ping(const char* vendor, const Options& o, Write write, AwaitAnswer await_answer) {
  windpitch::LatencyHistogram h;
  timespec next{};
  clock_gettime(CLOCK_MONOTONIC, &next);
  for (long k = 0; k < o.samples; ++k) {
    const auto sent = Clock::now();
    write(static_cast<unsigned long long>(k));
    if (!await_answer(static_cast<unsigned long long>(k))) {
      std::fprintf(stderr, "raw %s: no answer to sample %ld in 5 s\n", vendor, k);
      return 1;
    }
    h.add(std::chrono::duration<double>(Clock::now() - sent).count());
    if (o.period_us > 0) sleep_until(next, o.period_us);
  }
  print(vendor, h);
  return 0;
}

int run_cyclonedds(const Options& o) {
  const dds_entity_t participant = dds_create_participant(static_cast<dds_domainid_t>(o.domain), nullptr, nullptr);
  if (participant < 0) return 2;
  dds_qos_t* out_qos = dds_create_qos();
  dds_qset_reliability(out_qos, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  dds_qset_history(out_qos, DDS_HISTORY_KEEP_LAST, 1);
  dds_qos_t* back_qos = dds_create_qos();
  dds_qset_reliability(back_qos, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  dds_qset_history(back_qos, DDS_HISTORY_KEEP_LAST, 8);
  const dds_entity_t out = dds_create_topic(participant, &windpitch_Measurement_desc, "raw/Measurement", out_qos, nullptr);
  const dds_entity_t back =
      dds_create_topic(participant, &windpitch_PitchCommand_desc, "raw/PitchCommand", back_qos, nullptr);
  const dds_entity_t writer = dds_create_writer(participant, o.ping ? out : back, o.ping ? out_qos : back_qos, nullptr);
  const dds_entity_t reader = dds_create_reader(participant, o.ping ? back : out, o.ping ? back_qos : out_qos, nullptr);
  const dds_entity_t waitset = dds_create_waitset(participant);
  dds_waitset_attach(waitset, dds_create_readcondition(reader, DDS_ANY_STATE), 0);
  // Both ends matched before the first sample.
  for (auto until = Clock::now() + 30s; Clock::now() < until;) {
    dds_publication_matched_status_t w{};
    dds_subscription_matched_status_t r{};
    dds_get_publication_matched_status(writer, &w);
    dds_get_subscription_matched_status(reader, &r);
    if (w.current_count > 0 && r.current_count > 0) break;
    std::this_thread::sleep_for(10ms);
  }
  std::this_thread::sleep_for(300ms);
  windpitch_Measurement m{};
  windpitch_PitchCommand c{};
  dds_sample_info_t info;
  int status = 0;
  if (o.ping) {
    status = ping("cyclonedds", o, [&](unsigned long long k) {
      m.sample_sequence = k;
      dds_write(writer, &m);
    }, [&](unsigned long long k) {
      for (auto until = Clock::now() + 5s; Clock::now() < until;) {
        dds_waitset_wait(waitset, nullptr, 0, DDS_MSECS(100));
        void* sample = &c;
        while (dds_take(reader, &sample, &info, 1, 1) > 0) {
          if (info.valid_data && c.measurement_sequence == k) return true;
        }
      }
      return false;
    });
  } else {
    for (auto quiet_until = Clock::now() + 10s; Clock::now() < quiet_until;) {
      dds_waitset_wait(waitset, nullptr, 0, DDS_MSECS(100));
      void* sample = &m;
      bool last = false;
      while (dds_take(reader, &sample, &info, 1, 1) > 0) {
        if (!info.valid_data) continue;
        c.measurement_sequence = m.sample_sequence;
        dds_write(writer, &c);
        quiet_until = Clock::now() + 10s;
        last = last || static_cast<long>(m.sample_sequence) + 1 >= o.samples;
      }
      if (last) {
        std::this_thread::sleep_for(500ms);  // the last answer's acknowledgement
        break;
      }
    }
  }
  dds_delete_qos(out_qos);
  dds_delete_qos(back_qos);
  dds_delete(participant);
  return status;
}

int run_fastdds(const Options& o) {
  namespace dds = eprosima::fastdds::dds;
  dds::DomainParticipant* participant =
      dds::DomainParticipantFactory::get_instance()->create_participant(o.domain, dds::PARTICIPANT_QOS_DEFAULT);
  if (participant == nullptr) return 2;
  dds::TypeSupport out_type(new windpitch::MeasurementPubSubType());
  dds::TypeSupport back_type(new windpitch::PitchCommandPubSubType());
  out_type.register_type(participant);
  back_type.register_type(participant);
  dds::Topic* out = participant->create_topic("raw/Measurement", out_type.get_type_name(), dds::TOPIC_QOS_DEFAULT);
  dds::Topic* back = participant->create_topic("raw/PitchCommand", back_type.get_type_name(), dds::TOPIC_QOS_DEFAULT);
  dds::Publisher* publisher = participant->create_publisher(dds::PUBLISHER_QOS_DEFAULT);
  dds::Subscriber* subscriber = participant->create_subscriber(dds::SUBSCRIBER_QOS_DEFAULT);
  auto qos_of = [](int depth, auto qos) {
    qos.reliability().kind = dds::RELIABLE_RELIABILITY_QOS;
    qos.durability().kind = dds::VOLATILE_DURABILITY_QOS;
    qos.history().kind = dds::KEEP_LAST_HISTORY_QOS;
    qos.history().depth = depth;
    return qos;
  };
  dds::DataWriter* writer = publisher->create_datawriter(
      o.ping ? out : back, qos_of(o.ping ? 1 : 8, dds::DataWriterQos(dds::DATAWRITER_QOS_DEFAULT)));
  dds::DataReader* reader = subscriber->create_datareader(
      o.ping ? back : out, qos_of(o.ping ? 8 : 1, dds::DataReaderQos(dds::DATAREADER_QOS_DEFAULT)));
  for (auto until = Clock::now() + 30s; Clock::now() < until;) {
    dds::PublicationMatchedStatus w;
    dds::SubscriptionMatchedStatus r;
    writer->get_publication_matched_status(w);
    reader->get_subscription_matched_status(r);
    if (w.current_count > 0 && r.current_count > 0) break;
    std::this_thread::sleep_for(10ms);
  }
  std::this_thread::sleep_for(300ms);
  windpitch::Measurement m;
  windpitch::PitchCommand c;
  dds::SampleInfo info;
  int status = 0;
  if (o.ping) {
    status = ping("fastdds", o, [&](unsigned long long k) {
      m.sample_sequence(k);
      writer->write(&m);
    }, [&](unsigned long long k) {
      for (auto until = Clock::now() + 5s; Clock::now() < until;) {
        reader->wait_for_unread_message(eprosima::fastrtps::Duration_t(0, 100000000));
        while (reader->take_next_sample(&c, &info) == ReturnCode_t::RETCODE_OK) {
          if (info.valid_data && c.measurement_sequence() == k) return true;
        }
      }
      return false;
    });
  } else {
    for (auto quiet_until = Clock::now() + 10s; Clock::now() < quiet_until;) {
      reader->wait_for_unread_message(eprosima::fastrtps::Duration_t(0, 100000000));
      bool last = false;
      while (reader->take_next_sample(&m, &info) == ReturnCode_t::RETCODE_OK) {
        if (!info.valid_data) continue;
        c.measurement_sequence(m.sample_sequence());
        writer->write(&c);
        quiet_until = Clock::now() + 10s;
        last = last || static_cast<long>(m.sample_sequence()) + 1 >= o.samples;
      }
      if (last) {
        std::this_thread::sleep_for(500ms);
        break;
      }
    }
  }
  participant->delete_contained_entities();
  dds::DomainParticipantFactory::get_instance()->delete_participant(participant);
  return status;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 6 || (std::strcmp(argv[2], "ping") != 0 && std::strcmp(argv[2], "pong") != 0)) {
    std::fprintf(stderr, "usage: windpitch_raw_pingpong fastdds|cyclonedds ping|pong DOMAIN SAMPLES PERIOD_US\n");
    return 64;
  }
  const std::string vendor = argv[1];
  const char* variable = vendor == "fastdds" ? "FASTRTPS_DEFAULT_PROFILES_FILE" : "CYCLONEDDS_URI";
  if (vendor != "fastdds" && vendor != "cyclonedds") {
    std::fprintf(stderr, "windpitch_raw_pingpong: unknown vendor %s\n", argv[1]);
    return 64;
  }
  if (std::getenv(variable) == nullptr || *std::getenv(variable) == '\0') {
    std::fprintf(stderr, "windpitch_raw_pingpong: %s is not set; refusing the vendor's defaults (every interface)\n",
                 variable);
    return 2;
  }
  Options o;
  o.ping = std::strcmp(argv[2], "ping") == 0;
  o.domain = std::atoi(argv[3]);
  o.samples = std::atol(argv[4]);
  o.period_us = std::atol(argv[5]);
  if (o.samples < 1 || o.period_us < 0 || o.domain < 0 || o.domain > 232) {
    std::fprintf(stderr, "windpitch_raw_pingpong: SAMPLES must be at least 1, PERIOD_US at least 0, DOMAIN 0 to 232\n");
    return 64;
  }
  return vendor == "fastdds" ? run_fastdds(o) : run_cyclonedds(o);
}
