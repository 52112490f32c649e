#pragma once
// A pitch law from its YAML file (config/controller/*.yaml) and the turbine it
// controls. Every problem is reported with file and key.

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "windpitch/control/mnacc.hpp"
#include "windpitch/control/speed_filter.hpp"
#include "windpitch/control/pitch_law.hpp"
#include "windpitch/turbine/parameters.hpp"

namespace windpitch::control {

// Every law make_law knows, for command lines.
inline const std::vector<std::string>& law_names() {
  static const std::vector<std::string> names{"mnacc", "mnacc_as_printed", "pi", "gspi"};
  return names;
}

// "mnacc", "mnacc_as_printed", "pi" or "gspi"; the law's file is read from
// `config_file` (its `law:` must agree). mnacc_as_printed is the same Mnacc
// class with the paper's law as printed in its file
// (config/controller/mnacc_as_printed.yaml).
std::unique_ptr<PitchLaw> make_law(const std::string& law, const std::string& config_file,
                                   const turbine::TurbineConstants& turbine);

// The same, with the file read once: each call makes a fresh law of those
// parameters (a farm's controller makes one per turbine as it comes).
using LawFactory = std::function<std::unique_ptr<PitchLaw>()>;
LawFactory law_factory(const std::string& law, const std::string& config_file,
                       const turbine::TurbineConstants& turbine);

// Where a law's parameters are, relative to config/: "controller/LAW.yaml".
std::string default_law_file(const std::string& law);

// An MNACC parameter file whose `law:` is `law` (mnacc or mnacc_as_printed).
// Its `speed_filter`, if any, goes to *speed_filter; without that pointer
// a file with one is refused (the filter would be lost: law_factory
// applies it).
MnaccParameters load_mnacc(const std::string& config_file, const turbine::TurbineConstants& turbine,
                           const std::string& law = "mnacc", SpeedFilterSettings* speed_filter = nullptr);

}  // namespace windpitch::control
