// The speed filters against their continuous transfer functions: a sine at
// the analogue frequency the bilinear transform maps to is passed with the
// magnitude the transfer function gives there (measured on the output, not
// read off the coefficients); a constant passes unchanged and a reset holds
// it; FilteredLaw hands the law the filtered speeds and nothing else.

#include "windpitch/control/filtered_law.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <memory>

#include "windpitch/units.hpp"

namespace {

using namespace windpitch;
using namespace windpitch::control;

constexpr double kDt = 0.01;

// The discrete frequency [rad/s] at which a bilinear filter has the
// continuous response at analogue frequency w: w = (2 / dt) tan(wd dt / 2).
double discrete_frequency(double w) { return 2 / kDt * std::atan(w * kDt / 2); }

// The amplitude of the filter's steady output to a unit sine at wd [rad/s].
template <class Filter>
double amplitude(Filter f, double wd) {
  f.reset(0);
  double largest = 0;
  for (int k = 0; k < 60000; ++k) {
    const double y = f.step(std::sin(wd * k * kDt));
    if (k >= 40000) largest = std::max(largest, std::abs(y));
  }
  return largest;
}

TEST(SpeedFilter, SecondOrderLowPassHasItsTransferFunctionsMagnitude) {
  const double w = 1.5708, zeta = 0.7;
  for (double at : {0.3, 1.0, 3.0}) {  // in units of the corner
    const std::complex<double> s(0, at * w);
    const double expected = std::abs(w * w / (s * s + 2 * zeta * w * s + w * w));
    EXPECT_NEAR(amplitude(second_order_low_pass(w, zeta, kDt), discrete_frequency(at * w)), expected, 2e-3)
        << at << " times the corner";
  }
}

TEST(SpeedFilter, FirstOrderLowPassIsDownThreeDecibelsAtItsCorner) {
  const double w = 2.0;
  EXPECT_NEAR(amplitude(first_order_low_pass(w, kDt), discrete_frequency(w)), 1 / std::sqrt(2.0), 2e-3);
}

TEST(SpeedFilter, NotchTakesItsFrequencyOutAndLeavesTheRest) {
  const double w = 28.5, num = 0.01, den = 0.25;
  EXPECT_NEAR(amplitude(notch(w, num, den, kDt), discrete_frequency(w)), num / den, 2e-3);
  EXPECT_NEAR(amplitude(notch(w, num, den, kDt), discrete_frequency(w / 10)), 1.0, 0.01);
}

TEST(SpeedFilter, PassesAConstantAndHoldsWhatItWasResetTo) {
  SpeedFilterSettings s;
  s.low_pass_corner_rad_s = 1.5708;
  s.low_pass_damping = 0.7;
  s.notch_frequency_rad_s = 28.5;
  s.notch_beta_num = 0.01;
  s.notch_beta_den = 0.25;
  SpeedFilter f(s, kDt);
  f.reset(164.87);
  for (int k = 0; k < 1000; ++k) ASSERT_NEAR(f.step(164.87), 164.87, 1e-9) << "sample " << k;
  f.reset(0);
  double y = 0;
  for (int k = 0; k < 3000; ++k) y = f.step(2.0);
  EXPECT_NEAR(y, 2.0, 1e-6);
}

TEST(SpeedFilter, RefusesWhatNoFilterCanBe) {
  EXPECT_THROW(second_order_low_pass(400, 0.7, kDt), std::invalid_argument);  // above Nyquist (314 rad/s)
  EXPECT_THROW(second_order_low_pass(1, 0, kDt), std::invalid_argument);
  EXPECT_THROW(notch(28.5, 0.3, 0.25, kDt), std::invalid_argument);
  EXPECT_THROW(first_order_low_pass(0, kDt), std::invalid_argument);
}

// A law that records the speeds it is given.
class Recorder final : public PitchLaw {
 public:
  double rotor = 0, generator = 0, torque = 0;
  void reset(const ControllerInput&) override {}
  ControllerOutput step(const ControllerInput& in, double) override {
    rotor = in.rotor_speed_rad_s;
    generator = in.generator_speed_rad_s;
    torque = in.generator_torque_nm;
    return {};
  }
  const char* name() const override { return "recorder"; }
  bool state_finite() const override { return true; }
};

TEST(FilteredLaw, HandsTheLawTheFilteredSpeedsOnly) {
  SpeedFilterSettings s;
  s.low_pass_corner_rad_s = 1.0;
  auto recorder = std::make_unique<Recorder>();
  Recorder* seen = recorder.get();
  FilteredLaw law(std::move(recorder), s, kDt);
  ControllerInput in;
  in.rotor_speed_rad_s = 1.7;
  in.generator_speed_rad_s = 162.0;
  in.generator_torque_nm = 32000;
  law.reset(in);
  in.rotor_speed_rad_s = 2.7;  // a step of 1 rad/s: the filter's first output moves by w dt / (2 + w dt)
  in.generator_speed_rad_s = 172.0;
  law.step(in, kDt);
  const double share = kDt / (2 + kDt);
  EXPECT_NEAR(seen->rotor, 1.7 + share * 1.0, 1e-12);
  EXPECT_NEAR(seen->generator, 162.0 + share * 10.0, 1e-9);
  EXPECT_EQ(seen->torque, 32000);
  EXPECT_STREQ(law.name(), "recorder");
}

}  // namespace
