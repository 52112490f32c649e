#include "windpitch/plant/command_arbiter.hpp"

#include <gtest/gtest.h>

#include <cmath>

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

// The plant's rule before the takeover allowance: command changes at the
// owner's first miss, to whoever answers.
constexpr windpitch::plant::ArbiterRules kAtFirstMiss{1, 100, 0, 0, 1};

TEST(CommandArbiter, TheBackupStandsInAtOnceAndTakesCommandAfterThreeSilentSamples) {
  CommandArbiter a;  // takeover after 3 silent samples, failback after 100 answers
  for (int k = 0; k < 50; ++k) sample(a, true, true);
  // The primary died: the backup's answer is applied from the very next
  // sample, and command passes at the third.
  for (int k = 0; k < 2; ++k) {
    EXPECT_EQ(sample(a, false, true), kBackup) << k;
    EXPECT_EQ(a.owner(), kPrimary) << k;
  }
  EXPECT_EQ(a.stood_in(), 2u);
  EXPECT_EQ(sample(a, false, true), kBackup);
  EXPECT_EQ(a.owner(), kBackup);
  EXPECT_EQ(a.changes(), 1u);
  // The primary comes back: command returns only after 100 answers in a row.
  for (int k = 0; k < 99; ++k) ASSERT_EQ(sample(a, true, true), kBackup) << k;
  EXPECT_EQ(sample(a, true, true), kPrimary);
  EXPECT_EQ(a.changes(), 2u);
}

TEST(CommandArbiter, AtTheFirstMissWithAnAllowanceOfOne) {
  CommandArbiter a(kAtFirstMiss);
  for (int k = 0; k < 50; ++k) sample(a, true, true);
  EXPECT_EQ(sample(a, false, true), kBackup);
  EXPECT_EQ(a.owner(), kBackup);
  EXPECT_EQ(a.changes(), 1u);
  EXPECT_EQ(a.stood_in(), 0u);
}

// A primary whose answers sometimes miss their period (a round trip over
// 10 ms: the cross-vendor tail) and sometimes a whole sample, but never
// three in a row, keeps command: no hand-over for a slow answer.
TEST(CommandArbiter, ASlowButLivingOwnerKeepsCommand) {
  CommandArbiter a;
  sample(a, true, true);
  for (int k = 0; k < 1000; ++k) {
    a.begin_sample();
    a.offer(from(kBackup, 50));
    if (k % 7 == 3) a.offer_late(from(kPrimary, 100));  // late, applied
    else if (k % 11 != 5 && k % 11 != 6) a.offer(from(kPrimary, 100));  // else silent, twice in a row
    a.choose();  // at first the backup is no tracking stand-in yet: held
    ASSERT_EQ(a.owner(), kPrimary) << k;
  }
  EXPECT_EQ(a.changes(), 0u);
  EXPECT_GT(a.late_applied(), 100u);
  EXPECT_GT(a.stood_in(), 100u);
}

// An owner whose answers come three or more periods late (a long round trip,
// a burst of load) is alive: a tracking standby stands in for every sample,
// but command never changes while the owner's old answers keep coming.
TEST(CommandArbiter, AnOwnerWhoseAnswersAllComeVeryLateKeepsCommand) {
  CommandArbiter a;
  for (int k = 0; k < 20; ++k) sample(a, true, true);
  for (int k = 0; k < 100; ++k) {
    a.begin_sample();
    a.offer(from(kBackup, 50));
    a.heard(kPrimary);  // its answer to a sample three periods back
    ASSERT_EQ(a.choose()->writer, kBackup) << k;
    ASSERT_EQ(a.owner(), kPrimary) << k;
  }
  EXPECT_EQ(a.changes(), 0u);
  EXPECT_EQ(a.stood_in(), 100u);
  a.begin_sample();
  a.offer(from(kBackup, 50));
  a.heard(kBackup);  // only the owner's old answers count
  a.choose();
  for (int k = 0; k < 2; ++k) sample(a, false, true);
  EXPECT_EQ(a.owner(), kBackup);
}

TEST(CommandArbiter, AnInterruptedRunStartsAgain) {
  CommandArbiter a({1, 10, 0, 0, 1});
  sample(a, true, true);
  sample(a, false, true);  // backup in command
  for (int k = 0; k < 9; ++k) sample(a, true, true);
  EXPECT_EQ(sample(a, false, true), kBackup);  // one miss: the primary's run starts again
  for (int k = 0; k < 9; ++k) ASSERT_EQ(sample(a, true, true), kBackup);
  EXPECT_EQ(sample(a, true, true), kPrimary);
}

TEST(CommandArbiter, WithoutFailbackTheBackupKeepsCommand) {
  CommandArbiter a({1, 0, 0, 0, 1});
  sample(a, true, true);
  sample(a, false, true);
  for (int k = 0; k < 1000; ++k) ASSERT_EQ(sample(a, true, true), kBackup);
  EXPECT_EQ(sample(a, true, false), kPrimary);  // until it misses in turn
}

