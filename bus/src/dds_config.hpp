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
#include <vector>

#include "windpitch/bus/vendor.hpp"

namespace windpitch::bus::detail {

// The environment variable the vendor reads its configuration from.
const char* config_variable(Vendor vendor);

// Sets the variable when the user has not, and says which configuration is in
// force ("FASTRTPS_DEFAULT_PROFILES_FILE=/path (windpitch default)"). Throws
// BusError when no configuration can be found.
std::string select_config(Vendor vendor);

// The files the vendor's variable names: Fast DDS one path; CYCLONEDDS_URI a
// comma-separated list, each a path or file://path (inline XML names none).
std::vector<std::string> config_files(Vendor vendor, const std::string& value);

// Before a vendor reads them: each file of the variable exists and is
// well-formed XML. Throws config::ConfigError (exit status 2) naming the file
// and the line ("/etc/x.xml:12: not well-formed XML: ... (from CYCLONEDDS_URI)").
void check_config_files(Vendor vendor);

// A vendor's own complaints about its configuration (its log, captured while
// it read the file again) as one config::ConfigError naming the file, the
// line and the key: Cyclone's say "(file://F line N)"; Fast DDS's name only
// the element, whose first line in the file is looked up. Empty `complaints`:
// a message saying the vendor refused the file without saying why.
[[noreturn]] void refuse_config(Vendor vendor, const std::vector<std::string>& complaints);
// The same for DDS Security's files: a vendor that refused the participant's
// identity or documents, its first complaint, as one config::ConfigError
// naming the directory ("DDS Security: /x/plant: Fast DDS refused it: ...").
[[noreturn]] void refuse_security(Vendor vendor, const std::string& identity_certificate,
                                  const std::vector<std::string>& complaints);

}  // namespace windpitch::bus::detail
