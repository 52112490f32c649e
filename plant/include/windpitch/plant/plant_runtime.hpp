#pragma once
// One turbine as the plant service runs it: the turbine, its sensors, the
// guard on incoming commands, and the supervision that holds the last
// reference when commands are late and feathers the blades when they stop.
// Pure and deterministic: the DDS service and the in-process simulation both
// drive it, one sample at a time:
//
//   measure()          the measurement of the present sample
//   command(ref)       the answer to it, if one came (at most once a sample)
//   step()             advance one sample period
//
// Supervision counts samples, not wall time, so it behaves the same in real
// time and in lockstep.

#include <array>
#include <cstdint>
#include <memory>

#include "windpitch/plant/command_guard.hpp"
#include "windpitch/plant/sensors.hpp"
#include "windpitch/plant/setup.hpp"
#include "windpitch/plant/turbine.hpp"

namespace windpitch::plant {

enum class PlantMode : std::uint8_t { normal, holding, safe_feathering };

class PlantRuntime {
 public:
  PlantRuntime(const Scenario& scenario, std::shared_ptr<const WindSeries> wind, std::uint64_t noise_seed);

  const MeasuredSignals& measure();
  CommandVerdict command(const std::array<double, 3>& pitch_reference_rad);
  void step();

  // Faults injected at run time act from the present time on.
  void inject(Fault fault);
  void clear(FaultKind kind, std::uint32_t blade_mask);

  std::uint64_t sample() const { return sample_; }
  double time_s() const { return turbine_.truth().time_s; }
  PlantMode mode() const { return mode_; }
  const TurbineTruth& truth() const { return turbine_.truth(); }
  const CommandGuard& guard() const { return guard_; }
  const Turbine& turbine() const { return turbine_; }
  const TurbineSetup& setup() const { return setup_; }
  std::uint64_t missed_samples() const { return missed_total_; }
  // The reference the actuators got in the last step [rad].
  const std::array<double, 3>& applied_reference() const { return applied_; }

 private:
  std::array<double, 3> delayed(const std::array<double, 3>& reference);

  TurbineSetup setup_;
  Turbine turbine_;
  Sensors sensors_;
  CommandGuard guard_;
  MeasuredSignals measured_;
  PlantMode mode_ = PlantMode::normal;
  std::array<double, 3> applied_;
  // The commands on their way to the actuators, oldest at delayed_next_.
  std::array<std::array<double, 3>, kMaxCommandDelaySamples> delayed_{};
  int delay_samples_ = 0, delayed_next_ = 0;
  std::uint64_t sample_ = 0;
  std::uint64_t missed_total_ = 0;
  int missed_in_row_ = 0;    // samples without a fresh command
  int fresh_in_row_ = 0;     // fresh commands in a row (ends the safe mode)
  bool commanded_ = false;   // a command came for the present sample
  int hold_after_samples_, feather_after_samples_, resume_after_samples_;
};

const char* to_string(PlantMode mode);

}  // namespace windpitch::plant
