#pragma once
// The two vendor backends behind Participant::create. Only the bus sees this.

#include <memory>

#include "windpitch/bus/participant.hpp"

namespace windpitch::bus::detail {

std::unique_ptr<Participant> make_fastdds_participant(const ParticipantConfig& config);
std::unique_ptr<Participant> make_cyclonedds_participant(const ParticipantConfig& config);

}  // namespace windpitch::bus::detail
