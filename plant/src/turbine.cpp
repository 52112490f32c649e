#include "windpitch/plant/turbine.hpp"

#include <cmath>
#include <stdexcept>

#include "windpitch/units.hpp"

namespace windpitch::plant {
namespace {

// Where each state sits in the integrated vector x.
enum StateIndex : std::size_t {
  kRotorSpeed,      // omega_r [rad/s]
  kGeneratorSpeed,  // omega_g [rad/s]
  kShaftTorsion,    // theta_Delta, the drive train's twist [rad]
  kGeneratorTorque, // tau_g [N m]
  kRotorAzimuth,    // psi [rad]
  kFirstBladePitch  // blade i: pitch [rad] at kFirstBladePitch + 2i, its rate [rad/s] at + 1
};

}  // namespace

Turbine::Turbine(TurbineConfig config, std::shared_ptr<const turbine::AeroTable> aero, std::shared_ptr<const WindSeries> wind,
                 FaultSchedule faults, const InitialCondition& initial)
    : config_(config),
      aero_(std::move(aero)),
      wind_(std::move(wind)),
      rotor_wind_(config_.wind_geometry),
      faults_(std::move(faults)) {
  if (!aero_ || !wind_) throw std::invalid_argument("the turbine needs an aerodynamic table and a wind series");
  if (!(config_.sample_time_s > 0) || config_.substeps < 1) {
    throw std::invalid_argument("the sample time must be positive and there must be at least one sub-step");
  }
  const turbine::DriveTrainParameters& d = config_.drivetrain;
  x_[kRotorSpeed] = initial.rotor_speed_rad_s;
  x_[kGeneratorSpeed] = initial.generator_speed_rad_s;
  // Start with the shaft twisted as it would be at rest under the initial
  // generator torque, so that no spurious torsional transient rings.
  x_[kShaftTorsion] = d.gear_ratio * (d.generator_friction_nm_s_per_rad * initial.generator_speed_rad_s +
                            initial.generator_torque_nm) /
            (d.efficiency * d.torsion_stiffness_nm_per_rad);
  x_[kGeneratorTorque] = initial.generator_torque_nm;
  for (int i = 0; i < 3; ++i) x_[kFirstBladePitch + 2 * i] = initial.pitch_rad;
  active_ = faults_.at(0.0, d.efficiency);
  update_truth({initial.pitch_rad, initial.pitch_rad, initial.pitch_rad});
}

double Turbine::aerodynamic_torque(const Vector& x, double hub_wind_m_s, std::array<double, 3>* blade_wind) const {
  const turbine::RotorParameters& r = config_.rotor;
  const std::array<double, 3> winds = rotor_wind_.blades_m_s(hub_wind_m_s, x[kRotorAzimuth]);
  if (blade_wind != nullptr) *blade_wind = winds;
  double torque = 0;
  for (int i = 0; i < 3; ++i) {
    torque += turbine::blade_torque_nm(*aero_, r.air_density_kg_m3, r.radius_m, r.blade_count, x[kRotorSpeed], winds[i],
                                       x[kFirstBladePitch + 2 * i]);
  }
  return active_.aero_torque_scale * torque;  // BAPC scales C_q, hence C_p
}

Turbine::Vector Turbine::derivative(double time_s, const Vector& x, const std::array<double, 3>& reference,
                                    const std::array<ActuatorDynamics, 3>& dynamics,
                                    double torque_reference_nm) const {
  const double ta = aerodynamic_torque(x, wind_->at(time_s), nullptr);
  const auto r = drivetrain_rates(config_.drivetrain, active_.drivetrain_efficiency, {x[kRotorSpeed], x[kGeneratorSpeed], x[kShaftTorsion]}, ta,
                                  x[kGeneratorTorque]);
  Vector dx{};
  dx[kRotorSpeed] = r.rotor_acceleration_rad_s2;
  dx[kGeneratorSpeed] = r.generator_acceleration_rad_s2;
  dx[kShaftTorsion] = r.torsion_rate_rad_s;
  dx[kGeneratorTorque] = config_.generator.bandwidth_rad_s * (torque_reference_nm - x[kGeneratorTorque]);
  dx[kRotorAzimuth] = x[kRotorSpeed];
  for (int i = 0; i < 3; ++i) {
    const ActuatorState blade{x[kFirstBladePitch + 2 * i], x[kFirstBladePitch + 2 * i + 1]};
    const auto db = actuator_derivative(dynamics[i], active_.actuator[i], blade, reference[i]);
    dx[kFirstBladePitch + 2 * i] = db[0];
    dx[kFirstBladePitch + 2 * i + 1] = db[1];
  }
  return dx;
}

void Turbine::step(const std::array<double, 3>& reference) {
  const double t0 = truth_.time_s;
  active_ = faults_.at(t0, config_.drivetrain.efficiency);
  std::array<ActuatorDynamics, 3> dynamics;
  for (int i = 0; i < 3; ++i) dynamics[i] = actuator_dynamics(config_.actuator, active_.actuator[i]);
  const double torque_reference = torque_reference_nm();
  const auto f = [&](double t, const Vector& x) { return derivative(t, x, reference, dynamics, torque_reference); };
  const double h = config_.sample_time_s / config_.substeps;
  for (int k = 0; k < config_.substeps; ++k) {
    const double t = t0 + k * h;
    Vector next = rk4_step(x_, t, h, f);
    // A limit met or left inside the step is a kink in the dynamics that RK4
    // does not see: there, finer steps (step_convergence_test says how fine).
    if (config_.substeps_at_limits > 1 && limits_change(x_, next)) {
      const double fine = h / config_.substeps_at_limits;
      next = x_;
      for (int j = 0; j < config_.substeps_at_limits; ++j) {
        next = rk4_step(next, t + j * fine, fine, f);
        hold_limits(next);
      }
    }
    hold_limits(next);
    x_ = next;
    x_[kRotorAzimuth] = std::fmod(x_[kRotorAzimuth], kTwoPi);
  }
  truth_.time_s = t0 + config_.sample_time_s;
  update_truth(reference);
}

// Which limits bind each blade: rate at +-max, pitch at min or max.
int Turbine::limits_binding(const Vector& x) const {
  const PitchActuatorParameters& a = config_.actuator;
  int bits = 0;
  for (int i = 0; i < 3; ++i) {
    const double pitch = x[kFirstBladePitch + 2 * i], rate = x[kFirstBladePitch + 2 * i + 1];
    const int blade = (a.max_rate_rad_s > 0 && rate >= a.max_rate_rad_s) | (a.max_rate_rad_s > 0 && rate <= -a.max_rate_rad_s) << 1 |
                      (pitch <= a.min_pitch_rad) << 2 | (pitch >= a.max_pitch_rad) << 3;
    bits |= blade << (4 * i);
  }
  return bits;
}

bool Turbine::limits_change(const Vector& from, const Vector& to) const { return limits_binding(from) != limits_binding(to); }

void Turbine::hold_limits(Vector& x) const {
  for (int i = 0; i < 3; ++i) {
    const ActuatorState held = apply_limits(config_.actuator, {x[kFirstBladePitch + 2 * i], x[kFirstBladePitch + 2 * i + 1]});
    x[kFirstBladePitch + 2 * i] = held.pitch_rad;
    x[kFirstBladePitch + 2 * i + 1] = held.rate_rad_s;
  }
}

double generator_torque_reference_nm(const TurbineConfig& config, double generator_speed_rad_s,
                                     double electrical_power_w, bool& partial_load) {
  const turbine::GeneratorParameters& g = config.generator;
  const RegionSwitch& r = config.region_switch;
  const double wg = generator_speed_rad_s;
  if (r.enabled) {
    if (partial_load && (wg >= g.nominal_speed_rad_s || electrical_power_w >= g.rated_power_w)) {
      partial_load = false;
    } else if (!partial_load && wg < g.nominal_speed_rad_s - r.hysteresis_rad_s) {
      partial_load = true;
    }
    if (partial_load) return r.k_opt_nm_s2 * wg * std::abs(wg);
  }
  return config.torque_mode == GeneratorTorqueMode::constant_nominal
             ? turbine::nominal_generator_torque_nm(g)
             : g.rated_power_w / (g.efficiency * std::max(wg, 1.0));
}

double Turbine::torque_reference_nm() {
  return generator_torque_reference_nm(config_, x_[kGeneratorSpeed], truth_.electrical_power_w, truth_.partial_load);
}

void Turbine::update_truth(const std::array<double, 3>& reference) {
  TurbineTruth& t = truth_;
  t.drivetrain = {x_[kRotorSpeed], x_[kGeneratorSpeed], x_[kShaftTorsion]};
  t.azimuth_rad = x_[kRotorAzimuth];
  for (int i = 0; i < 3; ++i) t.blades[i] = {x_[kFirstBladePitch + 2 * i], x_[kFirstBladePitch + 2 * i + 1]};
  t.pitch_reference_rad = reference;
  t.generator_torque_nm = x_[kGeneratorTorque];
  t.hub_wind_m_s = wind_->at(t.time_s);
  t.aerodynamic_torque_nm = aerodynamic_torque(x_, t.hub_wind_m_s, &t.blade_wind_m_s);
  t.rotor_acceleration_rad_s2 = drivetrain_rates(config_.drivetrain, active_.drivetrain_efficiency, t.drivetrain,
                                                 t.aerodynamic_torque_nm, t.generator_torque_nm)
                                    .rotor_acceleration_rad_s2;
  t.electrical_power_w = config_.generator.efficiency * t.drivetrain.generator_speed_rad_s * t.generator_torque_nm;
  t.faults = active_;
}

}  // namespace windpitch::plant
