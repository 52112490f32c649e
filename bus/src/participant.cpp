#include "windpitch/bus/participant.hpp"

#include "backends.hpp"
#include "dds_config.hpp"

namespace windpitch::bus {

std::unique_ptr<Participant> Participant::create(const ParticipantConfig& config) {
  if (config.domain_id < 0 || config.domain_id > kMaxDomainId) {
    throw BusError("DDS domain " + std::to_string(config.domain_id) + " is out of range: use 0 to " +
                   std::to_string(kMaxDomainId));
  }
  detail::select_config(config.vendor);
  switch (config.vendor) {
    case Vendor::fastdds:
      return detail::make_fastdds_participant(config);
    case Vendor::cyclonedds:
      return detail::make_cyclonedds_participant(config);
  }
  throw BusError("unknown DDS vendor");
}

}  // namespace windpitch::bus
