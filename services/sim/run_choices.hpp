#pragma once
// What `windpitch sim` and `windpitch montecarlo` choose alike from their
// command lines: the law (built in, or a DISCON library), its parameter file
// for a noise set, and the command delay.

#include <memory>
#include <string>

#include <CLI/CLI.hpp>

#include "windpitch/study/closed_loop.hpp"
#include "windpitch/plant/setup.hpp"
#include "windpitch/turbine/parameters.hpp"

namespace windpitch::services {

// `override` if given; else controller/LAW_setN.yaml where the config has one
// (the law's estimators matched to that set's sensor noise), else the law's
// default file.
std::string law_file_for(const std::string& law, int noise_set, const std::string& override_file);

// The law of a run: a built-in one by name, or a DISCON library as the law
// (--discon, --discon-infile), either seen through single precision if asked.
struct LawChoice {
  std::string law = "mnacc";
  std::string law_config;  // the built-in law's file (default: law_file_for)
  std::string discon_library, discon_infile;
  bool single_precision = false;
  bool discon() const { return !discon_library.empty(); }
  std::string label() const { return discon() ? "discon" : law; }
};
void add_law_options(CLI::App& cmd, LawChoice& choice);
// `law_file` is the built-in law's; `outname` is a DISCON library's
// avcOUTNAME (where it may write its own files).
std::unique_ptr<control::PitchLaw> make_run_law(const LawChoice& choice, const std::string& law_file,
                                                const turbine::TurbineConstants& turbine, const std::string& outname);

// --command-delay: the scenario's command_delay_samples, overridden.
void add_command_delay_option(CLI::App& cmd, int& samples);




}  // namespace windpitch::services
