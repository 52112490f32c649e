#include "windpitch/discon/discon_settings.hpp"

#include <filesystem>

#include "windpitch/config/yaml_reader.hpp"
#include "windpitch/control/law_config.hpp"

namespace windpitch::discon {
namespace {

std::string existing_file(const config::YamlMap& top, const std::string& key) {
  const std::string path = top.path(key);
  if (!std::filesystem::is_regular_file(path)) top.fail(key, "no such file: " + path);
  return path;
}

BridgeSettings read_bridge(const config::YamlMap& m) {
  BridgeSettings b;
  b.enabled = true;
  b.participant.vendor = *bus::parse_vendor(m.choice_or("dds", "fastdds", bus::vendor_names()));
  b.participant.domain_id = static_cast<int>(m.integer_or("domain_id", 0, config::between(0, bus::kMaxDomainId)));
  b.participant.name = m.text_or("name", "discon-bridge");
  if (b.participant.name.empty() || b.participant.name.size() > 31) m.fail("name", "must be 1 to 31 characters");
  if (m.has("secure")) {
    try {
      b.participant.security = bus::security_files(m.path("secure"));
    } catch (const bus::BusError& e) {
      m.fail("secure", e.what());
    }
  }
  b.turbine_id = static_cast<std::uint32_t>(m.integer_or("turbine_id", 1, config::between(0, 4294967295.0)));
  b.timeout_s = m.number_or("timeout_s", 0.05, {0.0, 10.0, true});
  b.connect_timeout_s = m.number_or("connect_timeout_s", 10.0, {0.0, 600.0, true});
  b.truth_readers = static_cast<int>(m.integer_or("truth_readers", 0, config::between(0, 100)));
  m.finish();
  return b;
}

}  // namespace

DisconSettings load_discon_settings(const std::string& path) {
  const config::YamlMap top = config::YamlMap::load_file(path);
  DisconSettings s;
  s.file = path;
  s.bridge.enabled = top.has("bridge");
  if (s.bridge.enabled) {
    if (top.has("law")) top.fail("law", "in bridge mode the controller service's law answers: no law here");
    if (top.has("law_file")) top.fail("law_file", "in bridge mode the controller service's law answers: no law here");
    s.bridge = read_bridge(top.map("bridge"));
  } else {
    s.law = top.choice("law", control::law_names());
    s.law_file = existing_file(top, "law_file");
  }
  s.turbine_file = existing_file(top, "turbine");
  s.sample_time_s = top.number_or("sample_time_s", 0.0, config::between(0.0, 1.0));
  s.torque_demand = top.boolean_or("torque_demand", true);
  s.signals_csv = top.boolean_or("signals_csv", false);
  top.finish();
  return s;
}

}  // namespace windpitch::discon
