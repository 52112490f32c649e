#include "run_choices.hpp"

#include <cstdlib>
#include <filesystem>

#include "windpitch/config_path.hpp"
#include "windpitch/control/law_config.hpp"
#include "windpitch/discon/discon_law.hpp"
#include "windpitch/plant/setup.hpp"
#include "windpitch/units.hpp"

namespace windpitch::services {

std::string law_file_for(const std::string& law, int noise_set, const std::string& override_file) {
  if (!override_file.empty()) return config_file(override_file);
  const std::string base = control::default_law_file(law);  // controller/LAW.yaml
  const std::string for_set = base.substr(0, base.size() - 5) + "_set" + std::to_string(noise_set) + ".yaml";
  const std::string found = config_file(for_set);
  return std::filesystem::exists(found) ? found : config_file(base);
}

void add_law_options(CLI::App& cmd, LawChoice& c) {
  CLI::Option* law =
      cmd.add_option("--law", c.law, "Pitch law")->check(CLI::IsMember(control::law_names()))->capture_default_str();
  CLI::Option* config = cmd.add_option("--law-config", c.law_config,
                                       "The law's parameter file (default: controller/LAW_setN.yaml for noise set N "
                                       "if there is one, else controller/LAW.yaml)");
  CLI::Option* discon = cmd.add_option("--discon", c.discon_library,
                                       "A Bladed-style DISCON controller library (ROSCO's libdiscon.so, windpitch's "
                                       "libwindpitch_discon.so) as the law, called as OpenFAST's ServoDyn calls it")
                            ->check(CLI::ExistingFile)
                            ->excludes(law)
                            ->excludes(config);
  CLI::Option* infile = cmd.add_option("--discon-infile", c.discon_infile,
                                       "The DISCON library's input file (ServoDyn's DLL_InFile)")
                            ->check(CLI::ExistingFile);
  discon->needs(infile);
  infile->needs(discon);
  cmd.add_flag("--single-precision", c.single_precision,
               "The built-in law's inputs and demands rounded to single precision as a DISCON swap array carries "
               "them: its run then equals the same law's behind --discon, bit for bit");
}

std::unique_ptr<control::PitchLaw> make_run_law(const LawChoice& c, const std::string& law_file,
                                                const turbine::TurbineConstants& turbine, const std::string& outname) {
  std::unique_ptr<control::PitchLaw> law;
  if (c.discon()) {
    law = std::make_unique<discon::DisconLaw>(discon::DisconLawSettings{c.discon_library, c.discon_infile, outname},
                                              turbine);
  } else {
    law = control::make_law(c.law, law_file, turbine);
  }
  if (c.single_precision) law = std::make_unique<discon::SinglePrecisionLaw>(std::move(law));
  return law;
}

void add_command_delay_option(CLI::App& cmd, int& samples) {
  cmd.add_option("--command-delay", samples,
                 "Apply each command this many samples late (default: the scenario's command_delay_samples, 0)")
      ->check(CLI::Range(0, plant::kMaxCommandDelaySamples));
}

}  // namespace windpitch::services
