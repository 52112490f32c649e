#pragma once
// The derivative of a sampled signal by Gaussian-process regression over a
// sliding window, as the paper obtains the rotor acceleration (Section 3,
// refs. 31-33) and as f_1 needs the pitch acceleration.
//
// Prior: a squared-exponential covariance (signal standard deviation sigma_f,
// length scale l) around an explicit polynomial mean of the given degree with
// a vague prior on its coefficients (Rasmussen and Williams, Section 2.7), and
// white measurement noise sigma_n. With these hyperparameters fixed and a
// uniform sample time, the posterior mean of the derivative at the newest
// sample is a fixed linear filter of the window: its weights are computed once
// (Eigen), and each update is a dot product over a ring buffer. The explicit
// mean makes a polynomial of that degree exact: a ramp's slope is not
// underestimated, as it is with a zero prior mean (docs/mnacc.md, pitfall 3).

#include <cstddef>
#include <vector>

namespace windpitch::control {

struct GpSettings {
  int window = 30;                // samples in the window
  double length_scale_s = 0.2;    // l
  double signal_std = 0.01;       // sigma_f, in the signal's unit
  double noise_std = 0.002;       // sigma_n, in the signal's unit
  int mean_degree = 1;            // 0: constant, 1: linear, 2: quadratic prior mean
};

// Weights w such that sum_i w_i y_i is the posterior mean of the order-th
// derivative (0: the smoothed value, 1 or 2) at the newest of `window` samples dt apart (oldest
// first). Throws std::invalid_argument on settings that make no sense.
std::vector<double> gp_derivative_weights(const GpSettings& settings, double dt_s, int order);

class GpDerivative {
 public:
  GpDerivative(const GpSettings& settings, double dt_s, int order);

  // Fills the whole window with one value (a signal at rest).
  void reset(double value);
  // Adds the newest sample and returns the estimate. No allocation.
  double update(double value);
  double estimate() const { return estimate_; }
  // Every sample in the window and the estimate are finite.
  bool finite() const;
  // Standard deviation of the estimate for white noise of sigma_n alone.
  double noise_gain() const;
  const std::vector<double>& weights() const { return weights_; }

 private:
  std::vector<double> weights_;  // oldest first
  std::vector<double> ring_;
  std::size_t newest_ = 0;
  double estimate_ = 0;
  double noise_std_;
  int order_;
};

}  // namespace windpitch::control
