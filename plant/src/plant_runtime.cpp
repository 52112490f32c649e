#include "windpitch/plant/plant_runtime.hpp"

#include <algorithm>
#include <cmath>

namespace windpitch::plant {
namespace {

int samples(double seconds, double sample_time_s) {
  return std::max(1, static_cast<int>(std::lround(seconds / sample_time_s)));
}

std::array<double, 3> collective(double v) { return {v, v, v}; }

}  // namespace

const char* to_string(PlantMode mode) {
  switch (mode) {
    case PlantMode::normal: return "normal";
    case PlantMode::holding: return "holding";
    case PlantMode::safe_feathering: return "safe_feathering";
  }
  return "?";
}

PlantRuntime::PlantRuntime(const Scenario& scenario, std::shared_ptr<const WindSeries> wind, std::uint64_t noise_seed)
    : setup_(scenario.turbine),
      turbine_(setup_.turbine, setup_.aero, std::move(wind), FaultSchedule(scenario.faults), scenario.initial),
      sensors_([&] {
        SensorParameters p = setup_.sensors;
        const double anemometer = p.noise.wind_m_s;
        p.noise = paper_noise_set(scenario.noise_set);
        p.noise.wind_m_s = anemometer;
        return p;
      }(), noise_seed),
      guard_(setup_.reference_limits, collective(scenario.initial.pitch_rad)),
      applied_(collective(scenario.initial.pitch_rad)),
      delay_samples_(scenario.command_delay_samples) {
  delayed_.fill(applied_);
  const double dt = setup_.turbine.sample_time_s;
  hold_after_samples_ = samples(setup_.supervision.hold_after_s, dt);
  feather_after_samples_ = samples(setup_.supervision.feather_after_s, dt);
  resume_after_samples_ = samples(setup_.supervision.resume_after_s, dt);
}

const MeasuredSignals& PlantRuntime::measure() {
  const TurbineTruth& t = turbine_.truth();
  measured_ = sensors_.measure({t.drivetrain.rotor_speed_rad_s, t.drivetrain.generator_speed_rad_s,
                                {t.blades[0].pitch_rad, t.blades[1].pitch_rad, t.blades[2].pitch_rad},
                                t.generator_torque_nm, t.hub_wind_m_s});
  measured_.pitch_reference_applied_rad = applied_;
  return measured_;
}

CommandVerdict PlantRuntime::command(const std::array<double, 3>& pitch_reference_rad) {
  const CommandVerdict verdict = guard_.accept(pitch_reference_rad);
  commanded_ = verdict != CommandVerdict::rejected;
  return verdict;
}

void PlantRuntime::step() {
  if (commanded_) {
    missed_in_row_ = 0;
    ++fresh_in_row_;
  } else {
    ++missed_in_row_;
    ++missed_total_;
    fresh_in_row_ = 0;
  }
  commanded_ = false;

  if (mode_ == PlantMode::safe_feathering) {
    if (fresh_in_row_ >= resume_after_samples_) mode_ = PlantMode::normal;
  } else if (missed_in_row_ >= feather_after_samples_) {
    mode_ = PlantMode::safe_feathering;
  } else {
    mode_ = missed_in_row_ >= hold_after_samples_ ? PlantMode::holding : PlantMode::normal;
  }

  if (mode_ == PlantMode::safe_feathering) {
    // Ramp each blade's reference towards feather from where it is.
    const SupervisionSettings& s = setup_.supervision;
    const double step = s.feather_rate_rad_s * setup_.turbine.sample_time_s;
    for (double& r : applied_) r = r < s.feather_pitch_rad ? std::min(r + step, s.feather_pitch_rad) : r;
    delayed_.fill(applied_);  // no command from before the safe mode comes out after it
  } else {
    applied_ = delayed(guard_.reference());  // the latest good reference (held when none came)
  }
  turbine_.step(applied_);
  ++sample_;
}

// The reference of command_delay_samples ago; this one waits its turn.
std::array<double, 3> PlantRuntime::delayed(const std::array<double, 3>& reference) {
  if (delay_samples_ == 0) return reference;
  const std::array<double, 3> due = delayed_[delayed_next_];
  delayed_[delayed_next_] = reference;
  delayed_next_ = (delayed_next_ + 1) % delay_samples_;
  return due;
}

void PlantRuntime::inject(Fault fault) {
  fault.start_s += time_s();
  if (std::isfinite(fault.end_s)) fault.end_s += time_s();
  turbine_.faults().add(fault);
}

void PlantRuntime::clear(FaultKind kind, std::uint32_t blade_mask) {
  turbine_.faults().clear(kind, blade_mask, time_s());
}

}  // namespace windpitch::plant
