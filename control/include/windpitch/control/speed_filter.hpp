#pragma once
// The measured speeds filtered as a turbine controller filters them: ROSCO's
// practice is a low-pass filter on the generator speed (first or second
// order) and a notch at a structural mode (there the tower's; on this
// drive-train plant the drive train's torsion, about 28 rad/s). Each is a
// second-order section from its continuous transfer function by the bilinear
// transform at the sample time, as ROSCO discretises them:
//
//   first-order low-pass   w / (s + w)
//   second-order low-pass  w^2 / (s^2 + 2 zeta w s + w^2)
//   notch                  (s^2 + 2 beta_num w s + w^2) / (s^2 + 2 beta_den w s + w^2)
//
// All three pass a constant unchanged, so a filter reset to a value holds it.
// FilteredLaw (filtered_law.hpp) puts one in front of any law.

namespace windpitch::control {

// y_k = b0 x_k + b1 x_{k-1} + b2 x_{k-2} - a1 y_{k-1} - a2 y_{k-2}
class SecondOrderSection {
 public:
  SecondOrderSection() = default;  // passes its input through
  SecondOrderSection(double b0, double b1, double b2, double a1, double a2)
      : b0_(b0), b1_(b1), b2_(b2), a1_(a1), a2_(a2) {}
  void reset(double value);  // as after a constant input of value for ever
  double step(double x);

 private:
  double b0_ = 1, b1_ = 0, b2_ = 0, a1_ = 0, a2_ = 0;
  double x1_ = 0, x2_ = 0, y1_ = 0, y2_ = 0;
};

SecondOrderSection first_order_low_pass(double corner_rad_s, double dt_s);
SecondOrderSection second_order_low_pass(double corner_rad_s, double damping, double dt_s);
SecondOrderSection notch(double frequency_rad_s, double beta_num, double beta_den, double dt_s);

struct SpeedFilterSettings {
  double low_pass_corner_rad_s = 0;  // 0: no low-pass
  double low_pass_damping = 0;       // 0: first order; else second order with this damping
  double notch_frequency_rad_s = 0;  // 0: no notch
  double notch_beta_num = 0, notch_beta_den = 0;
  bool any() const { return low_pass_corner_rad_s > 0 || notch_frequency_rad_s > 0; }
};

// The low-pass, then the notch. Throws std::invalid_argument for settings a
// filter cannot have (a corner at or above the Nyquist frequency, a
// negative damping, beta_den not above beta_num).
class SpeedFilter {
 public:
  SpeedFilter() = default;
  SpeedFilter(const SpeedFilterSettings& s, double dt_s);
  void reset(double value);
  double step(double x) { return notch_.step(low_pass_.step(x)); }

 private:
  SecondOrderSection low_pass_, notch_;
};

}  // namespace windpitch::control
