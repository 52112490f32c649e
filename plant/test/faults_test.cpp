#include "windpitch/plant/faults.hpp"

#include <gtest/gtest.h>

namespace {

using namespace windpitch::plant;

TEST(FaultSchedule, EachFaultActsBetweenItsStartAndEnd) {
  FaultSchedule s({{FaultKind::pitch_bias, 200, 300, 0, 0.17, 0}, {FaultKind::pitch_effectiveness, 400, 500, 0, 0.7, 0}});
  EXPECT_EQ(s.at(199.99, 0.97).actuator[0].bias_rad, 0.0);
  EXPECT_EQ(s.at(200.0, 0.97).actuator[2].bias_rad, 0.17);
  EXPECT_EQ(s.at(300.0, 0.97).actuator[1].bias_rad, 0.17);
  EXPECT_EQ(s.at(300.01, 0.97).actuator[1].bias_rad, 0.0);
  EXPECT_EQ(s.at(450, 0.97).actuator[0].effectiveness, 0.7);
  EXPECT_EQ(s.at(450, 0.97).active_mask, 1u << static_cast<unsigned>(FaultKind::pitch_effectiveness));
}

TEST(FaultSchedule, OverlappingFaultsOfOtherKindsAllAct) {
  // The paper's Table 3, first period: 15 deg bias with pump wear.
  FaultSchedule s({{FaultKind::pitch_bias, 100, 400, 0, 0.26, 0}, {FaultKind::pitch_dynamics, 100, 400, 0, 0.63, 0.30},
                   {FaultKind::blade_aero_profile, 0, 1e9, 0, 0.9, 0}});
  const FaultState f = s.at(250, 0.97);
  EXPECT_EQ(f.actuator[1].bias_rad, 0.26);
  EXPECT_EQ(f.actuator[1].alpha_f1, 0.63);
  EXPECT_EQ(f.actuator[1].alpha_f2, 0.30);
  EXPECT_EQ(f.aero_torque_scale, 0.9);
  EXPECT_EQ(f.drivetrain_efficiency, 0.97);
}

TEST(FaultSchedule, TheLaterOfTwoFaultsOfOneKindWinsAndBladesAreSeparate) {
  FaultSchedule s;
  s.add({FaultKind::pitch_bias, 10, 100, 0b001, 0.1, 0});
  s.add({FaultKind::pitch_bias, 20, 30, 0b011, 0.2, 0});
  const FaultState f = s.at(25, 0.97);
  EXPECT_EQ(f.actuator[0].bias_rad, 0.2);
  EXPECT_EQ(f.actuator[1].bias_rad, 0.2);
  EXPECT_EQ(f.actuator[2].bias_rad, 0.0);
  EXPECT_EQ(s.at(50, 0.97).actuator[0].bias_rad, 0.1);
}

TEST(FaultSchedule, ClearEndsWhatIsActiveNow) {
  FaultSchedule s;
  s.add({FaultKind::drivetrain_efficiency, 0, 1e9, 0, 0.92, 0});
  s.clear(FaultKind::drivetrain_efficiency, 0, 50);
  EXPECT_EQ(s.at(49, 0.97).drivetrain_efficiency, 0.92);
  EXPECT_EQ(s.at(51, 0.97).drivetrain_efficiency, 0.97);
}

TEST(FaultSchedule, RefusesFaultsThatMakeNoSense) {
  FaultSchedule s;
  EXPECT_THROW(s.add({FaultKind::pitch_effectiveness, 0, 10, 0, 0.0, 0}), std::invalid_argument);
  EXPECT_THROW(s.add({FaultKind::pitch_effectiveness, 0, 10, 0, 1.5, 0}), std::invalid_argument);
  EXPECT_THROW(s.add({FaultKind::pitch_dynamics, 0, 10, 0, 0.5, 2.0}), std::invalid_argument);
  EXPECT_THROW(s.add({FaultKind::pitch_bias, 10, 5, 0, 0.1, 0}), std::invalid_argument);
  EXPECT_THROW(s.add({FaultKind::pitch_bias, 0, 5, 8, 0.1, 0}), std::invalid_argument);
  EXPECT_TRUE(s.faults().empty());
}

}  // namespace
