#pragma once
// The QoS of every topic, decided once, in bus/src/topic_qos.cpp. Both vendor
// backends translate this one description, so writers and readers of either
// vendor always agree. `windpitch topics` prints the table.

#include <chrono>
#include <cstdint>
#include <string_view>

#include "windpitch/bus/topic_descriptor.hpp"

namespace windpitch::bus {

enum class Reliability { best_effort, reliable };
enum class Durability { volatile_, transient_local };
enum class History { keep_last, keep_all };
enum class Ownership { shared, exclusive };

struct TopicQos {
  Reliability reliability = Reliability::reliable;
  Durability durability = Durability::volatile_;
  History history = History::keep_last;
  std::int32_t depth = 1;                      // samples kept per instance (keep_last)
  std::chrono::nanoseconds deadline{0};        // longest gap between samples of an instance; 0: none
  std::chrono::nanoseconds liveliness_lease{0};  // writer counts as gone after this silence; 0: never
  Ownership ownership = Ownership::shared;     // exclusive: only the strongest writer is heard
  std::string_view why;                        // the reason for these choices, for people
};

// The QoS of a topic. Throws std::logic_error for a topic with no entry (a
// test checks that every IDL topic has one).
const TopicQos& topic_qos(const TopicDescriptor& topic);

const char* to_string(Reliability);
const char* to_string(Durability);
const char* to_string(History);
const char* to_string(Ownership);

}  // namespace windpitch::bus
