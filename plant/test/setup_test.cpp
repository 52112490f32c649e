#include "windpitch/plant/setup.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>

#include "windpitch/config/yaml_reader.hpp"
#include "windpitch/turbine/aero_table.hpp"
#include "windpitch/plant/drivetrain.hpp"
#include "windpitch/plant/plant_runtime.hpp"

namespace {

using namespace windpitch;
using namespace windpitch::plant;
constexpr double kDeg = 0.017453292519943295;
const std::string kScenarios = WINDPITCH_CONFIG_DIR "/scenarios/";

TEST(Scenarios, ThePapersScenariosLoadWithItsInitialCondition) {
  for (const char* name : {"fault_free", "single_fault", "simultaneous_fault"}) {
    const Scenario s = load_scenario(kScenarios + name + ".yaml");
    EXPECT_EQ(s.name, name);
    EXPECT_DOUBLE_EQ(s.initial.rotor_speed_rad_s, 1.7355);
    EXPECT_DOUBLE_EQ(s.initial.generator_speed_rad_s, 164.87);
    EXPECT_DOUBLE_EQ(s.initial.pitch_rad, 3 * kDeg);
    EXPECT_DOUBLE_EQ(s.initial.generator_torque_nm, 32107);
    EXPECT_EQ(s.noise_set, 1);
  }
  EXPECT_EQ(load_scenario(kScenarios + "single_fault.yaml").faults.size(), 5u);
  const Scenario both = load_scenario(kScenarios + "simultaneous_fault.yaml");
  const FaultState f = FaultSchedule(both.faults).at(250, 0.97);  // Table 3: bias 15 deg with pump wear
  EXPECT_DOUBLE_EQ(f.actuator[0].bias_rad, 15 * kDeg);
  EXPECT_DOUBLE_EQ(f.actuator[2].alpha_f1, 0.63);
}

// The lowest hub wind [m/s] at which the rotor at nominal speed can still be
// given the aerodynamic torque that holds it there (pitch anywhere in the
// blade's range): below it the turbine leaves full load. From the aero table
// and the drive train's equilibrium, not from the wind model.
double rated_wind_m_s(const TurbineSetup& t) {
  const TurbineConfig& c = t.turbine;
  const double wr = turbine::nominal_rotor_speed_rad_s(c.drivetrain, c.generator);
  const double needed =
      drivetrain_equilibrium(c.drivetrain, c.drivetrain.efficiency, wr, turbine::nominal_generator_torque_nm(c.generator))
          .aerodynamic_torque_nm;
  const auto best_torque = [&](double wind) {
    double best = -1e300;
    for (double pitch_deg = -2; pitch_deg <= 30; pitch_deg += 0.05) {
      best = std::max(best, c.rotor.blade_count * turbine::blade_torque_nm(*t.aero, c.rotor.air_density_kg_m3, c.rotor.radius_m,
                                                                   c.rotor.blade_count, wr, wind, pitch_deg * kDeg));
    }
    return best;
  };
  double lo = 5, hi = 25;
  for (int i = 0; i < 40; ++i) (best_torque(0.5 * (lo + hi)) < needed ? lo : hi) = 0.5 * (lo + hi);
  return 0.5 * (lo + hi);
}

// The default wind, as the plant samples it, has the paper's mean and
// standard deviation (computed here from the samples) and stays above the
// rated wind the turbine's own aero table gives, as the paper's experiments
// stay in full load (docs/mnacc.md, pitfall 6).
TEST(Scenarios, TheDefaultWindHasThePapersStatisticsAndStaysInFullLoad) {
  const Scenario s = load_scenario(kScenarios + "single_fault.yaml");
  const double dt = s.turbine.turbine.sample_time_s;
  const auto wind = make_wind(s, dt);
  const auto samples = static_cast<int>(std::lround(s.duration_s / dt));
  double sum = 0, sum2 = 0, lowest = 1e9;
  for (int k = 0; k < samples; ++k) {
    const double v = wind->at(k * dt);
    sum += v;
    sum2 += v * v;
    lowest = std::min(lowest, v);
  }
  const double mean = sum / samples, std_dev = std::sqrt(sum2 / samples - mean * mean);
  // The paper's Figure 3 wind: mean 17.84 m/s, standard deviation 1.94 m/s,
  // to the half unit of the last digit it prints.
  EXPECT_NEAR(mean, 17.84, 0.005);
  EXPECT_NEAR(std_dev, 1.94, 0.005);
  const double rated = rated_wind_m_s(s.turbine);
  EXPECT_NEAR(rated, 13.0, 1.0);  // benchmark.md: rated wind near 13 m/s
  EXPECT_GT(lowest, rated) << "the default wind leaves full load";
}

std::string write(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + "/" + name;
  std::ofstream(path) << text;
  return path;
}

std::string scenario_text(const std::string& faults, const std::string& extra = "") {
  return "name: t\nduration_s: 10\n" + extra +
         "initial_condition: {rotor_speed_rad_s: 1.7, generator_speed_rad_s: 161.5, pitch_deg: 3, "
         "generator_torque_nm: 30000}\nwind: {kind: constant, speed_m_s: 17}\nnoise: {set: 1, seed: 3}\nturbine: " +
         WINDPITCH_CONFIG_DIR "/turbine/benchmark_4p8mw.yaml\nfaults:\n" + faults;
}

void expect_error(const std::string& text, const std::string& part) {
  const std::string path = write("bad_scenario.yaml", text);
  try {
    load_scenario(path);
    FAIL() << "accepted: " << text;
  } catch (const windpitch::config::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("bad_scenario.yaml"), std::string::npos) << e.what();
  }
}

