#pragma once
// A plant's whole set-up, from two YAML files:
//   config/turbine/*.yaml   the turbine (benchmark.md's parameters, the aero
//                           table, actuator limits, the allowed reference range,
//                           the sample time, the plant's supervision timings)
//   config/scenarios/*.yaml a run: duration, initial condition, wind, noise
//                           set and seed, faults (and the turbine file it uses)
// Both are validated as a whole at load, each problem reported with file and key.

#include <cstdint>
#include <memory>
#include <string>

#include "windpitch/turbine/aero_table.hpp"
#include "windpitch/plant/command_guard.hpp"
#include "windpitch/plant/faults.hpp"
#include "windpitch/plant/sensors.hpp"
#include "windpitch/plant/turbine.hpp"
#include "windpitch/plant/wind.hpp"
#include "windpitch/units.hpp"

namespace windpitch::plant {

// What the plant does when commands stop coming (counted in samples, so the
// same in real time and in lockstep).
struct SupervisionSettings {
  double hold_after_s = 0.02;         // no fresh command this long: hold the last one
  double feather_after_s = 1.0;       // this long: ramp the pitch towards feather
  double feather_rate_rad_s = deg_to_rad(5.0);  // ramp rate
  double feather_pitch_rad = deg_to_rad(90.0);
  double resume_after_s = 0.1;        // fresh commands this long end the safe mode
};

struct TurbineSetup {
  std::string file;
  TurbineConfig turbine;
  ReferenceLimits reference_limits;
  SensorParameters sensors;
  SupervisionSettings supervision;
  std::shared_ptr<const turbine::AeroTable> aero;
};

struct WindSetup {
  enum class Kind { constant, turbulent, csv } kind = Kind::constant;
  double constant_m_s = 17.84;
  TurbulenceSettings turbulence;
  std::string csv_file;
  bool rescale = false;  // set the mean and standard deviation over the run exactly
  double rescale_mean_m_s = 0, rescale_std_m_s = 0;
};

struct Scenario {
  std::string file;
  std::string name;
  std::string description;
  double duration_s = 1000;
  InitialCondition initial;
  WindSetup wind;
  int noise_set = 1;
  std::uint64_t noise_seed = 1;
  std::vector<Fault> faults;
  TurbineSetup turbine;
  // Each command reaches the actuators this many samples late (0: in the
  // sample it answers): a deployment's computation and transport delay.
  int command_delay_samples = 0;
};
inline constexpr int kMaxCommandDelaySamples = 10;

// Throws config::ConfigError naming the file, the key and what is wrong.
TurbineSetup load_turbine(const std::string& path);
Scenario load_scenario(const std::string& path);

// What a law is told of this turbine: its constants, the healthy actuator,
// the sample time and the C_q table.
turbine::TurbineConstants turbine_constants(const TurbineSetup& setup);

// "paper" or "benchmark" (pitch_actuator.hpp); a scenario may also say it
// with the key actuator_fault_model.
void set_actuator_fault_model(Scenario& scenario, const std::string& model);

// What a command line may change of a scenario file (`windpitch plant`,
// `sim`, `montecarlo`); each one unset keeps the file's. The duration and
// the seed are not here: the scenario's turbulent wind is drawn for the
// file's duration, whatever a run simulates of it.
struct ScenarioOverrides {
  int noise_set = -1;                // Table 4's set, 0 to 3; < 0: the file's
  std::string actuator_fault_model;  // "paper" or "benchmark"; empty: the file's
  int command_delay_samples = -1;    // < 0: the file's
};
void apply_overrides(const ScenarioOverrides& overrides, Scenario& scenario);

// The scenario's wind over its whole duration, sampled every dt [s].
std::shared_ptr<const WindSeries> make_wind(const Scenario& scenario, double sample_time_s);

}  // namespace windpitch::plant
