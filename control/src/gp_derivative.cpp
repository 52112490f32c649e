#include "windpitch/control/gp_derivative.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace windpitch::control {

std::vector<double> gp_derivative_weights(const GpSettings& s, double dt, int order) {
  if (s.window < 3 || !(s.length_scale_s > 0) || !(s.signal_std > 0) || !(s.noise_std > 0) || !(dt > 0) ||
      s.mean_degree < 0 || s.mean_degree > 2 || s.mean_degree + 1 >= s.window || order < 0 || order > 2) {
    throw std::invalid_argument("Gaussian-process derivative: window >= 3 (more than the mean's degree + 1), "
                                "positive length scale, signal and noise deviations, mean degree 0 to 2, order 0 to 2");
  }
  const int n = s.window, p = s.mean_degree + 1;
  const double l2 = s.length_scale_s * s.length_scale_s, sf2 = s.signal_std * s.signal_std;
  Eigen::VectorXd t(n);
  for (int i = 0; i < n; ++i) t(i) = -(n - 1 - i) * dt;  // the newest sample at t = 0
  Eigen::MatrixXd ky(n, n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) ky(i, j) = sf2 * std::exp(-(t(i) - t(j)) * (t(i) - t(j)) / (2 * l2));
  }
  ky.diagonal().array() += s.noise_std * s.noise_std;
  // d^order/dt*^order k(t*, t_i) at t* = 0 (order 0: the value itself).
  Eigen::VectorXd kd(n);
  for (int i = 0; i < n; ++i) {
    const double d = -t(i), k = sf2 * std::exp(-d * d / (2 * l2));
    kd(i) = order == 0 ? k : order == 1 ? -d / l2 * k : (d * d / (l2 * l2) - 1 / l2) * k;
  }
  // Basis h(t) = [1, t, t^2]: H is p x n; its derivative at t* = 0.
  Eigen::MatrixXd h(p, n);
  for (int r = 0; r < p; ++r) {
    for (int i = 0; i < n; ++i) h(r, i) = std::pow(t(i), r);
  }
  Eigen::VectorXd hd = Eigen::VectorXd::Zero(p);
  if (order < p) hd(order) = order == 2 ? 2.0 : 1.0;
  const Eigen::LDLT<Eigen::MatrixXd> ky_solver(ky);
  const Eigen::VectorXd ky_kd = ky_solver.solve(kd);          // K_y^-1 k*'
  const Eigen::MatrixXd ky_ht = ky_solver.solve(h.transpose());  // K_y^-1 H^T
  const Eigen::MatrixXd a = h * ky_ht;                         // H K_y^-1 H^T
  const Eigen::VectorXd r = hd - h * ky_kd;                    // R' = h*' - H K_y^-1 k*'
  const Eigen::VectorXd w = ky_kd + ky_ht * a.ldlt().solve(r);
  return std::vector<double>(w.data(), w.data() + n);
}

GpDerivative::GpDerivative(const GpSettings& s, double dt, int order)
    : weights_(gp_derivative_weights(s, dt, order)), ring_(weights_.size(), 0.0), noise_std_(s.noise_std),
      order_(order) {}

void GpDerivative::reset(double value) {
  std::fill(ring_.begin(), ring_.end(), value);
  estimate_ = order_ == 0 ? value : 0.0;
}

bool GpDerivative::finite() const {
  return std::isfinite(estimate_) && std::all_of(ring_.begin(), ring_.end(), [](double v) { return std::isfinite(v); });
}

double GpDerivative::update(double value) {
  const std::size_t n = ring_.size();
  newest_ = (newest_ + 1) % n;
  ring_[newest_] = value;
  double sum = 0;
  for (std::size_t i = 0; i < n; ++i) sum += weights_[i] * ring_[(newest_ + 1 + i) % n];  // oldest first
  estimate_ = sum;
  return sum;
}

double GpDerivative::noise_gain() const {
  double s = 0;
  for (double w : weights_) s += w * w;
  return noise_std_ * std::sqrt(s);
}

}  // namespace windpitch::control
