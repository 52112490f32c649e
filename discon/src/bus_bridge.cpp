#include "windpitch/discon/bus_bridge.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace windpitch::discon {
namespace {

using Clock = std::chrono::steady_clock;

std::chrono::nanoseconds from_seconds(double s) {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::duration<double>(s));
}

}  // namespace

BusBridge::BusBridge(const BridgeSettings& s, const plant::ReferenceLimits& limits,
                     const std::array<double, 3>& initial_pitch_rad)
    : settings_(s),
      participant_(bus::Participant::create(s.participant)),
      measurements_(participant_->create_writer<msg::Measurement>()),
      truths_(participant_->create_writer<msg::PlantTruth>()),
      commands_(participant_->create_reader<msg::PitchCommand>()),
      guard_(limits, initial_pitch_rad) {
  const auto wait = from_seconds(s.connect_timeout_s);
  if (!measurements_.wait_for_readers(1, wait) || !commands_.wait_for_writers(1, wait)) {
    throw std::runtime_error(std::string("bridge: no windpitch controller on ") + bus::to_string(s.participant.vendor) +
                             " domain " + std::to_string(s.participant.domain_id) + " within " +
                             std::to_string(s.connect_timeout_s) + " s (start `windpitch controller` first)");
  }
  if (s.truth_readers > 0 && !truths_.wait_for_readers(s.truth_readers, wait)) {
    throw std::runtime_error("bridge: fewer than " + std::to_string(s.truth_readers) + " PlantTruth reader(s) within " +
                             std::to_string(s.connect_timeout_s) + " s (truth_readers)");
  }
  truth_.drivetrain_efficiency = 1.0;
  truth_.aero_torque_scale = 1.0;
  truth_.pitch_effectiveness = {1.0, 1.0, 1.0};
}

BusBridge::~BusBridge() {
  measurements_.wait_for_acknowledgments(std::chrono::seconds(1));
  truths_.wait_for_acknowledgments(std::chrono::seconds(1));
}

Exchange BusBridge::exchange(const control::ControllerInput& in) {
  measurement_.turbine_id = settings_.turbine_id;
  measurement_.sample_sequence = sequence_;
  measurement_.sim_time_s = in.time_s;
  measurement_.rotor_speed_rad_s = in.rotor_speed_rad_s;
  measurement_.generator_speed_rad_s = in.generator_speed_rad_s;
  measurement_.pitch_rad = in.pitch_rad;
  measurement_.generator_torque_nm = in.generator_torque_nm;
  measurement_.electrical_power_w = in.electrical_power_w;
  measurement_.wind_speed_m_s = in.hub_wind_speed_m_s;
  measurement_.pitch_reference_applied_rad = guard_.reference();  // what the host applied: the last demand
  const auto sent = Clock::now();
  measurements_.write(measurement_);
  publish_truth(in);

  // The command for this sample; older answers (late ones) are dropped. The
  // first sample waits as long as the connection may take, sent again every
  // timeout: the controller's writer may match this reader after its first
  // answer (discovery is not symmetric), and it answers a repeat again.
  const bool first = sequence_ == 0;
  const auto deadline = sent + from_seconds(first ? settings_.connect_timeout_s : settings_.timeout_s);
  auto resend = sent + from_seconds(settings_.timeout_s);
  Exchange result = Exchange::held_late;
  while (result == Exchange::held_late) {
    bool found = false;
    while (commands_.take(command_)) {
      if (command_.turbine_id == settings_.turbine_id && command_.measurement_sequence == sequence_) {
        found = true;
        break;
      }
    }
    if (found) {
      if (guard_.accept(command_.pitch_reference_rad) == plant::CommandVerdict::rejected) {
        ++rejected_;
        result = Exchange::held_rejected;
      } else {
        round_trip_.add(std::chrono::duration<double>(Clock::now() - sent).count());
        result = Exchange::answered;
      }
      break;
    }
    const auto now = Clock::now();
    if (now >= deadline) break;
    if (first && now >= resend) {
      measurements_.write(measurement_);
      resend = now + from_seconds(settings_.timeout_s);
    }
    commands_.wait(std::min(deadline, first ? resend : deadline) - now);
  }
  // Paced to the truth's readers as the lockstep plant is: a monitor a
  // history (1000 samples) behind would lose samples. Every 250 samples,
  // wait (1 s at most) until they have them.
  if (sequence_ % 250 == 249 && truths_.status().matched_readers > 0) {
    truths_.wait_for_acknowledgments(std::chrono::seconds(1));
  }
  if (result != Exchange::answered) ++held_;
  if (result == Exchange::held_late) ++late_;
  ++sequence_;
  return result;
}

void BusBridge::publish_truth(const control::ControllerInput& in) {
  // What the host knows of its turbine; what it does not report stays 0.
  truth_.turbine_id = settings_.turbine_id;
  truth_.sample_sequence = sequence_;
  truth_.sim_time_s = in.time_s;
  truth_.mode = msg::PlantMode::PLANT_NORMAL;
  truth_.rotor_speed_rad_s = in.rotor_speed_rad_s;
  truth_.rotor_acceleration_rad_s2 =
      sequence_ > 0 && in.time_s > last_time_s_ ? (in.rotor_speed_rad_s - last_rotor_speed_rad_s_) / (in.time_s - last_time_s_)
                                                 : 0.0;
  truth_.generator_speed_rad_s = in.generator_speed_rad_s;
  truth_.pitch_rad = in.pitch_rad;
  truth_.pitch_reference_applied_rad = guard_.reference();
  truth_.generator_torque_nm = in.generator_torque_nm;
  truth_.electrical_power_w = in.electrical_power_w;
  truth_.hub_wind_m_s = in.hub_wind_speed_m_s;
  truth_.blade_wind_m_s = {in.hub_wind_speed_m_s, in.hub_wind_speed_m_s, in.hub_wind_speed_m_s};
  truth_.commands_applied = guard_.applied();
  truth_.commands_clamped = guard_.clamped();
  truth_.commands_rejected = rejected_;
  truth_.commands_late = late_;
  truth_.samples_unanswered = held_;
  if (sequence_ % 100 == 0) {  // a pass over the histogram: once a second at 100 Hz
    const LatencyPercentiles r = round_trip_.percentiles();
    truth_.round_trip_p50_s = r.p50_s;
    truth_.round_trip_p90_s = r.p90_s;
    truth_.round_trip_p99_s = r.p99_s;
    truth_.round_trip_p999_s = r.p999_s;
    truth_.round_trip_max_s = r.max_s;
  }
  truth_.controller_in_command.assign(command_.controller_name.c_str());
  truths_.write(truth_);
  last_rotor_speed_rad_s_ = in.rotor_speed_rad_s;
  last_time_s_ = in.time_s;
}

}  // namespace windpitch::discon
