#pragma once
// What the bus knows of one topic type: its names and, opaque to everyone but
// the vendor backends, how each vendor handles it. The generated topics.cpp
// defines one descriptor per IDL struct.

#include <cstddef>

namespace windpitch::bus {

namespace detail {
struct FastddsTypeHooks;     // defined in bus/src/fastdds/type_hooks.hpp
struct CycloneddsTypeHooks;  // defined in bus/src/cyclonedds/type_hooks.hpp
}  // namespace detail

struct TopicDescriptor {
  const char* topic_name;   // DDS topic name, e.g. "windpitch/Measurement"
  const char* type_name;    // DDS type name, e.g. "windpitch::Measurement" (both vendors agree)
  std::size_t sample_size;  // sizeof the neutral struct [bytes]
  const detail::FastddsTypeHooks* fastdds;
  const detail::CycloneddsTypeHooks* cyclonedds;
};

}  // namespace windpitch::bus