// A primary back from a pause restarts its law, whose command needs a while
// to be the one the turbine flies: with an agreement required, command goes
// back only after failback_after answers in a row within it of the owner's.
TEST(CommandArbiter, FailbackWaitsUntilTheReturningCommandAgreesWithTheOwners) {
  CommandArbiter a({3, 10, 0.01});
  auto answer = [&](double primary_rad) {
    a.begin_sample();
    a.offer({kBackup, 50, {0.2, 0.2, 0.2}});
    a.offer({kPrimary, 100, {primary_rad, primary_rad, primary_rad}});
    return a.choose()->writer;
  };
  a.begin_sample();
  a.offer({kBackup, 50, {0.2, 0.2, 0.2}});
  a.choose();  // the backup in command
  for (int k = 0; k < 50; ++k) ASSERT_EQ(answer(0.2 + 0.5 * std::exp(-0.05 * k)), kBackup) << k;  // converging
  for (int k = 0; k < 9; ++k) ASSERT_EQ(answer(0.205), kBackup) << k;  // within 0.01 rad: 9 of 10
  EXPECT_EQ(answer(0.25), kBackup);  // one answer apart: the run starts again
  for (int k = 0; k < 9; ++k) ASSERT_EQ(answer(0.195), kBackup) << k;
  EXPECT_EQ(answer(0.195), kPrimary);
  EXPECT_EQ(a.changes(), 1u);
}

// A primary back from a pause, its law still flying apart, is not the stand-in
// for a backup (in command) that misses a few samples: the plant holds, and
// gives it command only after 30 silent samples. A tracking one stands in at
// once.
TEST(CommandArbiter, AControllerNotTrackingTheOwnerStandsInOnlyAfterALongSilence) {
  CommandArbiter a({3, 100, 0.01, 10, 30});
  auto sample_of = [&](bool backup, double primary_rad) {
    a.begin_sample();
    if (backup) a.offer({kBackup, 50, {0.2, 0.2, 0.2}});
    a.offer({kPrimary, 100, {primary_rad, primary_rad, primary_rad}});
    const CommandOffer* c = a.choose();
    return c == nullptr ? 0 : c->writer;
  };
  a.begin_sample();
  a.offer({kBackup, 50, {0.2, 0.2, 0.2}});
  a.choose();  // the backup in command
  for (int k = 0; k < 20; ++k) ASSERT_EQ(sample_of(true, 0.3), kBackup);  // the primary apart by 0.1 rad
  for (int k = 0; k < 29; ++k) ASSERT_EQ(sample_of(false, 0.3), 0u) << k;  // held
  EXPECT_EQ(sample_of(false, 0.3), kPrimary);
  EXPECT_EQ(a.owner(), kPrimary);
  // Tracking (agreeing for 10 answers), it stands in at once.
  CommandArbiter b({3, 100, 0.01, 10, 30});
  b.begin_sample();
  b.offer({kBackup, 50, {0.2, 0.2, 0.2}});
  b.choose();
  for (int k = 0; k < 10; ++k) {
    b.begin_sample();
    b.offer({kBackup, 50, {0.2, 0.2, 0.2}});
    b.offer({kPrimary, 100, {0.205, 0.205, 0.205}});
    b.choose();
  }
  b.begin_sample();
  b.offer({kPrimary, 100, {0.205, 0.205, 0.205}});
  ASSERT_NE(b.choose(), nullptr);
  EXPECT_EQ(b.owner(), kBackup);
  EXPECT_EQ(b.stood_in(), 1u);
}

TEST(CommandArbiter, NobodyAnsweringAppliesNothing) {
  CommandArbiter a;
  EXPECT_EQ(sample(a, false, false), 0u);
  EXPECT_EQ(sample(a, false, true), kBackup);  // the first to answer is in command
  EXPECT_EQ(a.changes(), 0u);
}

TEST(CommandArbiter, TheOwnersLateAnswerGoesBeforeAnotherControllersTimelyOne) {
  CommandArbiter a;
  sample(a, true, false);  // the primary in command
  a.begin_sample();
  a.offer_late(from(kPrimary, 100));
  a.offer(from(kBackup, 50));
  const CommandOffer* c = a.choose();
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(c->writer, kPrimary);
  EXPECT_EQ(a.late_applied(), 1u);
  // Only the owner's late answer counts, and a new sample forgets it.
  a.begin_sample();
  a.offer_late(from(kBackup, 50));
  EXPECT_EQ(a.choose(), nullptr);
  a.begin_sample();
  a.offer_late(from(kPrimary, 100));
  a.begin_sample();
  EXPECT_EQ(a.choose(), nullptr);
  EXPECT_EQ(a.owner(), kPrimary);
  EXPECT_EQ(a.late_applied(), 1u);
}

}  // namespace
