#include "windpitch/plant/command_arbiter.hpp"

#include <gtest/gtest.h>

namespace {

using windpitch::plant::CommandArbiter;
using windpitch::plant::CommandOffer;

constexpr std::uint64_t kPrimary = 11, kBackup = 22, kWeak = 33;

CommandOffer from(std::uint64_t writer, std::int32_t strength) {
  const double r = static_cast<double>(writer) / 100.0;  // each controller's answer is its own
  return {writer, strength, {r, r, r}};
}

// One sample answered by `who` (of the three); returns who was applied (0: none).
std::uint64_t sample(CommandArbiter& a, bool primary, bool backup, bool weak = false) {
  a.begin_sample();
  if (backup) a.offer(from(kBackup, 50));  // the backup's answer first: it must not matter
  if (weak) a.offer(from(kWeak, 10));
  if (primary) a.offer(from(kPrimary, 100));
  const CommandOffer* c = a.choose();
  return c == nullptr ? 0 : c->writer;
}

TEST(CommandArbiter, TheBackupIsNeverAppliedWhileThePrimaryAnswers) {
  CommandArbiter a;
  for (int k = 0; k < 1000; ++k) ASSERT_EQ(sample(a, true, true, k % 3 == 0), kPrimary) << k;
  EXPECT_EQ(a.changes(), 0u);
}

TEST(CommandArbiter, TheBackupTakesOverAtTheFirstSampleThePrimaryMisses) {
  CommandArbiter a(100);
  for (int k = 0; k < 50; ++k) sample(a, true, true);
  EXPECT_EQ(sample(a, false, true), kBackup);  // the primary died: the very next sample
  EXPECT_EQ(a.owner(), kBackup);
  EXPECT_EQ(a.changes(), 1u);
  // The primary comes back: command returns only after 100 answers in a row.
  for (int k = 0; k < 99; ++k) ASSERT_EQ(sample(a, true, true), kBackup) << k;
  EXPECT_EQ(sample(a, true, true), kPrimary);
  EXPECT_EQ(a.changes(), 2u);
}

TEST(CommandArbiter, AnInterruptedRunStartsAgain) {
  CommandArbiter a(10);
  sample(a, true, true);
  sample(a, false, true);  // backup in command
  for (int k = 0; k < 9; ++k) sample(a, true, true);
  EXPECT_EQ(sample(a, false, true), kBackup);  // one miss: the primary's run starts again
  for (int k = 0; k < 9; ++k) ASSERT_EQ(sample(a, true, true), kBackup);
  EXPECT_EQ(sample(a, true, true), kPrimary);
}

TEST(CommandArbiter, WithoutFailbackTheBackupKeepsCommand) {
  CommandArbiter a(0);
  sample(a, true, true);
  sample(a, false, true);
  for (int k = 0; k < 1000; ++k) ASSERT_EQ(sample(a, true, true), kBackup);
  EXPECT_EQ(sample(a, true, false), kPrimary);  // until it misses in turn
}

TEST(CommandArbiter, NobodyAnsweringAppliesNothing) {
  CommandArbiter a;
  EXPECT_EQ(sample(a, false, false), 0u);
  EXPECT_EQ(sample(a, false, true), kBackup);  // the first to answer is in command
  EXPECT_EQ(a.changes(), 0u);
}

TEST(CommandArbiter, TheOwnersLateAnswerIsAppliedOnlyForWantOfATimelyOne) {
  CommandArbiter a;
  sample(a, true, false);  // the primary in command
  a.begin_sample();
  a.offer_late(from(kPrimary, 100));
  const CommandOffer* c = a.choose();
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(c->writer, kPrimary);
  EXPECT_EQ(a.late_applied(), 1u);
  // A timely answer, even the backup's, goes first (and takes command).
  a.begin_sample();
  a.offer_late(from(kPrimary, 100));
  a.offer(from(kBackup, 50));
  EXPECT_EQ(a.choose()->writer, kBackup);
  // Now only the backup's late answer counts; and a new sample forgets it.
  a.begin_sample();
  a.offer_late(from(kPrimary, 100));
  EXPECT_EQ(a.choose(), nullptr);
  a.begin_sample();
  a.offer_late(from(kBackup, 50));
  a.begin_sample();
  EXPECT_EQ(a.choose(), nullptr);
  EXPECT_EQ(a.owner(), kBackup);
  EXPECT_EQ(a.late_applied(), 1u);
}

}  // namespace
