#pragma once
// PitchCommand's QoS with the vendors' EXCLUSIVE ownership, as hot standby
// would use it if the plant left the choice to DDS.

#include "windpitch/bus/participant.hpp"

namespace windpitch::test {

inline const bus::TopicQos& exclusive_command_qos() {
  static const bus::TopicQos q = [] {
    bus::TopicQos t = bus::topic_qos(msg::TopicTraits<msg::PitchCommand>::descriptor());
    t.ownership = bus::Ownership::exclusive;
    t.depth = 1;
    return t;
  }();
  return q;
}

}  // namespace windpitch::test
