#pragma once
// A dual number v + d epsilon (epsilon^2 = 0): evaluating a function on it
// gives the function and its exact derivative along d. The law uses it for
// the time derivative of the virtual control alpha_1, which the paper needs
// (eq. 42) but does not spell out.

#include <cmath>

namespace windpitch::control {

struct Dual {
  double v = 0;  // value
  double d = 0;  // derivative
  constexpr Dual() = default;
  constexpr Dual(double value, double derivative = 0) : v(value), d(derivative) {}
};

inline Dual operator+(Dual a, Dual b) { return {a.v + b.v, a.d + b.d}; }
inline Dual operator-(Dual a, Dual b) { return {a.v - b.v, a.d - b.d}; }
inline Dual operator-(Dual a) { return {-a.v, -a.d}; }
inline Dual operator*(Dual a, Dual b) { return {a.v * b.v, a.d * b.v + a.v * b.d}; }
inline Dual operator/(Dual a, Dual b) { return {a.v / b.v, (a.d * b.v - a.v * b.d) / (b.v * b.v)}; }
inline Dual sin(Dual a) { return {std::sin(a.v), a.d * std::cos(a.v)}; }
inline Dual cos(Dual a) { return {std::cos(a.v), -a.d * std::sin(a.v)}; }
inline Dual exp(Dual a) { return {std::exp(a.v), a.d * std::exp(a.v)}; }

// The same names for plain numbers, so that templated code reads alike for both.
inline double sin(double a) { return std::sin(a); }
inline double cos(double a) { return std::cos(a); }
inline double exp(double a) { return std::exp(a); }

inline double value(double x) { return x; }
inline double value(Dual x) { return x.v; }

}  // namespace windpitch::control
