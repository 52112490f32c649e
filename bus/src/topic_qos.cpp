// The QoS of every windpitch topic: the one place where it is decided.
// docs/topics.md explains the choices; `windpitch topics` prints this table.

#include <array>
#include <stdexcept>
#include <string>
#include <string_view>

#include "windpitch/bus/qos.hpp"

namespace windpitch::bus {
namespace {

using std::chrono::milliseconds;
using std::chrono::seconds;

// How long a silent writer of a periodic stream counts as alive. The loops run
// at 100 Hz, so a second is a hundred missed samples: a process that is gone.
constexpr auto kLiveliness = seconds(1);
// The 100 Hz streams (and up to ten times faster with --speed) count as stale
// after ten missed periods at 100 Hz.
constexpr auto kStreamDeadline = milliseconds(100);

TopicQos qos(Reliability r, Durability d, History h, std::int32_t depth, std::chrono::nanoseconds deadline,
             std::chrono::nanoseconds lease, std::string_view why) {
  TopicQos q;
  q.reliability = r;
  q.durability = d;
  q.history = h;
  q.depth = depth;
  q.deadline = deadline;
  q.liveliness_lease = lease;
  q.why = why;
  return q;
}

struct Entry {
  std::string_view topic_name;
  TopicQos qos;
};

const std::array<Entry, 9>& table() {
  using R = Reliability;
  using D = Durability;
  using H = History;
  static const std::array<Entry, 9> entries{{
      {"windpitch/Measurement",
       qos(R::reliable, D::volatile_, H::keep_last, 16, kStreamDeadline, kLiveliness,
           "The control loop's input. Keep-last 16 (0.16 s at 100 Hz): a controller that falls behind for a "
           "moment still steps its law through every sample, where one overwritten unread would step it once for "
           "two periods and a standby's command would fly apart by degrees (docs/reliability.md); its answers to "
           "the older ones are late, not applied. Reliable: the one sample a lockstep plant waits on is repaired "
           "if a datagram is lost, instead of stalling the loop until a timeout.")},
      {"windpitch/PitchCommand",
       qos(R::reliable, D::volatile_, H::keep_last, 8, kStreamDeadline, kLiveliness,
           "The control loop's output, answering one Measurement. Keep-last 8 per turbine: the answers of every "
           "standby controller to one sample are all kept, and the plant applies the strongest controller in "
           "command (plant/command_arbiter.hpp): the vendors' exclusive ownership hands over only after a "
           "deadline or lease, too late for the loop (docs/reliability.md).")},
      {"windpitch/PlantTruth",
       qos(R::reliable, D::transient_local, H::keep_last, 1000, kStreamDeadline, kLiveliness,
           "Every sample counts for the monitor's statistics: reliable with 10 s of history at 100 Hz, so a "
           "reader that falls behind for a moment loses nothing and the plant never blocks. Transient-local "
           "with that history: discovery is not symmetric, and a reader the plant has matched may match the "
           "plant a moment later; it still gets every sample from the first (and a late console the last 10 s).")},
      {"windpitch/ControllerState",
       qos(R::reliable, D::transient_local, H::keep_last, 1000, kStreamDeadline, kLiveliness,
           "Every step is checked against its constraints: as PlantTruth.")},
      {"windpitch/FaultCommand",
       qos(R::reliable, D::volatile_, H::keep_last, 32, std::chrono::nanoseconds(0), std::chrono::nanoseconds(0),
           "An order, given once: reliable, and a burst of orders is queued, not overwritten. Volatile: a plant "
           "that starts later does not replay old orders.")},
      {"windpitch/Alarm",
       qos(R::reliable, D::transient_local, H::keep_last, 1, std::chrono::nanoseconds(0), kLiveliness,
           "The present state of each (turbine, kind) alarm. Transient-local: a console that starts late "
           "receives every alarm still active.")},
      {"windpitch/AlarmAck",
       qos(R::reliable, D::volatile_, H::keep_last, 32, std::chrono::nanoseconds(0), std::chrono::nanoseconds(0),
           "An operator's acknowledgement, given once: as FaultCommand.")},
      {"windpitch/MonitorReport",
       qos(R::reliable, D::transient_local, H::keep_last, 1, std::chrono::nanoseconds(0), kLiveliness,
           "The latest statistics per turbine; a late reader gets them at once.")},
      {"windpitch/ServiceStatus",
       qos(R::reliable, D::transient_local, H::keep_last, 1, seconds(3), seconds(3),
           "Once a second per service; transient-local so a late console lists every service at once, and "
           "three silent seconds mark a service as gone.")},
  }};
  return entries;
}

}  // namespace

const TopicQos& topic_qos(const TopicDescriptor& topic) {
  for (const Entry& e : table()) {
    if (e.topic_name == topic.topic_name) return e.qos;
  }
  throw std::logic_error(std::string("no QoS is set for topic ") + topic.topic_name +
                         " (add it to bus/src/topic_qos.cpp)");
}

const char* to_string(Reliability r) { return r == Reliability::reliable ? "reliable" : "best-effort"; }
const char* to_string(Durability d) { return d == Durability::transient_local ? "transient-local" : "volatile"; }
const char* to_string(History h) { return h == History::keep_all ? "keep-all" : "keep-last"; }
const char* to_string(Ownership o) { return o == Ownership::exclusive ? "exclusive" : "shared"; }

}  // namespace windpitch::bus
