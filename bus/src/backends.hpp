#pragma once
// The two vendor backends behind Participant::create. Only the bus sees this.

#include <cstddef>
#include <memory>
#include <string>

#include "windpitch/bus/participant.hpp"

namespace windpitch::bus::detail {

std::unique_ptr<Participant> make_fastdds_participant(const ParticipantConfig& config);
std::unique_ptr<Participant> make_cyclonedds_participant(const ParticipantConfig& config);

// `n` bytes in lower-case hex: GUID prefixes and endpoint keys of discovery.
std::string hex(const unsigned char* bytes, std::size_t n);

}  // namespace windpitch::bus::detail
