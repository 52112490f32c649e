#include "dds_config.hpp"

#include <cstdlib>
#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

#include "windpitch/bus/participant.hpp"
#include "windpitch/config_path.hpp"

namespace windpitch::bus::detail {
namespace {

namespace fs = std::filesystem;

const char* default_file(Vendor vendor) { return vendor == Vendor::fastdds ? "fastdds.xml" : "cyclonedds.xml"; }

}  // namespace

const char* config_variable(Vendor vendor) {
  return vendor == Vendor::fastdds ? "FASTRTPS_DEFAULT_PROFILES_FILE" : "CYCLONEDDS_URI";
}

std::string select_config(Vendor vendor) {
  const char* variable = config_variable(vendor);
  if (const char* value = std::getenv(variable); value && *value) {
    return std::string(variable) + "=" + value + " (from the environment)";
  }
  const std::string relative = std::string("dds/") + default_file(vendor);
  std::string searched;
  for (const std::string& dir : config_dirs()) {
    const fs::path file = fs::path(dir) / relative;
    std::error_code ec;
    if (fs::is_regular_file(file, ec)) {
      const std::string path = fs::weakly_canonical(file, ec).string();
      const std::string value = vendor == Vendor::fastdds ? path : "file://" + path;
      ::setenv(variable, value.c_str(), 1);
      return std::string(variable) + "=" + value + " (windpitch default)";
    }
    searched += "\n  " + file.string();
  }
  throw BusError(std::string("no ") + to_string(vendor) + " configuration: " + variable +
                 " is not set and windpitch's default is not in any of:" + searched +
                 "\nSet " + variable + " or WINDPITCH_CONFIG_DIR. windpitch does not start on the vendor's own "
                 "defaults, which send discovery traffic on every network interface.");
}

}  // namespace windpitch::bus::detail
