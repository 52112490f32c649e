#include "windpitch/plant/setup.hpp"

#include "windpitch/config/yaml_reader.hpp"
#include "windpitch/units.hpp"

namespace windpitch::plant {
namespace {

using config::at_least;
using config::between;
using config::positive;
using config::YamlMap;

ActuatorCondition read_condition(const YamlMap& m) {
  ActuatorCondition c{m.number("natural_frequency_rad_s", positive()), m.number("damping_ratio", positive())};
  m.finish();
  return c;
}

// The turbine file's `rotor:` section.
void read_rotor(const YamlMap& m, TurbineSetup& s) {
  TurbineConfig& t = s.turbine;
  t.rotor.radius_m = m.number("radius_m", positive());
  t.rotor.air_density_kg_m3 = m.number("air_density_kg_m3", positive());
  t.wind_geometry.rotor_radius_m = t.rotor.radius_m;
  t.wind_geometry.hub_height_m = m.number("hub_height_m", positive());
  m.finish();
}

// The turbine file's `drivetrain:` section.
void read_drivetrain(const YamlMap& m, TurbineSetup& s) {
  TurbineConfig& t = s.turbine;
  turbine::DriveTrainParameters& d = t.drivetrain;
  d.rotor_inertia_kg_m2 = m.number("rotor_inertia_kg_m2", positive());
  d.generator_inertia_kg_m2 = m.number("generator_inertia_kg_m2", positive());
  d.torsion_stiffness_nm_per_rad = m.number("torsion_stiffness_nm_per_rad", positive());
  d.torsion_damping_nm_s_per_rad = m.number("torsion_damping_nm_s_per_rad", at_least(0));
  d.rotor_friction_nm_s_per_rad = m.number("rotor_friction_nm_s_per_rad", at_least(0));
  d.generator_friction_nm_s_per_rad = m.number("generator_friction_nm_s_per_rad", at_least(0));
  d.gear_ratio = m.number("gear_ratio", positive());
  d.efficiency = m.number("efficiency", {0.0, 1.0, true});
  m.finish();
}

// The turbine file's `generator:` section.
void read_generator(const YamlMap& m, TurbineSetup& s) {
  TurbineConfig& t = s.turbine;
  turbine::GeneratorParameters& g = t.generator;
  g.bandwidth_rad_s = m.number("bandwidth_rad_s", positive());
  g.efficiency = m.number("efficiency", {0.0, 1.0, true});
  g.rated_power_w = m.number("rated_power_w", positive());
  g.nominal_speed_rad_s = m.number("nominal_speed_rad_s", positive());
  t.torque_mode = m.choice_or("torque_mode", "constant_nominal", {"constant_nominal", "constant_power"}) ==
                          "constant_power"
                      ? GeneratorTorqueMode::constant_power
                      : GeneratorTorqueMode::constant_nominal;
  s.sensors.generator_efficiency = g.efficiency;
  t.region_switch.enabled = m.boolean_or("region_switch", true);
  t.region_switch.hysteresis_rad_s = m.number_or("region_switch_hysteresis_rad_s", 15.0, positive());
  t.region_switch.k_opt_nm_s2 = m.number_or("partial_load_gain_nm_s2", 1.2171, positive());
  m.finish();
}

// The turbine file's `pitch_actuator:` section.
void read_pitch_actuator(const YamlMap& m, TurbineSetup& s) {
  TurbineConfig& t = s.turbine;
  PitchActuatorParameters& a = t.actuator;
  a.normal = read_condition(m.map("normal"));
  a.hydraulic_leak = read_condition(m.map("hydraulic_leak"));
  a.high_air_content = read_condition(m.map("high_air_content"));
  a.min_pitch_rad = m.number("min_pitch_deg", between(-90, 90)) * kRadPerDeg;
  a.max_pitch_rad = m.number("max_pitch_deg", between(-90, 90)) * kRadPerDeg;
  if (a.max_pitch_rad <= a.min_pitch_rad) m.fail("max_pitch_deg", "must be above min_pitch_deg");
  a.max_rate_rad_s = m.number("max_rate_deg_s", at_least(0)) * kRadPerDeg;
  a.fault_model = m.choice_or("fault_model", "paper", {"paper", "benchmark"}) == "paper" ? ActuatorFaultModel::paper
                                                                                       : ActuatorFaultModel::benchmark;
  m.finish();
}

// The turbine file's `pitch_reference:` section.
void read_pitch_reference(const YamlMap& m, TurbineSetup& s) {
  s.reference_limits.min_rad = m.number("min_deg", between(-180, 180)) * kRadPerDeg;
  s.reference_limits.max_rad = m.number("max_deg", between(-180, 180)) * kRadPerDeg;
  if (s.reference_limits.max_rad <= s.reference_limits.min_rad) m.fail("max_deg", "must be above min_deg");
  m.finish();
}

// The turbine file's `wind_field:` section.
void read_wind_field(const YamlMap& m, TurbineSetup& s) {
  TurbineConfig& t = s.turbine;
  RotorWindParameters& w = t.wind_geometry;
  w.shear = m.boolean_or("shear", true);
  w.shear_exponent = m.number("shear_exponent", between(0, 1));
  w.tower_shadow = m.boolean_or("tower_shadow", true);
  w.tower_radius_m = m.number("tower_radius_m", positive());
  w.tower_distance_m = m.number("tower_distance_m", positive());
  w.blade_root_radius_m = m.number("blade_root_radius_m", at_least(0));
  m.finish();
}

// The turbine file's `sensors:` section.
void read_sensors(const YamlMap& m, TurbineSetup& s) {
  s.sensors.anemometer_offset_m_s = m.number("anemometer_offset_m_s");
  s.sensors.noise.wind_m_s = m.number_or("anemometer_noise_m_s", 0.0, at_least(0));
  m.finish();
}

// The turbine file's `simulation:` section.
void read_simulation(const YamlMap& m, TurbineSetup& s) {
  TurbineConfig& t = s.turbine;
  t.sample_time_s = m.number("sample_time_s", {0.0, 1.0, true});
  t.substeps = static_cast<int>(m.integer("substeps", between(1, 1000)));
  t.substeps_at_limits = static_cast<int>(m.integer("substeps_at_limits", between(1, 1000)));
  m.finish();
}

// The turbine file's `supervision:` section.
void read_supervision(const YamlMap& m, TurbineSetup& s) {
  SupervisionSettings& v = s.supervision;
  v.hold_after_s = m.number("hold_after_s", positive());
  v.feather_after_s = m.number("feather_after_s", positive());
  if (v.feather_after_s < v.hold_after_s) m.fail("feather_after_s", "must not be below hold_after_s");
  v.feather_rate_rad_s = m.number("feather_rate_deg_s", positive()) * kRadPerDeg;
  v.feather_pitch_rad = m.number("feather_pitch_deg", between(-90, 90)) * kRadPerDeg;
  v.resume_after_s = m.number("resume_after_s", positive());
  m.finish();
}

void read_turbine_body(const YamlMap& top, TurbineSetup& s) {
  read_rotor(top.map("rotor"), s);
  read_drivetrain(top.map("drivetrain"), s);
  read_generator(top.map("generator"), s);
  read_pitch_actuator(top.map("pitch_actuator"), s);
  read_pitch_reference(top.map("pitch_reference"), s);
  read_wind_field(top.map("wind_field"), s);
  read_sensors(top.map("sensors"), s);
  read_simulation(top.map("simulation"), s);
  read_supervision(top.map("supervision"), s);
  const std::string table = top.path("aero_table");
  // csv: lambda rows, pitch columns (cq_table.csv); rosco: ROSCO's Cp_Ct_Cq.*.txt.
  const bool rosco = top.choice_or("aero_table_format", "csv", {"csv", "rosco"}) == "rosco";
  try {
    s.aero = std::make_shared<const turbine::AeroTable>(rosco ? turbine::AeroTable::load_rosco(table)
                                                              : turbine::AeroTable::load_csv(table));
  } catch (const std::runtime_error& e) {
    top.fail("aero_table", e.what());
  }
}

Fault read_fault(const YamlMap& m) {
  Fault f;
  f.kind = *fault_kind_from_string(m.choice("kind", fault_kind_names()));
  f.start_s = m.number("start_s", at_least(0));
  f.end_s = m.number_or("end_s", std::numeric_limits<double>::infinity(), at_least(f.start_s));
  f.blade_mask = static_cast<std::uint32_t>(m.integer_or("blade_mask", 0, between(0, 7)));
  switch (f.kind) {
    case FaultKind::pitch_bias: f.value = m.number("bias_deg", between(-90, 90)) * kRadPerDeg; break;
    case FaultKind::pitch_effectiveness: f.value = m.number("effectiveness", {0.0, 1.0, true}); break;
    case FaultKind::pitch_dynamics:
      f.value = m.number("alpha_f1", between(0, 1));
      f.value2 = m.number("alpha_f2", between(0, 1));
      break;
    case FaultKind::blade_aero_profile: f.value = m.number("aero_torque_scale", {0.0, 1.0, true}); break;
    case FaultKind::drivetrain_efficiency: f.value = m.number("efficiency", {0.0, 1.0, true}); break;
  }
  m.text_or("note", "");  // a free comment, e.g. which row of the paper's table
  m.finish();
  return f;
}

WindSetup read_wind(const YamlMap& m) {
  WindSetup w;
  const std::string kind = m.choice("kind", {"constant", "turbulent", "csv"});
  if (kind == "constant") {
    w.kind = WindSetup::Kind::constant;
    w.constant_m_s = m.number("speed_m_s", at_least(0));
  } else if (kind == "turbulent") {
    w.kind = WindSetup::Kind::turbulent;
    w.turbulence.mean_m_s = m.number("mean_m_s", positive());
    w.turbulence.turbulence_intensity_percent = m.number("turbulence_intensity_percent", at_least(0));
    w.turbulence.length_scale_m = m.number_or("length_scale_m", 600.0, positive());
    w.turbulence.seed = static_cast<std::uint64_t>(m.integer("seed", at_least(0)));
  } else {
    w.kind = WindSetup::Kind::csv;
    w.csv_file = m.path("file");
  }
  if (m.has("rescale")) {
    const YamlMap r = m.map("rescale");
    w.rescale = true;
    w.rescale_mean_m_s = r.number("mean_m_s", positive());
    w.rescale_std_m_s = r.number("std_m_s", positive());
    r.finish();
  }
  m.text_or("note", "");
  m.finish();
  return w;
}

}  // namespace

TurbineSetup load_turbine(const std::string& path) {
  const YamlMap top = YamlMap::load_file(path);
  TurbineSetup s;
  s.file = path;
  top.text_or("name", "");
  read_turbine_body(top, s);
  top.finish();
  return s;
}

Scenario load_scenario(const std::string& path) {
  const YamlMap top = YamlMap::load_file(path);
  Scenario s;
  s.file = path;
  s.name = top.text("name");
  s.description = top.text_or("description", "");
  s.duration_s = top.number("duration_s", positive());
  {
    const YamlMap m = top.map("initial_condition");
    s.initial.rotor_speed_rad_s = m.number("rotor_speed_rad_s", at_least(0));
    s.initial.generator_speed_rad_s = m.number("generator_speed_rad_s", at_least(0));
    s.initial.pitch_rad = m.number("pitch_deg", between(-2, 90)) * kRadPerDeg;
    s.initial.generator_torque_nm = m.number("generator_torque_nm", at_least(0));
    m.finish();
  }
  s.wind = read_wind(top.map("wind"));
  {
    const YamlMap m = top.map("noise");
    s.noise_set = static_cast<int>(m.integer("set", between(0, 3)));
    s.noise_seed = static_cast<std::uint64_t>(m.integer("seed", at_least(0)));
    m.finish();
  }
  FaultSchedule check;
  for (const YamlMap& f : top.list_of_maps("faults")) {
    s.faults.push_back(read_fault(f));
    try {
      check.add(s.faults.back());
    } catch (const std::invalid_argument& e) {
      f.fail("kind", e.what());
    }
  }
  const std::string turbine = top.path("turbine", "../turbine/benchmark_4p8mw.yaml");
  const std::string fault_model = top.choice_or("actuator_fault_model", "", {"paper", "benchmark"});
  s.command_delay_samples =
      static_cast<int>(top.integer_or("command_delay_samples", 0, between(0, kMaxCommandDelaySamples)));
  top.finish();
  s.turbine = load_turbine(turbine);
  if (!fault_model.empty()) set_actuator_fault_model(s, fault_model);
  return s;
}

turbine::TurbineConstants turbine_constants(const TurbineSetup& setup) {
  const TurbineConfig& t = setup.turbine;
  turbine::TurbineConstants c;
  c.drivetrain = t.drivetrain;
  c.rotor = t.rotor;
  c.generator = t.generator;
  c.actuator_natural_frequency_rad_s = t.actuator.normal.natural_frequency_rad_s;
  c.actuator_damping_ratio = t.actuator.normal.damping_ratio;
  c.max_pitch_rate_rad_s = t.actuator.max_rate_rad_s;
  c.min_pitch_rad = t.actuator.min_pitch_rad;
  c.max_pitch_rad = t.actuator.max_pitch_rad;
  c.sample_time_s = t.sample_time_s;
  c.aero = setup.aero;
  return c;
}

void set_actuator_fault_model(Scenario& s, const std::string& model) {
  if (model != "paper" && model != "benchmark") {
    throw config::ConfigError("actuator fault model '" + model + "': use paper or benchmark");
  }
  s.turbine.turbine.actuator.fault_model = model == "paper" ? ActuatorFaultModel::paper : ActuatorFaultModel::benchmark;
}

void apply_overrides(const ScenarioOverrides& o, Scenario& s) {
  if (o.noise_set >= 0) s.noise_set = o.noise_set;
  if (!o.actuator_fault_model.empty()) set_actuator_fault_model(s, o.actuator_fault_model);
  if (o.command_delay_samples >= 0) s.command_delay_samples = o.command_delay_samples;
}

std::shared_ptr<const WindSeries> make_wind(const Scenario& s, double sample_time_s) {
  WindSeries series = WindSeries::constant(s.wind.constant_m_s);
  switch (s.wind.kind) {
    case WindSetup::Kind::constant:
      break;
    case WindSetup::Kind::turbulent:
      series = WindSeries::turbulent(s.wind.turbulence, s.turbine.turbine.rotor.radius_m, s.duration_s, sample_time_s);
      break;
    case WindSetup::Kind::csv:
      series = WindSeries::load_csv(s.wind.csv_file);
      break;
  }
  if (s.wind.rescale) series = series.rescaled(s.wind.rescale_mean_m_s, s.wind.rescale_std_m_s);
  return std::make_shared<const WindSeries>(std::move(series));
}

}  // namespace windpitch::plant
