#include "windpitch/control/law_config.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "windpitch/config/yaml_reader.hpp"
#include "windpitch/control/filtered_law.hpp"
#include "windpitch/control/pi_laws.hpp"
#include "windpitch/units.hpp"

namespace windpitch::control {
namespace {

using config::at_least;
using config::between;
using config::positive;
using config::YamlMap;

ConstraintParameters read_constraint(const YamlMap& m) {
  ConstraintParameters c{m.number("phi", positive()), m.number("b_upper", positive()), m.number("b_lower", positive()),
                         m.number("epsilon", positive()), m.number_or("start_margin", 0.0, at_least(0))};
  m.finish();
  return c;
}

GpSettings read_gp(const YamlMap& m) {
  GpSettings g;
  g.window = static_cast<int>(m.integer("window", between(3, 2000)));
  g.length_scale_s = m.number("length_scale_s", positive());
  g.signal_std = m.number("signal_std", positive());
  g.noise_std = m.number("noise_std", positive());
  g.mean_degree = static_cast<int>(m.integer("mean_degree", between(0, 2)));
  m.finish();
  return g;
}

// The optional `speed_filter` map (speed_filter.hpp), checked at sample
// time dt [s]; all zero without it.
SpeedFilterSettings read_speed_filter(const YamlMap& top, double dt) {
  SpeedFilterSettings f;
  if (!top.has("speed_filter")) return f;
  const YamlMap m = top.map("speed_filter");
  f.low_pass_corner_rad_s = m.number_or("low_pass_corner_rad_s", 0.0, at_least(0));
  f.low_pass_damping = m.number_or("low_pass_damping", 0.0, at_least(0));
  f.notch_frequency_rad_s = m.number_or("notch_frequency_rad_s", 0.0, at_least(0));
  f.notch_beta_num = m.number_or("notch_beta_num", 0.0, at_least(0));
  f.notch_beta_den = m.number_or("notch_beta_den", 0.0, at_least(0));
  m.finish();
  try {
    const SpeedFilter check(f, dt);
  } catch (const std::invalid_argument& e) {
    top.fail("speed_filter", e.what());
  }
  return f;
}

// The law, behind the speed filter its file asks for.
template <class MakeLaw>
LawFactory filtered(MakeLaw make, const SpeedFilterSettings& filter, double dt) {
  if (!filter.any()) return make;
  return [make, filter, dt]() -> std::unique_ptr<PitchLaw> {
    return std::make_unique<FilteredLaw>(make(), filter, dt);
  };
}

// A turbine-specific constant: either `key` as a number, or derived from the
// turbine's constants by `derive` from the number at `derived_key` (one of
// the two, not both).
template <class Derive>
double number_or_derived(const YamlMap& top, const std::string& key, const std::string& derived_key, Derive derive) {
  if (top.has(key) && top.has(derived_key)) top.fail(derived_key, "give " + key + " or " + derived_key + ", not both");
  if (!top.has(derived_key)) return top.number(key, positive());
  const double value = derive(top.number(derived_key, positive()));
  if (!std::isfinite(value)) top.fail(derived_key, "derives a value that is not finite");
  return value;
}

FullLoadPoint full_load(const YamlMap& top, const turbine::TurbineConstants& t, const std::string& key, double wind_m_s) {
  if (!t.aero) top.fail(key, "needs the turbine's C_q table");
  const std::optional<FullLoadPoint> point = full_load_point(*t.aero, turbine_for_schedule(t), wind_m_s);
  if (!point) top.fail(key, "the turbine is below rated at " + std::to_string(wind_m_s) + " m/s");
  return *point;
}

// L of eq. 10: the largest |dT_a/dbeta| of the full-load operating points
// from rated wind to `to_wind_m_s`, in steps of 0.5 m/s.
double torque_pitch_bound(const YamlMap& top, const turbine::TurbineConstants& t, const std::string& key,
                          double to_wind_m_s) {
  if (!t.aero) top.fail(key, "needs the turbine's C_q table");
  const TurbineForSchedule ts = turbine_for_schedule(t);
  double bound = 0;
  for (double v = 0.5; v <= to_wind_m_s + 1e-9; v += 0.5) {
    if (const auto point = full_load_point(*t.aero, ts, v)) {
      bound = std::max(bound, std::abs(point->torque_pitch_slope_nm_per_rad));
    }
  }
  if (bound == 0) top.fail(key, "no full-load operating point up to " + std::to_string(to_wind_m_s) + " m/s");
  return bound;
}

void check_law(const YamlMap& top, const std::string& expected) {
  const std::string law = top.text("law");
  if (law != expected) top.fail("law", "this file is for '" + law + "', not '" + expected + "'");
}


// Every key of MNACC's file, each checked alone (its type and range);
// read_mnacc's keys against each other in check_mnacc.
MnaccParameters read_mnacc(const YamlMap& top, const turbine::TurbineConstants& turbine) {
  MnaccParameters p;
  p.kappa1 = top.number("kappa1", positive());
  p.kappa2 = top.number("kappa2", positive());
  p.sigma_f1 = top.number("sigma_f1", positive());
  p.sigma_f2 = top.number("sigma_f2", positive());
  p.e1 = read_constraint(top.map("e1_constraint"));
  p.e2 = read_constraint(top.map("e2_constraint"));
  const double nominal_rotor_speed = turbine::nominal_rotor_speed_rad_s(turbine.drivetrain, turbine.generator);
  p.rotor_speed_limit_rad_s = number_or_derived(top, "rotor_speed_limit_rad_s", "rotor_speed_limit_per_nominal",
                                                [&](double ratio) { return ratio * nominal_rotor_speed; });
  p.alpha1_limit_rad_s2 = top.number("rotor_acceleration_limit_rad_s2", positive());
  p.zeta1_initial = top.number("zeta1_initial");
  p.warm_up_samples = static_cast<int>(top.integer("warm_up_samples", between(0, 100000)));
  p.theta_initial = top.number("theta_initial", at_least(0));
  p.zeta1_leak_per_s = top.number_or("zeta1_leak_per_s", 0.0, at_least(0));
  p.zeta1_dead_zone_rad_s2 = top.number_or("zeta1_dead_zone_rad_s2", 0.0, at_least(0));
  p.zeta1_rate_limit_per_s = top.number_or("zeta1_rate_limit_per_s", 0.1, positive());
  const std::string output = top.choice("output", {"incremental", "as_printed", "integrating", "model_incremental"});
  p.output = output == "incremental"    ? MnaccOutput::incremental
             : output == "as_printed"   ? MnaccOutput::as_printed
             : output == "integrating"  ? MnaccOutput::integrating
                                        : MnaccOutput::model_incremental;
  p.integrating_rate_per_s = top.number_or("integrating_rate_per_s", 0.0, at_least(0));
  p.actuator_observer = top.choice_or("actuator_observer", "off", {"off", "input_offset"}) == "input_offset"
                            ? ActuatorObserverMode::input_offset
                            : ActuatorObserverMode::off;
  p.actuator_observer_pole_rad_s = top.number_or("actuator_observer_pole_rad_s", 0.0, at_least(0));
  p.actuator_offset_limit_rad = top.number_or("actuator_offset_limit_deg", 40.0, positive()) * kRadPerDeg;
  OffsetReturnSettings& r = p.offset_return;
  r.enabled = top.choice_or("offset_return", "off", {"off", "glrt"}) == "glrt";
  r.threshold = top.number_or("offset_return_threshold", 0.0, at_least(0));
  const double window_samples = top.number_or("offset_return_window_s", 0.4, positive()) / turbine.sample_time_s;
  r.window_samples = std::isfinite(window_samples) ? static_cast<int>(std::lround(std::min(window_samples, 1e6))) : 0;
  r.pitch_noise_rad = top.number_or("offset_return_pitch_noise_deg", 0.0, at_least(0)) * kRadPerDeg;
  r.min_offset_rad = top.number_or("offset_return_min_offset_deg", 0.0, at_least(0)) * kRadPerDeg;
  r.offset_smoothing_s = top.number_or("offset_return_offset_smoothing_s", 1.0, at_least(0));
  p.guard = top.boolean_or("guard", true);
  p.chi_max = top.number("chi_max", {0.0, 1.0, true});
  p.min_reference_rad = top.number("min_reference_deg", between(-180, 180)) * kRadPerDeg;
  p.max_reference_rad = top.number("max_reference_deg", between(-180, 180)) * kRadPerDeg;
  p.reference_rate_limit_rad_s = top.number_or("reference_rate_limit_deg_s", 0.0, at_least(0)) * kRadPerDeg;
  p.rotor_speed_gp = read_gp(top.map("rotor_speed_gp"));
  p.regressed_rotor_speed = top.boolean_or("regressed_rotor_speed", false);
  p.pitch_gp = read_gp(top.map("pitch_gp"));
  const std::string rotor_observer = top.choice_or("rotor_observer", "off", {"off", "speed", "speed_and_torque_rate"});
  p.rotor_observer = rotor_observer == "speed"                   ? RotorObserverMode::speed
                     : rotor_observer == "speed_and_torque_rate" ? RotorObserverMode::speed_and_torque_rate
                                                                 : RotorObserverMode::off;
  p.rotor_observer_pole_rad_s = top.number_or("rotor_observer_pole_rad_s", 0.0, at_least(0));
  // K: a number, or dT_a/dbeta at the full-load point of a wind [m/s] from the turbine's C_q table.
  p.nominal_torque_pitch_slope_nm_per_rad =
      top.has("nominal_torque_pitch_slope_at_wind_m_s")
          ? number_or_derived(top, "nominal_torque_pitch_slope_nm_per_deg", "nominal_torque_pitch_slope_at_wind_m_s",
                              [&](double wind) {
                                return full_load(top, turbine, "nominal_torque_pitch_slope_at_wind_m_s", wind)
                                    .torque_pitch_slope_nm_per_rad;
                              })
          : top.number_or("nominal_torque_pitch_slope_nm_per_deg", 0.0, between(-1e8, 0)) / kRadPerDeg;
  const turbine::DriveTrainParameters& d = turbine.drivetrain;
  p.plant = mnacc_plant_constants(d.rotor_inertia_kg_m2, d.generator_inertia_kg_m2, d.torsion_damping_nm_s_per_rad,
                                  d.rotor_friction_nm_s_per_rad, d.generator_friction_nm_s_per_rad, d.gear_ratio,
                                  d.efficiency);
  p.plant.torque_pitch_bound_nm_per_rad =
      number_or_derived(top, "torque_pitch_bound_nm_per_rad", "torque_pitch_bound_to_wind_m_s", [&](double to) {
        return torque_pitch_bound(top, turbine, "torque_pitch_bound_to_wind_m_s", to);
      });
  p.plant.max_generator_torque_nm =
      number_or_derived(top, "max_generator_torque_nm", "max_generator_torque_per_nominal", [&](double ratio) {
        return ratio * turbine::nominal_generator_torque_nm(turbine.generator);
      });
  p.plant.actuator_natural_frequency_rad_s = turbine.actuator_natural_frequency_rad_s;
  p.plant.actuator_damping_ratio = turbine.actuator_damping_ratio;
  p.plant.max_pitch_rate_rad_s = turbine.max_pitch_rate_rad_s;
  p.plant.min_pitch_rad = turbine.min_pitch_rad;
  p.plant.max_pitch_rad = turbine.max_pitch_rad;
  p.rotor_speed_reference_rad_s = turbine::nominal_rotor_speed_rad_s(d, turbine.generator);
  return p;
}

// What each mode needs of the other keys; a refusal names the key to mend.
void check_mnacc(const YamlMap& top, const MnaccParameters& p) {
  if (p.max_reference_rad <= p.min_reference_rad) top.fail("max_reference_deg", "must be above min_reference_deg");
  const bool actuator_observer = p.actuator_observer != ActuatorObserverMode::off;
  if (actuator_observer && p.actuator_observer_pole_rad_s <= 0) {
    top.fail("actuator_observer_pole_rad_s", "actuator_observer: input_offset needs its pole (> 0)");
  }
  const OffsetReturnSettings& r = p.offset_return;
  if (r.enabled) {
    if (!actuator_observer) top.fail("offset_return", "needs the actuator observer (actuator_observer: input_offset)");
    if (r.threshold <= 0) top.fail("offset_return_threshold", "offset_return: glrt needs its threshold (> 0)");
    if (r.window_samples < 2 || r.window_samples > kMaxOffsetReturnWindow) {
      top.fail("offset_return_window_s", "must be 2 to " + std::to_string(kMaxOffsetReturnWindow) + " samples");
    }
    if (r.pitch_noise_rad <= 0) top.fail("offset_return_pitch_noise_deg", "the test needs the pitch's noise");
  }
  if (p.rotor_observer != RotorObserverMode::off) {
    if (p.rotor_observer_pole_rad_s <= 0) top.fail("rotor_observer_pole_rad_s", "the rotor-speed observer needs its pole (> 0)");
    if (p.output != MnaccOutput::model_incremental) {
      top.fail("rotor_observer", "needs output: model_incremental (the observer uses its actuator model)");
    }
    if (p.nominal_torque_pitch_slope_nm_per_rad == 0) {
      top.fail("nominal_torque_pitch_slope_nm_per_deg", "the rotor-speed observer needs dT_a/dbeta (negative)");
    }
  }
}

}  // namespace

std::string default_law_file(const std::string& law) { return "controller/" + law + ".yaml"; }

MnaccParameters load_mnacc(const std::string& path, const turbine::TurbineConstants& turbine, const std::string& law,
                           SpeedFilterSettings* speed_filter) {
  const YamlMap top = YamlMap::load_file(path);
  check_law(top, law);
  const SpeedFilterSettings filter = read_speed_filter(top, turbine.sample_time_s);
  if (speed_filter) {
    *speed_filter = filter;
  } else if (filter.any()) {
    top.fail("speed_filter", "is applied by the law factory (windpitch sim, montecarlo, controller), not here");
  }
  const MnaccParameters p = read_mnacc(top, turbine);
  check_mnacc(top, p);
  top.finish();
  return p;
}

LawFactory law_factory(const std::string& law, const std::string& path, const turbine::TurbineConstants& t) {
  if (!(t.sample_time_s > 0) || !(t.actuator_natural_frequency_rad_s > 0) || !(t.actuator_damping_ratio > 0)) {
    throw std::invalid_argument("the turbine's constants need the sample time and the healthy actuator's natural "
                                "frequency and damping ratio");
  }
  const double dt = t.sample_time_s;
  if (law == "mnacc" || law == "mnacc_as_printed") {
    SpeedFilterSettings filter;
    const MnaccParameters p = load_mnacc(path, t, law, &filter);
    return filtered([p, dt]() -> std::unique_ptr<PitchLaw> { return std::make_unique<Mnacc>(p, dt); }, filter, dt);
  }
  const YamlMap top = YamlMap::load_file(path);
  check_law(top, law);
  if (law == "pi") {
    BenchmarkPiParameters p;
    p.kp_deg_per_rad_s = top.number("kp_deg_per_rad_s", positive());
    p.ki_deg_per_rad = top.number("ki_deg_per_rad", at_least(0));
    p.min_pitch_deg = top.number_or("min_pitch_deg", rad_to_deg(t.min_pitch_rad), between(-90, 90));
    p.max_pitch_deg = top.number_or("max_pitch_deg", rad_to_deg(t.max_pitch_rad), between(-90, 90));
    p.nominal_generator_speed_rad_s = t.generator.nominal_speed_rad_s;
    p.gear_ratio = t.drivetrain.gear_ratio;
    const SpeedFilterSettings filter = read_speed_filter(top, dt);
    top.finish();
    return filtered([p]() -> std::unique_ptr<PitchLaw> { return std::make_unique<BenchmarkPi>(p); }, filter, dt);
  }
  if (law == "gspi") {
    if (!t.aero) throw std::invalid_argument("the gain-scheduled PI needs the turbine's C_q table");
    const TurbineForSchedule ts = turbine_for_schedule(t);
    GainScheduledPiParameters p;
    const double w = top.number("closed_loop_frequency_rad_s", positive());
    const double zeta = top.number("closed_loop_damping", positive());
    const double from = top.number("schedule_from_wind_m_s", positive());
    const double to = top.number("schedule_to_wind_m_s", positive());
    p.min_pitch_rad = top.number_or("min_pitch_deg", rad_to_deg(t.min_pitch_rad), between(-90, 90)) * kRadPerDeg;
    p.max_pitch_rad = top.number_or("max_pitch_deg", rad_to_deg(t.max_pitch_rad), between(-90, 90)) * kRadPerDeg;
    p.nominal_generator_speed_rad_s = t.generator.nominal_speed_rad_s;
    p.gear_ratio = t.drivetrain.gear_ratio;
    const SpeedFilterSettings filter = read_speed_filter(top, dt);
    top.finish();
    p.schedule = gain_schedule(*t.aero, ts, w, zeta, from, to);
    return filtered([p]() -> std::unique_ptr<PitchLaw> { return std::make_unique<GainScheduledPi>(p); }, filter, dt);
  }
  throw config::ConfigError("unknown law '" + law + "': use mnacc, mnacc_as_printed, pi or gspi");
}

std::unique_ptr<PitchLaw> make_law(const std::string& law, const std::string& path,
                                   const turbine::TurbineConstants& t) {
  return law_factory(law, path, t)();
}

}  // namespace windpitch::control
