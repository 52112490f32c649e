// windpitch tune: the paper's Algorithm 1, offline. Step 1.1 solves OP
// (eq. 47, in its well-posed version: control/tune.hpp) for kappa_1*; step
// 1.2 computes the constraints' parameters from the scenario's initial
// condition. Writes a parameter file that inherits the law's file and sets
// kappa_1; the derivation is in its comments.

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "../common/subcommands.hpp"
#include "windpitch/config_path.hpp"
#include "windpitch/control/law_config.hpp"
#include "windpitch/study/tune.hpp"

namespace windpitch::services {
namespace {

struct TuneOptions {
  std::string law_config = "controller/mnacc.yaml";
  std::string scenario = "scenarios/single_fault.yaml";
  // chi 0.7 by default: the paper's kappa_1 = 0.1 is OP's solution near chi = 0.705 (docs/results.md).
  study::Algorithm1Limits limits;
  std::string out;
};

std::string number(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}

int run(const TuneOptions& o) {
  const std::string law_file = std::filesystem::absolute(config_file(o.law_config)).string();
  const plant::Scenario scenario = plant::load_scenario(config_file(o.scenario));
  const control::MnaccParameters p = control::load_mnacc(law_file, plant::turbine_constants(scenario.turbine));
  const study::Algorithm1 a = study::run_algorithm1(p, scenario, o.limits);
  std::fprintf(stderr, "OP: kappa_1* against chi (|e_1| <= chi delta_1(t)), delta_domega_r = %g rad/s^2:\n",
               a.limits.rotor_acceleration_limit_rad_s2);
  for (const auto& [chi, s] : a.op_against_chi) {
    std::fprintf(stderr, "  chi %.2f: A_1(0) = %.4g rad/s^2, %s\n", chi, s.alpha1_at_zero_gain,
                 s.feasible ? ("kappa_1* = " + number(s.kappa1)).c_str() : "infeasible (no kappa_1 > 0)");
  }
  if (!a.op.feasible) {
    std::fprintf(stderr,
                 "windpitch tune: OP has no solution for chi = %g: the barrier terms alone reach %.4g rad/s^2, "
                 "above delta_domega_r = %g; choose a smaller --chi\n",
                 o.limits.chi, a.op.alpha1_at_zero_gain, a.limits.rotor_acceleration_limit_rad_s2);
    return 5;
  }
  std::ostringstream command;
  command << "windpitch tune --law-config " << o.law_config << " --scenario " << o.scenario << " --chi " << o.limits.chi;
  const std::string file = study::tuned_law_file(a, law_file, scenario.name, command.str());
  if (o.out.empty()) {
    std::fputs(file.c_str(), stdout);
  } else {
    std::ofstream out(o.out);
    out << file;
    if (!out.flush()) throw std::runtime_error("cannot write " + o.out);
    std::fprintf(stderr, "windpitch tune: wrote %s (kappa_1* = %s)\n", o.out.c_str(), number(a.op.kappa1).c_str());
  }
  return 0;
}

}  // namespace

void add_tune_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<TuneOptions>();
  CLI::App* cmd = app.add_subcommand("tune", "The paper's Algorithm 1: kappa_1* from OP, the constraints from x(0)");
  cmd->add_option("--law-config", o->law_config, "MNACC parameter file to start from")->capture_default_str();
  cmd->add_option("--scenario", o->scenario, "Scenario whose initial condition and turbine are used")
      ->capture_default_str();
  cmd->add_option("--chi", o->limits.chi, "OP's supremum over |e_1| <= chi delta_1(t)")
      ->check(CLI::Range(0.01, 0.99))
      ->capture_default_str();
  cmd->add_option("--rotor-speed-limit", o->limits.rotor_speed_limit_rad_s, "delta_omega_r [rad/s] (default: the law file's)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--rotor-acceleration-limit", o->limits.rotor_acceleration_limit_rad_s2,
                  "delta_domega_r [rad/s^2] (default: the law file's)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--out", o->out, "Write the parameter file here (default: standard output)");
  cmd->callback([o, &exit_code] { exit_code = run(*o); });
}

}  // namespace windpitch::services
