#include "service_status.hpp"

#include <unistd.h>

namespace windpitch::services {

msg::DdsVendor to_msg(bus::Vendor vendor) {
  return vendor == bus::Vendor::fastdds ? msg::DdsVendor::VENDOR_FASTDDS : msg::DdsVendor::VENDOR_CYCLONEDDS;
}

StatusAnnouncer::StatusAnnouncer(bus::Participant& participant, const std::string& service_name,
                                 msg::ServiceRole role, msg::ControlLaw law)
    : writer_(participant.create_writer<msg::ServiceStatus>()),
      started_(std::chrono::steady_clock::now()),
      next_(started_) {
  status_.service_name.assign(service_name);
  status_.role = role;
  status_.vendor = to_msg(participant.vendor());
  status_.process_id = static_cast<std::int32_t>(::getpid());
  char host[64] = {};
  ::gethostname(host, sizeof host - 1);
  status_.host_name.assign(host);
  status_.law = law;
}

void StatusAnnouncer::tick(std::uint64_t samples_handled, std::uint64_t deadline_overruns,
                           std::size_t turbine_count) {
  const auto now = std::chrono::steady_clock::now();
  if (now < next_) return;
  next_ = now + std::chrono::seconds(1);
  status_.uptime_s = std::chrono::duration<double>(now - started_).count();
  status_.samples_handled = samples_handled;
  status_.deadline_overruns = deadline_overruns;
  status_.turbine_count = static_cast<std::uint32_t>(turbine_count);
  writer_.write(status_);
  writer_.flush();  // a service that batches its writes sends it now
}

}  // namespace windpitch::services
