#pragma once
// The time-varying asymmetric constraints of the paper's Section 5 (eq. 40)
// and the terms they add to the virtual controls (eqs. 41, 42).
//
//   upper(t) = a_up exp(-phi t) + b_up        lower(t) = a_low exp(-phi t) - b_low
//   delta(t) = upper(t) if e >= 0, lower(t) if e < 0
//   a_up = e(0), a_low = 0 if e(0) >= 0; a_up = 0, a_low = e(0) otherwise
//   Y = pi chi^2 / 2, chi = e / delta
//   alpha_bar = delta delta' sin(2Y) / (e pi) - e delta' / delta
// with Remark 2's first Maclaurin term for the 0/0 at e = 0: for |e| <
// epsilon, delta delta' sin(2Y) / (e pi) is replaced by delta' e / delta
// (so alpha_bar = 0 there). Templated on the number type so that the law can
// take exact time derivatives through Dual.

#include <cmath>

#include "windpitch/control/dual.hpp"
#include "windpitch/units.hpp"

namespace windpitch::control {

struct ConstraintParameters {
  double phi = 0.02;      // decay rate [1/s]
  double b_upper = 0.02;  // final distance above the reference (positive)
  double b_lower = 0.02;  // final distance below the reference (positive)
  double epsilon = 0.001; // Remark 2's switch to the series term
  // Added to |e(0)| in a_up or a_low (0: the paper's a = e(0)). Room for the
  // transient the plant cannot avoid after t = 0 (docs/mnacc.md).
  double start_margin = 0.0;
};

class TimeVaryingConstraint {
 public:
  TimeVaryingConstraint() = default;
  // a_up and a_low from the initial error (Algorithm 1, step 1.2).
  TimeVaryingConstraint(const ConstraintParameters& p, double initial_error)
      : p_(p),
        a_upper_(initial_error >= 0 ? initial_error + p.start_margin : 0.0),
        a_lower_(initial_error < 0 ? initial_error - p.start_margin : 0.0) {}

  template <class T>
  T upper(T t) const {
    return T(a_upper_) * exp(T(-p_.phi) * t) + T(p_.b_upper);
  }
  template <class T>
  T lower(T t) const {
    return T(a_lower_) * exp(T(-p_.phi) * t) - T(p_.b_lower);
  }
  // delta(t) for an error of this sign.
  template <class T>
  T bound(double error, T t) const {
    return error >= 0 ? upper(t) : lower(t);
  }
  // alpha_bar of eqs. 41, 42 for error e at time t; delta' by exact
  // differentiation of delta along t.
  template <class T>
  T alpha_bar(T e, T t) const;

  const ConstraintParameters& parameters() const { return p_; }
  double a_upper() const { return a_upper_; }
  double a_lower() const { return a_lower_; }

 private:
  ConstraintParameters p_;
  double a_upper_ = 0, a_lower_ = 0;
};

template <class T>
T TimeVaryingConstraint::alpha_bar(T e, T t) const {
  // delta and its time derivative, as numbers of type T in e's direction of
  // differentiation: delta' = -a phi exp(-phi t) (b is constant here).
  const double a = value(e) >= 0 ? a_upper_ : a_lower_;
  const T delta = bound(value(e), t);
  const T delta_rate = T(-a * p_.phi) * exp(T(-p_.phi) * t);
  const T y = T(kPi / 2) * (e / delta) * (e / delta);
  const T first = std::abs(value(e)) < p_.epsilon ? delta_rate * e / delta
                                                  : delta * delta_rate * sin(T(2.0) * y) / (e * T(kPi));
  return first - e * delta_rate / delta;
}

}  // namespace windpitch::control
