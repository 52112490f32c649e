// OffsetReturnDetector on the nominal actuator itself, with the measured
// pitch's noise of Set 3 (2 deg per sensor, the collective of three): a
// return of a 10 deg offset to 0 is found, soon, at the right place; an
// offset that stays is not taken for one, whatever the reference does.

#include "windpitch/control/offset_return_detector.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "windpitch/random.hpp"
#include "windpitch/units.hpp"

namespace {

using namespace windpitch;
using namespace windpitch::control;

constexpr double kDt = 0.01;
const double kNoise = deg_to_rad(2.0) / std::sqrt(3.0);

MnaccPlantConstants actuator() {
  MnaccPlantConstants c;
  c.actuator_natural_frequency_rad_s = 11.11;
  c.actuator_damping_ratio = 0.6;
  c.max_pitch_rate_rad_s = deg_to_rad(8);
  return c;
}

OffsetReturnSettings settings() {
  OffsetReturnSettings s;
  s.enabled = true;
  s.threshold = 20;
  s.window_samples = 40;
  s.pitch_noise_rad = kNoise;
  s.min_offset_rad = deg_to_rad(3);
  s.offset_smoothing_s = 1.0;
  return s;
}

// The blade under a true input offset, measured with noise; the detector
// given the true offset as the observer's estimate until it decides, and
// each prediction exactly (the observer's own errors are not tested here).
struct Outcome {
  double decided_at_s = -1;
  double decided_pitch_error_rad = 0;  // the decided state's pitch against the blade's
  int decisions = 0;
};

template <class Reference, class Offset>
Outcome run(double duration_s, Reference reference_at, Offset true_offset_at, double estimate_rad, std::uint64_t seed) {
  const MnaccPlantConstants c = actuator();
  OffsetReturnDetector detector(c, settings());
  GaussianSource noise(seed);
  ActuatorState blade{reference_at(0.0) + true_offset_at(0.0), 0};
  ActuatorState predicted = blade;
  Outcome r;
  for (int k = 0; k * kDt < duration_s; ++k) {
    const double t = k * kDt, u = reference_at(t);
    const double measured = blade.pitch_rad + kNoise * noise.next();
    const auto decided = detector.step(measured, predicted, estimate_rad, u, kDt);
    advance_actuator(c, u + true_offset_at(t), c.min_pitch_rad, c.max_pitch_rad, 0, 0, kDt, blade);
    advance_actuator(c, u + estimate_rad, c.min_pitch_rad, c.max_pitch_rad, 0, 0, kDt, predicted);
    if (decided) {
      if (r.decisions++ == 0) {
        r.decided_at_s = t;
        r.decided_pitch_error_rad = decided->pitch_rad - blade.pitch_rad;
      }
      predicted = *decided;
      estimate_rad = 0;
    }
  }
  return r;
}

const double kBias = deg_to_rad(10);
double still(double) { return deg_to_rad(15); }

TEST(OffsetReturnDetector, FindsABiasThatEndsWithinHalfASecond) {
  // Expected log-likelihood ratio n samples after the return, the blade
  // leaving at 0.08 deg a sample: sum (0.08 j)^2 / (2 sigma^2) ~ 0.0008 n^3,
  // 20 at 0.29 s and 100 at 0.5 s. Every seed must decide by then, once,
  // and where the blade is.
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const Outcome r = run(
        12.0, still, [](double t) { return t < 10.0 ? kBias : 0.0; }, kBias, seed);
    ASSERT_EQ(r.decisions, 1) << "seed " << seed;
    EXPECT_GE(r.decided_at_s, 10.0) << "seed " << seed;
    EXPECT_LE(r.decided_at_s, 10.5) << "seed " << seed;
    EXPECT_LT(std::abs(r.decided_pitch_error_rad), deg_to_rad(1.0)) << "seed " << seed;
  }
}

TEST(OffsetReturnDetector, TakesNoKeptOffsetForAReturnWhileTheReferenceMoves) {
  // 10 deg kept for 200 s under a reference that sweeps 10 deg at up to 6
  // deg/s: the false-alarm probability per onset at threshold 20 is below
  // 1e-9 with white noise, so any decision here is the detector's error.
  const auto sweeping = [](double t) { return deg_to_rad(15 + 5 * std::sin(1.2 * t) + 2 * std::sin(0.31 * t)); };
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const Outcome r = run(200.0, sweeping, [](double) { return kBias; }, kBias, seed);
    EXPECT_EQ(r.decisions, 0) << "seed " << seed << ", first at " << r.decided_at_s << " s";
  }
}

TEST(OffsetReturnDetector, TestsNothingBelowItsSmallestOffset) {
  const double small = deg_to_rad(2.5);
  const Outcome r = run(
      12.0, still, [small](double t) { return t < 10.0 ? small : 0.0; }, small, 1);
  EXPECT_EQ(r.decisions, 0);
}

TEST(OffsetReturnDetector, UndoTakesTheLastSampleBack) {
  const MnaccPlantConstants c = actuator();
  OffsetReturnDetector once(c, settings()), twice(c, settings());
  const ActuatorState at{deg_to_rad(15), 0};
  for (int k = 0; k < 30; ++k) {
    const double m = deg_to_rad(15 - 0.08 * k);
    once.step(m, at, kBias, deg_to_rad(5), kDt);
    twice.step(m, at, kBias, deg_to_rad(50), kDt);  // a reference the actuator did not follow...
    twice.undo();
    twice.step(m, at, kBias, deg_to_rad(5), kDt);  // ...run again on the one it did
    ASSERT_EQ(once.largest_log_likelihood_ratio(), twice.largest_log_likelihood_ratio()) << "sample " << k;
  }
}

TEST(OffsetReturnDetector, RefusesAWindowItCannotHold) {
  OffsetReturnSettings s = settings();
  s.window_samples = kMaxOffsetReturnWindow + 1;
  EXPECT_THROW(OffsetReturnDetector(actuator(), s), std::invalid_argument);
  s = settings();
  s.pitch_noise_rad = 0;
  EXPECT_THROW(OffsetReturnDetector(actuator(), s), std::invalid_argument);
  s = settings();
  s.threshold = 0;
  EXPECT_THROW(OffsetReturnDetector(actuator(), s), std::invalid_argument);
}

}  // namespace
