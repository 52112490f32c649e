#pragma once
// The DISCON library's bridge mode: the host (OpenFAST) is the plant of the
// distributed system. Each call's measurements go on the bus as this
// turbine's Measurement (and a PlantTruth of what the host reports, for the
// monitor and the console); the windpitch controller service's PitchCommand
// for that sample comes back as the demand. A command that does not come
// within the timeout, or that is not a usable reference, is not applied:
// the last demand is held and the call says so. The same IDL and QoS as
// every other participant; the vendor is chosen in the input file.

#include <array>
#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "windpitch/bus/participant.hpp"
#include "windpitch/control/pitch_law.hpp"
#include "windpitch/latency_histogram.hpp"
#include "windpitch/plant/command_guard.hpp"

namespace windpitch::discon {

struct BridgeSettings {
  bool enabled = false;
  bus::ParticipantConfig participant;   // vendor, domain, name, DDS Security
  std::uint32_t turbine_id = 1;
  double timeout_s = 0.05;              // a sample's command [s]
  double connect_timeout_s = 10.0;      // the controller's first appearance [s]
  // Readers of PlantTruth (monitors) to wait for, as long, before the first
  // sample, as the lockstep plant's --wait-for-truth-readers: so that a
  // monitor judges every sample, the first ones included.
  int truth_readers = 0;
};

enum class Exchange : std::uint8_t { answered, held_late, held_rejected };
constexpr const char* to_string(Exchange e) {
  return e == Exchange::answered ? "answered" : e == Exchange::held_late ? "held_late" : "held_rejected";
}

class BusBridge {
 public:
  // Joins the domain and waits for a controller (a reader of Measurement and
  // a writer of PitchCommand). Throws bus::BusError, or std::runtime_error
  // when no controller appears within connect_timeout_s.
  BusBridge(const BridgeSettings& settings, const plant::ReferenceLimits& limits,
            const std::array<double, 3>& initial_pitch_rad);
  ~BusBridge();

  // One sample: its Measurement out, the controller's command for it back.
  // Allocates nothing; blocks up to the timeout.
  Exchange exchange(const control::ControllerInput& in);
  const std::array<double, 3>& demand_rad() const { return guard_.reference(); }

  std::uint64_t samples() const { return sequence_; }
  std::uint64_t held() const { return held_; }
  std::uint64_t rejected() const { return rejected_; }
  LatencyPercentiles round_trip() const { return round_trip_.percentiles(); }

 private:
  void publish_truth(const control::ControllerInput& in);

  BridgeSettings settings_;
  std::unique_ptr<bus::Participant> participant_;
  bus::Writer<msg::Measurement> measurements_;
  bus::Writer<msg::PlantTruth> truths_;
  bus::Reader<msg::PitchCommand> commands_;
  plant::CommandGuard guard_;
  msg::Measurement measurement_{};
  msg::PlantTruth truth_{};
  msg::PitchCommand command_{};
  std::uint64_t sequence_ = 0, held_ = 0, rejected_ = 0, late_ = 0;
  double last_rotor_speed_rad_s_ = 0, last_time_s_ = 0;
  LatencyHistogram round_trip_;
};

}  // namespace windpitch::discon
