#pragma once
// Which vendor configuration file a participant starts with.
//
// Each vendor reads its usual variable: FASTRTPS_DEFAULT_PROFILES_FILE (Fast
// DDS) and CYCLONEDDS_URI (Cyclone). When the user has set it, that is used.
// Otherwise windpitch sets it to the file it ships in config/dds/, which keeps
// all traffic on loopback. When that file cannot be found the participant is
// not created: the vendors' own defaults send discovery multicast on every
// interface.

#include <string>

#include "windpitch/bus/vendor.hpp"

namespace windpitch::bus::detail {

// The environment variable the vendor reads its configuration from.
const char* config_variable(Vendor vendor);

// Sets the variable when the user has not, and says which configuration is in
// force ("FASTRTPS_DEFAULT_PROFILES_FILE=/path (windpitch default)"). Throws
// BusError when no configuration can be found.
std::string select_config(Vendor vendor);

}  // namespace windpitch::bus::detail
