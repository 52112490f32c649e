// The join of truths with the controller's states, on a clock the test sets.

#include "windpitch/monitor/sample_join.hpp"

#include <gtest/gtest.h>

namespace {

using namespace windpitch::monitor;
using Clock = SampleJoin::Clock;
using std::chrono::milliseconds;

const Clock::time_point t0{};  // the test's own time origin

ControllerName name(const char* text) {
  ControllerName n{};
  for (std::size_t i = 0; text[i] != '\0' && i + 1 < n.size(); ++i) n[i] = text[i];
  return n;
}

// The truth of a sample; applied_last names whose command the plant applied
// for the sample before.
TruthOfSample truth(std::uint64_t sequence, const char* applied_last = "") {
  TruthOfSample t;
  t.sequence = sequence;
  t.plant.time_s = 0.01 * static_cast<double>(sequence);
  t.applied_last = name(applied_last);
  return t;
}

StateOfSample state(std::uint64_t sequence, const char* controller = "primary", std::int32_t strength = 100) {
  StateOfSample s;
  s.sequence = sequence;
  s.controller = name(controller);
  s.strength = strength;
  s.has_constraints = true;
  s.e1_upper_rad_s = 0.06 + 1e-3 * static_cast<double>(sequence);
  s.e1_lower_rad_s = -0.02;
  s.pitch_reference_rad = {0.1, 0.1, 0.1};
  return s;
}

TEST(SampleJoin, ATruthIsJudgedOnceTheNextOneNamesWhoseCommandWasAppliedAndItsStateCame) {
  SampleJoin j;
  j.add_state(state(7));
  ASSERT_TRUE(j.add_truth(truth(7, "primary"), t0));
  JoinedSample out;
  EXPECT_FALSE(j.take_ready(t0, out));  // who flew sample 7 is said by truth 8
  ASSERT_TRUE(j.add_truth(truth(8, "primary"), t0));
  ASSERT_TRUE(j.take_ready(t0, out));
  EXPECT_EQ(out.truth.sequence, 7u);
  EXPECT_TRUE(out.controller.state_of_this_sample);
  EXPECT_TRUE(out.controller.has_constraints);
  EXPECT_EQ(out.controller.e1_upper_rad_s, state(7).e1_upper_rad_s);
  EXPECT_EQ(j.waiting(), 1u);
}

// Hot standby: both controllers send a state of every sample. Each truth is
// judged on the state of the controller whose command was applied for it,
// whatever their strengths, across the change of controller.
TEST(SampleJoin, EachSampleIsJudgedOnTheStateOfTheControllerWhoseCommandWasApplied) {
  SampleJoin j;
  for (std::uint64_t k = 0; k < 6; ++k) {
    StateOfSample backup = state(k, "backup", 50);
    backup.e1_upper_rad_s = 0.5;  // tell the two apart
    j.add_state(backup);
    j.add_state(state(k, "primary", 100));
  }
  // The primary flew samples 0 to 2, the backup 3 and 4 (the primary
  // stopped), the primary 5 again.
  const char* applied_for[] = {"primary", "primary", "primary", "backup", "backup", "primary"};
  j.add_truth(truth(0), t0);
  for (std::uint64_t k = 1; k <= 6; ++k) j.add_truth(truth(k, applied_for[k - 1]), t0);
  JoinedSample out;
  for (std::uint64_t k = 0; k < 6; ++k) {
    ASSERT_TRUE(j.take_ready(t0, out)) << k;
    ASSERT_EQ(out.truth.sequence, k);
    const bool backup = k == 3 || k == 4;
    EXPECT_EQ(out.controller.e1_upper_rad_s, backup ? 0.5 : state(k).e1_upper_rad_s) << k;
  }
}

TEST(SampleJoin, TheAppliedControllersStateIsWaitedForEvenWhenAnotherHasCome) {
  SampleJoin j;
  j.state_writer_matched(t0 - milliseconds(5000));
  j.add_state(state(0, "primary", 100));
  j.add_truth(truth(0, "primary"), t0);
  j.add_truth(truth(1, "backup"), t0);  // the backup's command flew sample 0
  JoinedSample out;
  EXPECT_FALSE(j.take_ready(t0 + milliseconds(199), out));
  j.add_state(state(0, "backup", 50));
  ASSERT_TRUE(j.take_ready(t0 + milliseconds(199), out));
  EXPECT_TRUE(out.controller.state_of_this_sample);
}

// Lockstep: the plant waits for the controllers, so a state that is slow
// to come (a starved monitor, a repaired datagram) is waited for however
// long it takes; only a full queue or the run's end judges without it.
TEST(SampleJoin, AtThePlantsPaceNoWallClockWaitEnds) {
  SampleJoin j(Pacing::plant);
  j.state_writer_matched(t0);
  j.add_truth(truth(0), t0);
  j.add_truth(truth(1, "primary"), t0);
  JoinedSample out;
  EXPECT_FALSE(j.take_ready(t0 + std::chrono::hours(1), out));
  j.add_state(state(0));
  ASSERT_TRUE(j.take_ready(t0 + std::chrono::hours(1), out));
  EXPECT_TRUE(out.controller.state_of_this_sample);
  // The last truth of a run has no next one: at the end it is judged on the
  // state of the controller in command before it.
  j.add_state(state(1));
  EXPECT_FALSE(j.take_ready(t0 + std::chrono::hours(1), out));
  ASSERT_TRUE(j.take_oldest(out));
  EXPECT_TRUE(out.controller.state_of_this_sample);
}

TEST(SampleJoin, BeforeAnyControllerIsMatchedATruthWaitsTwoSecondsForItsState) {
  SampleJoin j;
  j.add_truth(truth(0), t0);
  JoinedSample out;
  EXPECT_FALSE(j.take_ready(t0 + milliseconds(1999), out));
  ASSERT_TRUE(j.take_ready(t0 + milliseconds(2000), out));
  EXPECT_FALSE(out.controller.state_of_this_sample);
  EXPECT_FALSE(out.controller.has_constraints);  // without its state only the limits are judged
}

TEST(SampleJoin, AfterTheFirstMatchTheHistoryHasASecondAndLaterTruthsWait200Ms) {
  SampleJoin j;
  j.add_truth(truth(0), t0);
  j.state_writer_matched(t0 + milliseconds(500));
  j.state_writer_matched(t0 + milliseconds(1500));  // only the first match counts
  JoinedSample out;
  EXPECT_FALSE(j.take_ready(t0 + milliseconds(1499), out));  // the history may still repair it
  ASSERT_TRUE(j.take_ready(t0 + milliseconds(1500), out));
  EXPECT_FALSE(out.controller.state_of_this_sample);

  j.add_truth(truth(1), t0 + milliseconds(3000));
  j.add_truth(truth(2, "primary"), t0 + milliseconds(3010));
  EXPECT_FALSE(j.take_ready(t0 + milliseconds(3199), out));
  j.add_state(state(1));  // late, but within the wait
  ASSERT_TRUE(j.take_ready(t0 + milliseconds(3199), out));
  EXPECT_TRUE(out.controller.state_of_this_sample);

  EXPECT_FALSE(j.take_ready(t0 + milliseconds(3209), out));
  ASSERT_TRUE(j.take_ready(t0 + milliseconds(3210), out));
  EXPECT_FALSE(out.controller.state_of_this_sample);
}

TEST(SampleJoin, TruthsLeaveInOrderAndAWaitingOneHoldsTheOnesBehindIt) {
  SampleJoin j;
  j.add_truth(truth(0), t0);
  j.add_truth(truth(1, "primary"), t0);
  j.add_truth(truth(2, "primary"), t0);
  j.add_state(state(1));
  JoinedSample out;
  EXPECT_FALSE(j.take_ready(t0, out));  // 1 has its state, but 0 comes first
  j.add_state(state(0));
  ASSERT_TRUE(j.take_ready(t0, out));
  EXPECT_EQ(out.truth.sequence, 0u);
  ASSERT_TRUE(j.take_ready(t0, out));
  EXPECT_EQ(out.truth.sequence, 1u);
}

TEST(SampleJoin, OnlyTheStateOfThatVerySampleCounts) {
  SampleJoin j;
  j.add_truth(truth(0), t0);  // slot 0 never filled: a zero state is not sample 0's
  JoinedSample out;
  EXPECT_FALSE(j.take_ready(t0, out));
  j.take_oldest(out);
  EXPECT_FALSE(out.controller.state_of_this_sample);
  j.add_state(state(SampleJoin::kCapacity + 3));  // the same slot as 3, another sample
  j.add_truth(truth(3), t0);
  j.take_oldest(out);
  EXPECT_FALSE(out.controller.state_of_this_sample);
}

TEST(SampleJoin, WhenFullItRefusesUntilTheOldestIsTaken) {
  SampleJoin j;
  for (std::uint64_t k = 0; k < SampleJoin::kCapacity; ++k) ASSERT_TRUE(j.add_truth(truth(k), t0));
  EXPECT_FALSE(j.add_truth(truth(SampleJoin::kCapacity), t0));
  JoinedSample out;
  ASSERT_TRUE(j.take_oldest(out));
  EXPECT_EQ(out.truth.sequence, 0u);
  EXPECT_TRUE(j.add_truth(truth(SampleJoin::kCapacity), t0));
  EXPECT_EQ(j.waiting(), SampleJoin::kCapacity);
}

TEST(SampleJoin, AControllerIsPresentOnceItCommandedOrSentThisSamplesState) {
  SampleJoin j;
  JoinedSample out;
  j.add_truth(truth(0), t0);
  j.take_oldest(out);
  EXPECT_FALSE(out.controller.present);
  j.add_state(state(1));
  j.add_truth(truth(1), t0);
  j.take_oldest(out);
  EXPECT_TRUE(out.controller.present);
  j.add_truth(truth(2), t0);
  j.take_oldest(out);
  EXPECT_FALSE(out.controller.present);  // a state alone says nothing of sample 2
  j.note_command({0.2, 0.3, 0.4});
  j.add_truth(truth(3), t0);
  j.take_oldest(out);
  EXPECT_TRUE(out.controller.present);
  EXPECT_EQ(out.controller.pitch_reference_rad[2], 0.4);  // the latest command's, without a state
}

}  // namespace
