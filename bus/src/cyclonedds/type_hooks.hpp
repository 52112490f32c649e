#pragma once
// How the Cyclone DDS backend handles one topic type: the idlc descriptor. The
// generated cyclonedds_hooks.cpp proves at compile time that the neutral
// struct has idlc's memory layout, so samples are written and taken in place.

#include <dds/dds.h>

namespace windpitch::bus::detail {

struct CycloneddsTypeHooks {
  const dds_topic_descriptor_t* descriptor;
};

}  // namespace windpitch::bus::detail
