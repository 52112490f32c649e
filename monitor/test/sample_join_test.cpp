// The join of truths with the controller's states, on a clock the test sets.

#include "windpitch/monitor/sample_join.hpp"

#include <gtest/gtest.h>

namespace {

using namespace windpitch::monitor;
using Clock = SampleJoin::Clock;
using std::chrono::milliseconds;

const Clock::time_point t0{};  // the test's own time origin

TruthOfSample truth(std::uint64_t sequence) {
  TruthOfSample t;
  t.sequence = sequence;
  t.plant.time_s = 0.01 * static_cast<double>(sequence);
  return t;
}

StateOfSample state(std::uint64_t sequence) {
  StateOfSample s;
  s.sequence = sequence;
  s.has_constraints = true;
  s.e1_upper_rad_s = 0.06 + 1e-3 * static_cast<double>(sequence);
  s.e1_lower_rad_s = -0.02;
  s.pitch_reference_rad = {0.1, 0.1, 0.1};
  return s;
}

TEST(SampleJoin, ATruthWhoseStateCameIsJudgedAtOnceWithIt) {
  SampleJoin j;
  j.add_state(state(7));
  ASSERT_TRUE(j.add_truth(truth(7), t0));
  JoinedSample out;
  ASSERT_TRUE(j.take_ready(t0, out));
  EXPECT_EQ(out.truth.sequence, 7u);
  EXPECT_TRUE(out.controller.state_of_this_sample);
  EXPECT_TRUE(out.controller.has_constraints);
  EXPECT_EQ(out.controller.e1_upper_rad_s, state(7).e1_upper_rad_s);
  EXPECT_EQ(j.waiting(), 0u);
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
  EXPECT_FALSE(j.take_ready(t0 + milliseconds(3199), out));
  j.add_state(state(1));  // late, but within the wait
  ASSERT_TRUE(j.take_ready(t0 + milliseconds(3199), out));
  EXPECT_TRUE(out.controller.state_of_this_sample);

  j.add_truth(truth(2), t0 + milliseconds(4000));
  EXPECT_FALSE(j.take_ready(t0 + milliseconds(4199), out));
  ASSERT_TRUE(j.take_ready(t0 + milliseconds(4200), out));
  EXPECT_FALSE(out.controller.state_of_this_sample);
}

TEST(SampleJoin, TruthsLeaveInOrderAndAWaitingOneHoldsTheOnesBehindIt) {
  SampleJoin j;
  j.add_truth(truth(0), t0);
  j.add_truth(truth(1), t0);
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
