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

}  // namespace

DisconSettings load_discon_settings(const std::string& path) {
  const config::YamlMap top = config::YamlMap::load_file(path);
  DisconSettings s;
  s.file = path;
  s.law = top.choice("law", control::law_names());
  s.law_file = existing_file(top, "law_file");
  s.turbine_file = existing_file(top, "turbine");
  s.sample_time_s = top.number_or("sample_time_s", 0.0, config::between(0.0, 1.0));
  s.torque_demand = top.boolean_or("torque_demand", true);
  s.signals_csv = top.boolean_or("signals_csv", false);
  top.finish();
  return s;
}

}  // namespace windpitch::discon
