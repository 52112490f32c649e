#include "windpitch/plant/faults.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "windpitch/units.hpp"

namespace windpitch::plant {
namespace {

bool on_blade(std::uint32_t mask, int blade) { return mask == 0 || (mask & (1u << blade)) != 0; }

}  // namespace

const char* to_string(FaultKind kind) {
  switch (kind) {
    case FaultKind::pitch_bias: return "pitch_bias";
    case FaultKind::pitch_effectiveness: return "pitch_effectiveness";
    case FaultKind::pitch_dynamics: return "pitch_dynamics";
    case FaultKind::blade_aero_profile: return "blade_aero_profile";
    case FaultKind::drivetrain_efficiency: return "drivetrain_efficiency";
  }
  return "?";
}

std::optional<FaultKind> fault_kind_from_string(std::string_view name) {
  for (FaultKind k : kAllFaultKinds) {
    if (name == to_string(k)) return k;
  }
  return std::nullopt;
}

std::vector<std::string> fault_kind_names() {
  std::vector<std::string> names;
  for (FaultKind k : kAllFaultKinds) names.emplace_back(to_string(k));
  return names;
}

FaultSchedule::FaultSchedule(std::vector<Fault> faults) {
  for (const Fault& f : faults) add(f);
}

void check_fault(const Fault& f) {
  const std::string what = std::string(to_string(f.kind)) + " fault: ";
  if (!std::isfinite(f.start_s) || std::isnan(f.end_s) || f.end_s < f.start_s) {
    throw std::invalid_argument(what + "needs a finite start and an end not before it");
  }
  if (!std::isfinite(f.value) || !std::isfinite(f.value2)) throw std::invalid_argument(what + "size is not finite");
  if (f.blade_mask > 7) throw std::invalid_argument(what + "blade mask must be 0 to 7 (bits for blades 0, 1, 2)");
  switch (f.kind) {
    case FaultKind::pitch_effectiveness:
      if (!(f.value > 0 && f.value <= 1)) throw std::invalid_argument(what + "rho must be in (0, 1]");
      break;
    case FaultKind::pitch_dynamics:
      if (f.value < 0 || f.value > 1 || f.value2 < 0 || f.value2 > 1) {
        throw std::invalid_argument(what + "alpha_f1 and alpha_f2 must be in [0, 1]");
      }
      break;
    case FaultKind::blade_aero_profile:
    case FaultKind::drivetrain_efficiency:
      if (!(f.value > 0 && f.value <= 1)) throw std::invalid_argument(what + "the factor must be in (0, 1]");
      break;
    case FaultKind::pitch_bias:
      if (std::abs(f.value) > kPi / 2) throw std::invalid_argument(what + "the bias must be within +-90 deg");
      break;
  }
}

void FaultSchedule::add(const Fault& f) {
  check_fault(f);
  const auto position = std::upper_bound(faults_.begin(), faults_.end(), f.start_s,
                                         [](double t, const Fault& g) { return t < g.start_s; });
  faults_.insert(position, f);
}

void FaultSchedule::clear(FaultKind kind, std::uint32_t blade_mask, double time_s) {
  for (Fault& f : faults_) {
    const bool same_blades = blade_mask == 0 || f.blade_mask == 0 || (f.blade_mask & blade_mask) != 0;
    if (f.kind == kind && same_blades && f.start_s <= time_s && time_s <= f.end_s) f.end_s = time_s;
  }
}

FaultState FaultSchedule::at(double time_s, double healthy_drivetrain_efficiency) const {
  FaultState s;
  s.drivetrain_efficiency = healthy_drivetrain_efficiency;
  for (const Fault& f : faults_) {
    if (f.start_s > time_s) break;
    if (time_s > f.end_s) continue;
    s.active_mask |= 1u << static_cast<unsigned>(f.kind);
    switch (f.kind) {
      case FaultKind::blade_aero_profile:
        s.aero_torque_scale = f.value;
        continue;
      case FaultKind::drivetrain_efficiency:
        s.drivetrain_efficiency = f.value;
        continue;
      default:
        break;
    }
    for (int blade = 0; blade < 3; ++blade) {
      if (!on_blade(f.blade_mask, blade)) continue;
      ActuatorFaults& a = s.actuator[blade];
      if (f.kind == FaultKind::pitch_bias) a.bias_rad = f.value;
      if (f.kind == FaultKind::pitch_effectiveness) a.effectiveness = f.value;
      if (f.kind == FaultKind::pitch_dynamics) {
        a.alpha_f1 = f.value;
        a.alpha_f2 = f.value2;
      }
    }
  }
  return s;
}

}  // namespace windpitch::plant
