#include "dds_config.hpp"

#include <tinyxml2.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include <system_error>
#include <vector>

#include "windpitch/bus/participant.hpp"
#include "windpitch/config/config_error.hpp"
#include "windpitch/config_path.hpp"

namespace windpitch::bus::detail {
namespace {

namespace fs = std::filesystem;

const char* default_file(Vendor vendor) { return vendor == Vendor::fastdds ? "fastdds.xml" : "cyclonedds.xml"; }

std::string trimmed(const std::string& s) {
  const auto first = s.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) return "";
  return s.substr(first, s.find_last_not_of(" \t\r\n") - first + 1);
}

std::string variable_value(Vendor vendor) {
  const char* value = std::getenv(config_variable(vendor));
  return value == nullptr ? "" : value;
}

std::string from(Vendor vendor) { return std::string(" (from ") + config_variable(vendor) + ")"; }

// The line of the first element named `name` under `e`, 0 if none.
int line_of(const tinyxml2::XMLElement* e, const std::string& name) {
  for (; e != nullptr; e = e->NextSiblingElement()) {
    if (name == e->Name()) return e->GetLineNum();
    if (const int line = line_of(e->FirstChildElement(), name)) return line;
  }
  return 0;
}

int line_of_element(const std::string& file, const std::string& name) {
  tinyxml2::XMLDocument doc;
  if (doc.LoadFile(file.c_str()) != tinyxml2::XML_SUCCESS) return 0;
  return line_of(doc.FirstChildElement(), name);
}

}  // namespace

std::vector<std::string> config_files(Vendor vendor, const std::string& value) {
  std::vector<std::string> files;
  if (vendor == Vendor::fastdds) {
    if (!trimmed(value).empty()) files.push_back(trimmed(value));
    return files;
  }
  std::size_t start = 0;
  while (start <= value.size()) {
    const std::size_t comma = std::min(value.find(',', start), value.size());
    std::string item = trimmed(value.substr(start, comma - start));
    if (item.rfind("file://", 0) == 0) item = item.substr(7);
    if (!item.empty() && item.front() != '<') files.push_back(item);
    start = comma + 1;
  }
  return files;
}

void check_config_files(Vendor vendor) {
  for (const std::string& file : config_files(vendor, variable_value(vendor))) {
    if (!std::ifstream(file)) {
      throw config::ConfigError(file + ": cannot open: " + std::strerror(errno) + from(vendor));
    }
    tinyxml2::XMLDocument doc;
    if (doc.LoadFile(file.c_str()) != tinyxml2::XML_SUCCESS) {
      throw config::ConfigError(file + ":" + std::to_string(doc.ErrorLineNum()) + ": not well-formed XML: " +
                                doc.ErrorName() + from(vendor));
    }
  }
}

void refuse_security(Vendor vendor, const std::string& identity_certificate,
                     const std::vector<std::string>& complaints) {
  const std::string who = vendor == Vendor::fastdds ? "Fast DDS" : "Cyclone DDS";
  const std::string dir = std::filesystem::path(identity_certificate).parent_path().string();
  // Fast DDS 2.9.1 logs some refusals (a certificate that is no PEM) with an empty message.
  const auto said = std::find_if(complaints.begin(), complaints.end(), [](const std::string& c) {
    return !trimmed(c).empty();
  });
  throw config::ConfigError("DDS Security: " + dir + ": " + who + " refused it" +
                            (said == complaints.end() ? std::string(" without saying why") : ": " + trimmed(*said)) +
                            " (a certificate, key or signed document it does not accept, or no grant for this "
                            "identity on this domain; docs/security.md)");
}

void refuse_config(Vendor vendor, const std::vector<std::string>& complaints) {
  const std::vector<std::string> files = config_files(vendor, variable_value(vendor));
  const std::string file = files.empty() ? variable_value(vendor) : files.front();
  const std::string who = vendor == Vendor::fastdds ? "Fast DDS" : "Cyclone DDS";
  // Cyclone: "config: //CycloneDDS/Domain/General: Bogus: unknown element (file:///x.xml line 15)"
  static const std::regex cyclone(R"(config: (.*) \((?:file://)?(.*) line (\d+)\))");
  // Fast DDS: "Not expected tag: 'bogus'", "<useBuiltinTransports> getXMLBool XML_ERROR!",
  // "Invalid element found into 'rtpsParticipantAttributesType'. Name: bogus"
  static const std::regex fastdds_tag(R"(Not expected tag: '([^']+)'|^<([^>]+)> getXML|Invalid element .*Name: (\S+))");
  for (const std::string& c : complaints) {
    std::smatch m;
    if (std::regex_search(c, m, cyclone)) {
      throw config::ConfigError(m[2].str() + ":" + m[3].str() + ": " + trimmed(m[1].str()) + " (" + who + ", from " +
                                config_variable(vendor) + ")");
    }
    if (std::regex_search(c, m, fastdds_tag)) {
      const std::string tag = m[1].matched ? m[1].str() : m[2].matched ? m[2].str() : m[3].str();
      const int line = line_of_element(file, tag);
      throw config::ConfigError(file + ":" + (line > 0 ? std::to_string(line) : "?") + ": " + tag + ": " +
                                trimmed(c) + " (" + who + ", from " + config_variable(vendor) + ")");
    }
  }
  throw config::ConfigError(file + ": " + who + " refused it" +
                            (complaints.empty() ? std::string(" without saying why") : ": " + trimmed(complaints.front())) +
                            from(vendor));
}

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