TEST(Scenarios, EveryMistakeIsReportedWithFileAndKey) {
  expect_error(scenario_text("  - {kind: pitch_bias, start_s: 5, end_s: 2, bias_deg: 1}\n"), "faults[0].end_s");
  expect_error(scenario_text("  - {kind: pitch_effectiveness, start_s: 1, effectiveness: 1.5}\n"),
               "faults[0].effectiveness: must be <= 1");
  expect_error(scenario_text("  - {kind: pitch_wobble, start_s: 1}\n"), "must be one of");
  expect_error(scenario_text("  - {kind: pitch_bias, start_s: 1, bias_dge: 3}\n"), "bias_deg: is required");
  expect_error(scenario_text("  []\n", "duraton_s: 3\n"), "duraton_s: is not a known key");
  expect_error(scenario_text("  []\n").replace(scenario_text("  []\n").find("set: 1"), 6, "set: 4"), "noise.set");
}

// A file that inherits another takes the keys it does not set from it, maps
// merged key by key; its own keys and mistakes are still checked.
TEST(ConfigFiles, InheritsTakesTheOtherFilesKeysAndOverridesItsOwn) {
  const std::string dir = ::testing::TempDir();
  std::ofstream(dir + "/base.yaml") << "a: 1\nnested: {x: 2, y: 3}\nb: 4\n";
  std::ofstream(dir + "/child.yaml") << "inherits: base.yaml\nnested: {y: 30}\nb: 40\n";
  const windpitch::config::YamlMap child = windpitch::config::YamlMap::load_file(dir + "/child.yaml");
  EXPECT_EQ(child.number("a"), 1.0);
  const windpitch::config::YamlMap nested = child.map("nested");
  EXPECT_EQ(nested.number("x"), 2.0);
  EXPECT_EQ(nested.number("y"), 30.0);
  nested.finish();
  EXPECT_EQ(child.number("b"), 40.0);
  child.finish();

  std::ofstream(dir + "/loop.yaml") << "inherits: loop.yaml\n";
  EXPECT_THROW(windpitch::config::YamlMap::load_file(dir + "/loop.yaml"), windpitch::config::ConfigError);
  std::ofstream(dir + "/orphan.yaml") << "inherits: missing.yaml\n";
  try {
    windpitch::config::YamlMap::load_file(dir + "/orphan.yaml");
    ADD_FAILURE() << "a missing parent must be an error";
  } catch (const windpitch::config::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("missing.yaml: cannot open"), std::string::npos) << e.what();
  }
}

