#include "windpitch/control/speed_filter.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "windpitch/units.hpp"

namespace windpitch::control {

void SecondOrderSection::reset(double value) {
  x1_ = x2_ = value;
  const double dc_gain = (b0_ + b1_ + b2_) / (1 + a1_ + a2_);
  y1_ = y2_ = dc_gain * value;
}

double SecondOrderSection::step(double x) {
  const double y = b0_ * x + b1_ * x1_ + b2_ * x2_ - a1_ * y1_ - a2_ * y2_;
  x2_ = x1_;
  x1_ = x;
  y2_ = y1_;
  y1_ = y;
  return y;
}

namespace {

// (n2 s^2 + n1 s + n0) / (s^2 + d1 s + d0) with s = K (z - 1) / (z + 1),
// K = 2 / dt.
SecondOrderSection bilinear(double n2, double n1, double n0, double d1, double d0, double dt) {
  const double k = 2 / dt, k2 = k * k;
  const double a0 = k2 + d1 * k + d0;
  return {(n2 * k2 + n1 * k + n0) / a0, (2 * n0 - 2 * n2 * k2) / a0, (n2 * k2 - n1 * k + n0) / a0,
          (2 * d0 - 2 * k2) / a0, (k2 - d1 * k + d0) / a0};
}

void check_frequency(double w, double dt, const char* what) {
  if (!(w > 0) || !(w < kPi / dt)) {
    throw std::invalid_argument(std::string(what) + " must be above 0 and below the Nyquist frequency");
  }
}

}  // namespace

SecondOrderSection first_order_low_pass(double w, double dt) {
  check_frequency(w, dt, "the low-pass corner");
  const double k = 2 / dt;
  return {w / (k + w), w / (k + w), 0, (w - k) / (k + w), 0};
}

SecondOrderSection second_order_low_pass(double w, double zeta, double dt) {
  check_frequency(w, dt, "the low-pass corner");
  if (!(zeta > 0)) throw std::invalid_argument("the low-pass damping must be above 0");
  return bilinear(0, 0, w * w, 2 * zeta * w, w * w, dt);
}

SecondOrderSection notch(double w, double beta_num, double beta_den, double dt) {
  check_frequency(w, dt, "the notch frequency");
  if (!(beta_num >= 0) || !(beta_den > beta_num)) {
    throw std::invalid_argument("the notch needs 0 <= beta_num < beta_den");
  }
  return bilinear(1, 2 * beta_num * w, w * w, 2 * beta_den * w, w * w, dt);
}

SpeedFilter::SpeedFilter(const SpeedFilterSettings& s, double dt) {
  if (s.low_pass_corner_rad_s > 0) {
    low_pass_ = s.low_pass_damping > 0 ? second_order_low_pass(s.low_pass_corner_rad_s, s.low_pass_damping, dt)
                                       : first_order_low_pass(s.low_pass_corner_rad_s, dt);
  }
  if (s.notch_frequency_rad_s > 0) notch_ = notch(s.notch_frequency_rad_s, s.notch_beta_num, s.notch_beta_den, dt);
}

void SpeedFilter::reset(double value) {
  low_pass_.reset(value);
  notch_.reset(value);
}

}  // namespace windpitch::control
