// The plant service as an operator and a misbehaving controller see it:
// faults injected and cleared at run time through FaultCommand, commands that
// are not finite or out of range counted and never applied, and the safe mode
// when no controller answers.

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>

#include "../common/child_process.hpp"
#include "../common/test_domains.hpp"
#include "windpitch/bus/participant.hpp"

namespace {

using namespace windpitch;
using namespace std::chrono_literals;

class PlantService : public ::testing::Test {
 protected:
  const int kDomain = test::take_domain();
  void SetUp() override { start(false); }

  // In real time at 4x, or in lockstep (where no answer can come late: a busy
  // machine then only slows the test down).
  void start(bool lockstep) {
    participant_ = bus::Participant::create({bus::Vendor::cyclonedds, kDomain, "plant_service_test", {}});
    truths_ = std::make_unique<bus::Reader<msg::PlantTruth>>(participant_->create_reader<msg::PlantTruth>());
    std::vector<std::string> args{WINDPITCH_PATH, "plant", "--scenario", "scenarios/fault_free.yaml", "--duration",
                                  "60", "--domain", std::to_string(kDomain)};
    if (lockstep) {
      // A refused answer is no answer: the plant waits for another up to the
      // command timeout, short here.
      args.insert(args.end(), {"--lockstep", "--turbines", "1", "--command-timeout", "0.1"});
    } else {
      args.insert(args.end(), {"--speed", "4", "--turbines", "2"});
    }
    plant_ = std::make_unique<test::ChildProcess>(args);
  }

  // Waits (up to 10 s) for a PlantTruth of turbine 1 that satisfies `done`.
  bool wait_for(const std::function<bool(const msg::PlantTruth&)>& done) {
    const auto until = std::chrono::steady_clock::now() + 10s;
    msg::PlantTruth t{};
    while (std::chrono::steady_clock::now() < until) {
      if (!truths_->wait(100ms)) continue;
      while (truths_->take(t)) {
        last_ = t;
        if (t.turbine_id == 1 && done(t)) return true;
      }
    }
    return false;
  }

  std::unique_ptr<bus::Participant> participant_;
  std::unique_ptr<bus::Reader<msg::PlantTruth>> truths_;
  std::unique_ptr<test::ChildProcess> plant_;
  msg::PlantTruth last_{};
};

constexpr unsigned bit(msg::FaultKind k) { return 1u << static_cast<unsigned>(k); }

TEST_F(PlantService, InjectsAndClearsFaultsFromFaultCommand) {
  auto faults = participant_->create_writer<msg::FaultCommand>();
  ASSERT_TRUE(faults.wait_for_readers(1, 10s));
  msg::FaultCommand c{};
  c.turbine_id = 1;
  c.command_id = 1;
  c.kind = msg::FaultKind::FAULT_PITCH_BIAS;
  c.pitch_bias_rad = 0.1;
  c.blade_mask = 0b010;
  c.issued_by.assign("plant_service_test");
  ASSERT_TRUE(faults.write(c));
  ASSERT_TRUE(wait_for([](const msg::PlantTruth& t) { return (t.active_faults & bit(msg::FaultKind::FAULT_PITCH_BIAS)) != 0; }));
  EXPECT_DOUBLE_EQ(last_.pitch_bias_rad[1], 0.1);
  EXPECT_DOUBLE_EQ(last_.pitch_bias_rad[0], 0.0);
  c.command_id = 2;
  c.clear = true;
  ASSERT_TRUE(faults.write(c));
  EXPECT_TRUE(wait_for([](const msg::PlantTruth& t) { return t.active_faults == 0; }));
}

class PlantServiceInLockstep : public PlantService {
 protected:
  void SetUp() override { start(true); }
};

// Samples 0 to 39 answered once each (a measurement the plant writes again,
// unanswered at start-up, is not answered twice): the even ones with NaN, the
// odd ones with 10 rad. The truth of sample 40, published after the last of
// them was taken, counts exactly 20 rejected and 20 clamped, none applied as
// sent, none late.
// Of every three answers: one not finite and one far outside any pitch (1e300
// rad) are refused, never clamped to a limit; one outside the allowed range
// but a pitch (2 rad, 115 deg) is clamped.
TEST_F(PlantServiceInLockstep, NeverAppliesACommandThatIsNotFiniteOrNoPitchAndClampsOneOutOfRange) {
  constexpr std::uint64_t kAnswers = 42;
  constexpr double kMaxReferenceRad = 90 * 0.017453292519943295;  // the turbine file's pitch_reference.max_deg
  auto commands = participant_->create_writer<msg::PitchCommand>();
  auto measurements = participant_->create_reader<msg::Measurement>();
  ASSERT_TRUE(commands.wait_for_readers(1, 10s));
  msg::Measurement m{};
  msg::PitchCommand c{};
  std::uint64_t next = 0;  // the next sample to answer
  const auto until = std::chrono::steady_clock::now() + 10s;
  while (next < kAnswers && std::chrono::steady_clock::now() < until) {
    if (!measurements.wait(100ms)) continue;
    while (measurements.take(m)) {
      if (m.turbine_id != 1 || m.sample_sequence != next || next == kAnswers) continue;
      c.turbine_id = 1;
      c.measurement_sequence = m.sample_sequence;
      const double v = next % 3 == 0 ? 2.0 : next % 3 == 1 ? std::numeric_limits<double>::quiet_NaN() : 1e300;
      c.pitch_reference_rad = {v, v, v};
      commands.write(c);
      ++next;
    }
  }
  ASSERT_EQ(next, kAnswers);
  ASSERT_TRUE(wait_for([](const msg::PlantTruth& t) { return t.sample_sequence == kAnswers; }));
  EXPECT_EQ(last_.commands_rejected, 2 * kAnswers / 3);
  EXPECT_EQ(last_.commands_clamped, kAnswers / 3);
  EXPECT_EQ(last_.commands_applied, 0u);
  EXPECT_EQ(last_.commands_late, 0u);
  for (double r : last_.pitch_reference_applied_rad) EXPECT_DOUBLE_EQ(r, kMaxReferenceRad);  // sample 39's, clamped
  for (double p : last_.pitch_rad) {
    EXPECT_TRUE(std::isfinite(p));
    EXPECT_LE(p, kMaxReferenceRad + 1e-12);
  }
}

TEST_F(PlantService, HoldsThenFeathersWhenNoControllerAnswers) {
  ASSERT_TRUE(wait_for([](const msg::PlantTruth& t) { return t.mode == msg::PlantMode::PLANT_HOLDING; }));
  ASSERT_TRUE(wait_for([](const msg::PlantTruth& t) { return t.mode == msg::PlantMode::PLANT_SAFE_FEATHERING; }));
  const double pitch_then = last_.pitch_rad[0];
  ASSERT_TRUE(wait_for([&](const msg::PlantTruth& t) { return t.pitch_rad[0] > pitch_then + 0.05; }));
}

}  // namespace