TEST(PlantRuntime, HoldsThenFeathersWhenCommandsStopAndResumesWhenTheyReturn) {
  Scenario s = load_scenario(kScenarios + "fault_free.yaml");
  PlantRuntime plant(s, make_wind(s, 0.01), 1);
  for (int i = 0; i < 50; ++i) {
    plant.measure();
    plant.command({0.2, 0.2, 0.2});
    plant.step();
  }
  EXPECT_EQ(plant.mode(), PlantMode::normal);
  plant.measure();
  plant.step();  // one sample late: still normal
  EXPECT_EQ(plant.mode(), PlantMode::normal);
  plant.step();  // 0.02 s without a command: holding the last reference
  EXPECT_EQ(plant.mode(), PlantMode::holding);
  EXPECT_DOUBLE_EQ(plant.applied_reference()[0], 0.2);
  for (int i = 0; i < 98; ++i) plant.step();  // 1 s without a command
  EXPECT_EQ(plant.mode(), PlantMode::safe_feathering);
  for (int i = 0; i < 100; ++i) plant.step();
  EXPECT_NEAR(plant.applied_reference()[1], 0.2 + 1.01 * 5 * kDeg, 1e-9);  // 5 deg/s ramp
  for (int i = 0; i < 9; ++i) {
    plant.command({0.2, 0.2, 0.2});
    plant.step();
  }
  EXPECT_EQ(plant.mode(), PlantMode::safe_feathering);  // not before 0.1 s of fresh commands
  plant.command({0.2, 0.2, 0.2});
  plant.step();
  EXPECT_EQ(plant.mode(), PlantMode::normal);
  EXPECT_EQ(plant.missed_samples(), 200u);  // 1 + 1 + 98 + 100
}

TEST(PlantRuntime, InjectedFaultsStartNowAndClearNow) {
  Scenario s = load_scenario(kScenarios + "fault_free.yaml");
  PlantRuntime plant(s, make_wind(s, 0.01), 1);
  for (int i = 0; i < 100; ++i) plant.step();
  plant.inject({FaultKind::pitch_bias, 0, 2.0, 0, 5 * kDeg, 0});  // for 2 s from now
  plant.step();
  EXPECT_DOUBLE_EQ(plant.truth().faults.actuator[0].bias_rad, 5 * kDeg);
  plant.clear(FaultKind::pitch_bias, 0);
  plant.step();
  plant.step();
  EXPECT_DOUBLE_EQ(plant.truth().faults.actuator[0].bias_rad, 0.0);
}

// command_delay_samples: each command reaches the actuators that many samples
// after the one it answers; until then the actuators keep the initial pitch.
TEST(PlantRuntime, AppliesEachCommandTheConfiguredSamplesLate) {
  for (int delay : {0, 1, 3}) {
    Scenario s = load_scenario(kScenarios + "fault_free.yaml");
    s.command_delay_samples = delay;
    PlantRuntime plant(s, make_wind(s, 0.01), 1);
    for (int k = 0; k < 10; ++k) {
      plant.measure();
      plant.command({0.01 * k, 0.01 * k, 0.01 * k});
      plant.step();
      const double expected = k >= delay ? 0.01 * (k - delay) : s.initial.pitch_rad;
      EXPECT_DOUBLE_EQ(plant.applied_reference()[2], expected) << "delay " << delay << ", sample " << k;
    }
  }
  expect_error(scenario_text("  []\n", "command_delay_samples: 11\n"), "command_delay_samples");
}

}  // namespace
