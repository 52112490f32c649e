#pragma once
// Every service announces itself on ServiceStatus once a second (the
// console lists them; a service that stops announcing is gone).

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <string>

#include "windpitch/bus/participant.hpp"

namespace windpitch::services {

class StatusAnnouncer {
 public:
  StatusAnnouncer(bus::Participant& participant, const std::string& service_name, msg::ServiceRole role,
                  msg::ControlLaw law);

  // Publishes when a second has passed since the last time. Never blocks.
  // turbine_count: the turbines the service serves or watches now.
  void tick(std::uint64_t samples_handled, std::uint64_t deadline_overruns, std::size_t turbine_count);

 private:
  bus::Writer<msg::ServiceStatus> writer_;
  msg::ServiceStatus status_{};
  std::chrono::steady_clock::time_point started_, next_;
};

msg::DdsVendor to_msg(bus::Vendor vendor);

}  // namespace windpitch::services
