#pragma once
// A pitch law from its YAML file (config/controller/*.yaml) and the turbine it
// controls. Every problem is reported with file and key.

#include <memory>
#include <string>
#include <vector>

#include "windpitch/control/mnacc.hpp"
#include "windpitch/control/pitch_law.hpp"
#include "windpitch/plant/setup.hpp"

namespace windpitch::control {

// Every law make_law knows, for command lines.
inline const std::vector<std::string>& law_names() {
  static const std::vector<std::string> names{"mnacc", "mnacc_as_printed", "pi", "gspi"};
  return names;
}

// "mnacc", "mnacc_as_printed", "pi" or "gspi"; the law's file is read from
// `config_file` (its `law:` must agree, except that mnacc_as_printed reads
// mnacc's file and sets the as-printed variant).
std::unique_ptr<PitchLaw> make_law(const std::string& law, const std::string& config_file,
                                   const plant::TurbineSetup& turbine);

// Where a law's parameters are, relative to config/: "controller/LAW.yaml"
// (mnacc_as_printed reads mnacc's).
std::string default_law_file(const std::string& law);

MnaccParameters load_mnacc(const std::string& config_file, const plant::TurbineSetup& turbine);

}  // namespace windpitch::control
