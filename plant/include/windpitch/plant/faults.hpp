#pragma once
// Faults of the paper (Section 2 and 8.2): pitch actuator bias and
// effectiveness loss (eq. 5), dynamic change (eq. 49), blade aerodynamic
// profile change (BAPC, C_q scaled) and drive-train efficiency loss. Each
// fault has a start, an end and a size; faults overlap freely. Where two
// faults of the same kind act on the same blade at once, the one that started
// last sets the value.

#include <array>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "windpitch/plant/pitch_actuator.hpp"

namespace windpitch::plant {

enum class FaultKind : std::uint8_t {
  pitch_bias,             // value: Phi [rad]
  pitch_effectiveness,    // value: rho [-]
  pitch_dynamics,         // value: alpha_f1, value2: alpha_f2 [-]
  blade_aero_profile,     // value: C_q multiplier [-] (paper: 0.9)
  drivetrain_efficiency,  // value: eta_dt [-] (paper: 0.97 * 0.95)
};
inline constexpr int kFaultKindCount = 5;
inline constexpr std::array<FaultKind, kFaultKindCount> kAllFaultKinds{
    FaultKind::pitch_bias, FaultKind::pitch_effectiveness, FaultKind::pitch_dynamics, FaultKind::blade_aero_profile,
    FaultKind::drivetrain_efficiency};

struct Fault {
  FaultKind kind = FaultKind::pitch_bias;
  double start_s = 0;
  double end_s = std::numeric_limits<double>::infinity();  // active while start <= t <= end
  std::uint32_t blade_mask = 0;  // bit i: blade i; 0: all blades (pitch faults only)
  double value = 0;
  double value2 = 0;
};

struct FaultState {
  std::array<ActuatorFaults, 3> actuator{};
  double aero_torque_scale = 1.0;
  double drivetrain_efficiency;  // the healthy value when no fault acts
  std::uint32_t active_mask = 0;  // bit (1 << kind)
};

// Throws std::invalid_argument saying which fault is wrong and why: the one
// statement of a fault's valid sizes, for the schedule and for the tools that
// check an order before they send it.
void check_fault(const Fault& fault);

class FaultSchedule {
 public:
  FaultSchedule() = default;
  explicit FaultSchedule(std::vector<Fault> faults);

  // Throws as check_fault.
  void add(const Fault& fault);
  // Ends every fault of this kind on these blades that is active at `time_s`.
  void clear(FaultKind kind, std::uint32_t blade_mask, double time_s);

  // The faults in force at a time. Allocates nothing.
  FaultState at(double time_s, double healthy_drivetrain_efficiency) const;
  const std::vector<Fault>& faults() const { return faults_; }

 private:
  std::vector<Fault> faults_;  // in order of start time (stable), so the latest start wins
};

const char* to_string(FaultKind kind);  // "pitch_bias", ...: the one spelling of each kind
std::optional<FaultKind> fault_kind_from_string(std::string_view name);
std::vector<std::string> fault_kind_names();

}  // namespace windpitch::plant
