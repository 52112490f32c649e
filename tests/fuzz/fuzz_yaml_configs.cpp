// libFuzzer: any bytes as each YAML configuration kind (turbine, scenario,
// MNACC law, monitor). A loader may refuse them only with config::ConfigError
// (status 2 and a message naming file, line and key): any other exception,
// a crash or undefined behaviour is a bug.

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <string>

#include "windpitch/config/config_error.hpp"
#include "windpitch/config_path.hpp"
#include "windpitch/control/law_config.hpp"
#include "windpitch/monitor/monitor_config.hpp"
#include "windpitch/plant/setup.hpp"

namespace {

const std::string& input_file() {
  static const std::string path = "/tmp/windpitch_fuzz_yaml_" + std::to_string(::getpid()) + ".yaml";
  return path;
}

template <class F>
void expect_clear_error(const char* kind, F&& load) {
  try {
    load();
  } catch (const windpitch::config::ConfigError&) {
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: not a configuration error: %s\n", kind, e.what());
    std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::ofstream(input_file(), std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(data),
                                                                          static_cast<std::streamsize>(size));
  using namespace windpitch;
  static const plant::TurbineSetup benchmark = plant::load_turbine(config_file("turbine/benchmark_4p8mw.yaml"));
  expect_clear_error("turbine", [] { plant::load_turbine(input_file()); });
  expect_clear_error("scenario", [] { plant::load_scenario(input_file()); });
  expect_clear_error("law", [] { control::load_mnacc(input_file(), plant::turbine_constants(benchmark)); });
  expect_clear_error("monitor", [] { monitor::load_monitor_config(input_file()); });
  return 0;
}
