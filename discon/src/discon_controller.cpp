#include "windpitch/discon/discon_controller.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "windpitch/control/law_config.hpp"
#include "windpitch/discon/swap_array.hpp"
#include "windpitch/plant/setup.hpp"
#include "windpitch/units.hpp"

namespace windpitch::discon {
namespace {

// The host's interval is single precision: 0.01 arrives as 0.0099999998.
constexpr double kIntervalTolerance = 1e-5;  // relative

constexpr const char* kSignalsHeader =
    "time_s,status,law_status,pitch_demand_deg_1,pitch_demand_deg_2,pitch_demand_deg_3,generator_torque_demand_nm,"
    "e1_rad_s,e1_upper_rad_s,e1_lower_rad_s,e2_rad_s2,e2_upper_rad_s2,e2_lower_rad_s2,nussbaum_gain,"
    "theta_f_estimate,actuator_offset_estimate_deg,integrator_state,output_saturated\n";

}  // namespace

DisconController::DisconController(const std::string& infile, const std::string& outname)
    : settings_(load_discon_settings(infile)) {
  const plant::TurbineSetup setup = plant::load_turbine(settings_.turbine_file);
  turbine_ = setup.turbine;
  turbine::TurbineConstants constants = plant::turbine_constants(setup);
  if (settings_.sample_time_s > 0) constants.sample_time_s = settings_.sample_time_s;
  sample_time_s_ = constants.sample_time_s;
  reference_limits_ = setup.reference_limits;
  supervision_ = setup.supervision;
  if (!settings_.bridge.enabled) {
    law_ = control::make_law(settings_.law, settings_.law_file, constants);
    guard_ = std::make_unique<control::GuardedLaw>(*law_, turbine::physical_ranges(constants), sample_time_s_);
  }
  if (settings_.signals_csv) {
    const std::string path = outname + ".windpitch.csv";
    signals_ = std::fopen(path.c_str(), "w");
    if (signals_ == nullptr) throw std::runtime_error("cannot write the law's signals to " + path);
    std::fputs(kSignalsHeader, signals_);
  }
}

DisconController::~DisconController() {
  if (signals_ != nullptr) std::fclose(signals_);
}

int DisconController::check_host(const float* swap, char* message, std::size_t capacity) const {
  const double interval = at(swap, record::communication_interval_s);
  if (!(std::abs(interval - sample_time_s_) <= kIntervalTolerance * sample_time_s_)) {
    std::snprintf(message, capacity,
                  "windpitch DISCON: the communication interval avrSWAP(3) (ServoDyn's DLL_DT) is %.6g s, but the %s law "
                  "of %s is designed for %.6g s: set DLL_DT to %.6g in ServoDyn, or sample_time_s in %s",
                  interval, settings_.bridge.enabled ? "controller service's" : settings_.law.c_str(),
                  settings_.file.c_str(), sample_time_s_, sample_time_s_,
                  settings_.file.c_str());
    return kCallFailed;
  }
  if (std::lround(at(swap, record::pitch_actuator_type)) != 0) {
    std::snprintf(message, capacity, "windpitch DISCON: avrSWAP(10) asks for a pitch rate actuator; the laws demand positions");
    return kCallFailed;
  }
  if (std::lround(at(swap, record::blade_count)) != 3) {
    std::snprintf(message, capacity, "windpitch DISCON: avrSWAP(61) says %ld blades; the laws pitch three",
                  std::lround(at(swap, record::blade_count)));
    return kCallFailed;
  }
  return kCallOk;
}

int DisconController::step(float* swap, char* message, std::size_t capacity) {
  if (const int fail = check_host(swap, message, capacity); fail != kCallOk) return fail;
  control::ControllerInput in;
  in.time_s = at(swap, record::time_s);
  in.rotor_speed_rad_s = at(swap, record::rotor_speed_rad_s);
  in.generator_speed_rad_s = at(swap, record::generator_speed_rad_s);
  in.pitch_rad = {at(swap, record::blade1_pitch_rad), at(swap, record::blade2_pitch_rad),
                  at(swap, record::blade3_pitch_rad)};
  in.generator_torque_nm = at(swap, record::measured_generator_torque_nm);
  in.electrical_power_w = at(swap, record::measured_electrical_power_w);
  in.hub_wind_speed_m_s = at(swap, record::hub_wind_speed_m_s);
  in.has_applied_reference = false;  // the host applies what this library demanded

  std::array<double, 3> demand{};
  const int result = settings_.bridge.enabled ? bridge_demand(in, demand, message, capacity)
                                              : law_demand(in, demand, message, capacity);
  for (int blade = 0; blade < 3; ++blade) at(swap, record::blade1_pitch_demand_rad + blade) = static_cast<float>(demand[blade]);
  at(swap, record::collective_pitch_demand_rad) = static_cast<float>(demand[0]);
  at(swap, record::pitch_rate_demand_rad_s) = 0.0f;
  if (settings_.torque_demand) {
    at(swap, record::generator_torque_demand_nm) = static_cast<float>(
        plant::generator_torque_reference_nm(turbine_, in.generator_speed_rad_s, in.electrical_power_w, partial_load_));
  }
  at(swap, record::generator_contactor) = 1.0f;
  at(swap, record::shaft_brake) = 0.0f;
  at(swap, record::yaw_rate_demand_rad_s) = 0.0f;
  at(swap, record::pitch_override) = 0.0f;
  at(swap, record::torque_override) = 0.0f;
  at(swap, record::logging_channels) = 0.0f;
  write_signals(swap, settings_.bridge.enabled ? to_string(reported_exchange_) : control::to_string(guard_->status()),
                guard_ ? guard_->output() : control::ControllerOutput{});
  return result;
}

int DisconController::law_demand(const control::ControllerInput& in, std::array<double, 3>& demand, char* message,
                                 std::size_t capacity) {
  const control::ControllerOutput& out = guard_->step(in);
  if (guard_->answer()) {
    last_demand_ = out.pitch_reference_rad;
  } else if (!has_demand_) {
    // Nothing valid yet: the blades where they are, inside their range.
    for (int b = 0; b < 3; ++b) {
      const double pitch = in.pitch_rad[b];
      last_demand_[b] = std::isfinite(pitch) ? std::clamp(pitch, turbine_.actuator.min_pitch_rad,
                                                          turbine_.actuator.max_pitch_rad)
                                             : turbine_.actuator.max_pitch_rad;
    }
  } else if (guard_->status() == control::LawStatus::silent) {
    // Held too long: as the plant's supervision does when commands stop,
    // towards feather at the turbine file's rate (the host has no such guard).
    const double step = supervision_.feather_rate_rad_s * sample_time_s_;
    for (double& d : last_demand_) d = std::min(d + step, std::max(d, supervision_.feather_pitch_rad));
  }
  has_demand_ = true;
  demand = last_demand_;
  // A held or restarted sample is worth a warning, once per change.
  const control::LawStatus status = guard_->status();
  if (status == reported_) return kCallOk;
  reported_ = status;
  if (status == control::LawStatus::ok) return kCallOk;
  std::snprintf(message, capacity, "windpitch DISCON: %s at t = %.3f s: %s", control::to_string(status), in.time_s,
                guard_->last_rejection());
  return kCallWarning;
}

int DisconController::bridge_demand(const control::ControllerInput& in, std::array<double, 3>& demand, char* message,
                                    std::size_t capacity) {
  if (!bridge_) bridge_ = std::make_unique<BusBridge>(settings_.bridge, reference_limits_, in.pitch_rad);
  const Exchange exchange = bridge_->exchange(in);
  demand = bridge_->demand_rad();
  // Held samples are worth a warning when they begin and when they end.
  if (exchange == reported_exchange_) return kCallOk;
  const Exchange before = reported_exchange_;
  reported_exchange_ = exchange;
  if (exchange == Exchange::answered) {
    std::snprintf(message, capacity, "windpitch DISCON bridge: commands again at t = %.3f s after %llu held sample(s)",
                  in.time_s, static_cast<unsigned long long>(bridge_->held() - held_since_));
    return kCallWarning;
  }
  if (before == Exchange::answered) held_since_ = bridge_->held() - 1;
  std::snprintf(message, capacity, "windpitch DISCON bridge: %s at t = %.3f s: the last demand is held",
                exchange == Exchange::held_late ? "no command within the timeout" : "a command that is not a usable reference",
                in.time_s);
  return kCallWarning;
}

void DisconController::write_signals(const float* swap, const char* status, const control::ControllerOutput& out) {
  if (signals_ == nullptr) return;
  const control::ControllerSignals& s = out.signals;
  std::fprintf(signals_, "%.6f,%ld,%s,%.6f,%.6f,%.6f,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.6f,%.9g,%d\n",
               static_cast<double>(at(swap, record::time_s)), std::lround(at(swap, record::status)),
               status, rad_to_deg(at(swap, record::blade1_pitch_demand_rad)),
               rad_to_deg(at(swap, record::blade1_pitch_demand_rad + 1)),
               rad_to_deg(at(swap, record::blade1_pitch_demand_rad + 2)),
               static_cast<double>(at(swap, record::generator_torque_demand_nm)), s.e1_rad_s, s.e1_upper_rad_s,
               s.e1_lower_rad_s, s.e2_rad_s2, s.e2_upper_rad_s2, s.e2_lower_rad_s2, s.nussbaum_gain, s.theta_f_estimate,
               rad_to_deg(s.actuator_offset_estimate_rad), s.integrator_state, s.output_saturated ? 1 : 0);
}

}  // namespace windpitch::discon
