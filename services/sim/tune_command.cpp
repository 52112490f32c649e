// windpitch tune: the paper's Algorithm 1, offline. Step 1.1 solves OP
// (eq. 47, in its well-posed version: control/tune.hpp) for kappa_1*; step
// 1.2 computes the constraints' parameters from the scenario's initial
// condition. Writes a parameter file that inherits the law's file and sets
// kappa_1; the derivation is in its comments.

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "../common/subcommands.hpp"
#include "windpitch/config_path.hpp"
#include "windpitch/control/law_config.hpp"
#include "windpitch/study/tune.hpp"
#include "windpitch/plant/plant_runtime.hpp"

namespace windpitch::services {
namespace {

struct TuneOptions {
  std::string law_config = "controller/mnacc.yaml";
  std::string scenario = "scenarios/single_fault.yaml";
  double chi = 0.7;  // the paper's kappa_1 = 0.1 is OP's solution near chi = 0.705 (docs/results.md)
  double rotor_speed_limit_rad_s = 0;           // delta_omega_r; 0: the law file's
  double rotor_acceleration_limit_rad_s2 = 0;    // delta_domega_r; 0: the law file's
  std::string out;
};

std::string number(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}

// The first time [s] from which omega_r,d + upper_1(t) stays below the rotor
// speed limit (0 if it always does; infinity if never).
double constraint_inside_limit_from(const control::TimeVaryingConstraint& c, double reference, double limit) {
  const double a = c.a_upper(), b = c.parameters().b_upper, phi = c.parameters().phi;
  if (reference + a + b <= limit) return 0;
  if (reference + b >= limit || a <= 0 || phi <= 0) return INFINITY;
  return std::log(a / (limit - reference - b)) / phi;
}

int run(const TuneOptions& options) {
  const std::string law_file = std::filesystem::absolute(config_file(options.law_config)).string();
  const plant::Scenario scenario = plant::load_scenario(config_file(options.scenario));
  control::MnaccParameters p = control::load_mnacc(law_file, plant::turbine_constants(scenario.turbine));
  TuneOptions o = options;
  if (o.rotor_speed_limit_rad_s <= 0) o.rotor_speed_limit_rad_s = p.rotor_speed_limit_rad_s;
  if (o.rotor_acceleration_limit_rad_s2 <= 0) o.rotor_acceleration_limit_rad_s2 = p.alpha1_limit_rad_s2;

  // Step 1.2 needs e1(0) and e2(0) = omega_r'(0) - alpha_1(e1(0), 0): the
  // plant's state at the scenario's x(0) and wind.
  plant::PlantRuntime plant(scenario, plant::make_wind(scenario, scenario.turbine.turbine.sample_time_s),
                            scenario.noise_seed);
  const double e1_initial = plant.truth().drivetrain.rotor_speed_rad_s - p.rotor_speed_reference_rad_s;
  const double acceleration_initial = plant.truth().rotor_acceleration_rad_s2;

  // Step 1.1: OP, and how kappa_1* depends on chi.
  const study::OpSolution op = study::solve_op(p, e1_initial, o.chi, o.rotor_acceleration_limit_rad_s2);
  std::fprintf(stderr, "OP: kappa_1* against chi (|e_1| <= chi delta_1(t)), delta_domega_r = %g rad/s^2:\n",
               o.rotor_acceleration_limit_rad_s2);
  for (double chi : {0.5, 0.6, 0.7, 0.8, 0.85, 0.9, 0.95}) {
    const study::OpSolution s = study::solve_op(p, e1_initial, chi, o.rotor_acceleration_limit_rad_s2);
    std::fprintf(stderr, "  chi %.2f: A_1(0) = %.4g rad/s^2, %s\n", chi, s.alpha1_at_zero_gain,
                 s.feasible ? ("kappa_1* = " + number(s.kappa1)).c_str() : "infeasible (no kappa_1 > 0)");
  }
  if (!op.feasible) {
    std::fprintf(stderr,
                 "windpitch tune: OP has no solution for chi = %g: the barrier terms alone reach %.4g rad/s^2, "
                 "above delta_domega_r = %g; choose a smaller --chi\n",
                 o.chi, op.alpha1_at_zero_gain, o.rotor_acceleration_limit_rad_s2);
    return 5;
  }
  p.kappa1 = op.kappa1;
  p.warm_up_samples = 0;
  control::Mnacc law(p, scenario.turbine.turbine.sample_time_s);
  control::ControllerInput first;
  first.rotor_speed_rad_s = p.rotor_speed_reference_rad_s + e1_initial;
  law.reset(first);
  const double e2_initial = acceleration_initial - law.alpha1(e1_initial, 0.0);
  const control::TimeVaryingConstraint e2_bound(p.e2, e2_initial);
  const double inside_from =
      constraint_inside_limit_from(law.e1_constraint(), p.rotor_speed_reference_rad_s, o.rotor_speed_limit_rad_s);

  std::ostringstream f;
  f << "# Written by `windpitch tune --law-config " << o.law_config << " --scenario " << o.scenario << " --chi "
    << o.chi << "`: the paper's Algorithm 1 (docs/results.md).\n"
    << "# 1.1 OP (eq. 47) with |e_1| <= chi delta_1(t), chi = " << o.chi << ", delta_domega_r = "
    << o.rotor_acceleration_limit_rad_s2 << " rad/s^2:\n"
    << "#     A_1(0) = " << number(op.alpha1_at_zero_gain) << " rad/s^2, kappa_1* = " << number(op.kappa1)
    << ", A_1(kappa_1*) = " << number(op.alpha1_supremum) << " rad/s^2\n"
    << "# 1.2 from x(0) of " << scenario.name << ": e_1(0) = " << number(e1_initial) << " rad/s, omega_r'(0) = "
    << number(acceleration_initial) << " rad/s^2, e_2(0) = " << number(e2_initial) << " rad/s^2\n"
    << "#     e_1 (eq. 40): a_up = " << number(law.e1_constraint().a_upper())
    << ", a_low = " << number(law.e1_constraint().a_lower()) << ", b_up = " << number(p.e1.b_upper)
    << ", b_low = " << number(p.e1.b_lower) << ", phi = " << number(p.e1.phi) << " (start margin "
    << number(p.e1.start_margin) << ")\n"
    << "#     e_2 (eq. 40): a_up = " << number(e2_bound.a_upper()) << ", a_low = " << number(e2_bound.a_lower())
    << ", b_up = " << number(p.e2.b_upper) << ", b_low = " << number(p.e2.b_lower) << ", phi = "
    << number(p.e2.phi) << " (start margin " << number(p.e2.start_margin) << ")\n"
    << "#     omega_r,d + upper_1(t) <= delta_omega_r = " << o.rotor_speed_limit_rad_s << " rad/s from t = "
    << number(inside_from) << " s\n"
    << "# The controller computes a_up and a_low itself from its first measurement.\n"
    << "inherits: " << law_file << "\n"
    << "kappa1: " << number(op.kappa1) << "\n";
  if (o.out.empty()) {
    std::fputs(f.str().c_str(), stdout);
  } else {
    std::ofstream file(o.out);
    file << f.str();
    if (!file.flush()) throw std::runtime_error("cannot write " + o.out);
    std::fprintf(stderr, "windpitch tune: wrote %s (kappa_1* = %s)\n", o.out.c_str(), number(op.kappa1).c_str());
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
  cmd->add_option("--chi", o->chi, "OP's supremum over |e_1| <= chi delta_1(t)")
      ->check(CLI::Range(0.01, 0.99))
      ->capture_default_str();
  cmd->add_option("--rotor-speed-limit", o->rotor_speed_limit_rad_s, "delta_omega_r [rad/s] (default: the law file's)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--rotor-acceleration-limit", o->rotor_acceleration_limit_rad_s2,
                  "delta_domega_r [rad/s^2] (default: the law file's)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--out", o->out, "Write the parameter file here (default: standard output)");
  cmd->callback([o, &exit_code] { exit_code = run(*o); });
}

}  // namespace windpitch::services
