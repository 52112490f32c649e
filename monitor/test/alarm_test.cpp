// The alarm life cycle: on-delay, deadband, acknowledgement.

#include "windpitch/monitor/alarm.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace {

using namespace windpitch::monitor;

struct Signal {
  explicit Signal(const AlarmRule& rule) : tracker(rule) {}
  AlarmTracker tracker;
  std::uint64_t next = 1;
  int raised = 0, returned = 0;
  AlarmTransition last;
  void sample(double margin, double t) {
    last = tracker.observe({margin, margin, 0.0}, t, next);
    if (last.changed() && last.to == AlarmState::active_unacked) ++raised;
    if (last.changed() && (last.to == AlarmState::returned_unacked || last.to == AlarmState::normal)) ++returned;
  }
};

TEST(Alarm, IsRaisedOnlyWhenTheBreachOutlastsItsOnDelay) {
  Signal r(AlarmRule{Severity::major, 0.05, 0.0});
  for (int i = 0; i < 4; ++i) r.sample(-1, i * 0.01);  // 40 ms of breach: shorter than 50 ms
  r.sample(1, 0.04);
  EXPECT_EQ(r.raised, 0);
  EXPECT_EQ(r.tracker.state(), AlarmState::normal);
  for (int i = 0; i <= 5; ++i) r.sample(-1, 1 + i * 0.01);  // 50 ms
  EXPECT_EQ(r.raised, 1);
  EXPECT_EQ(r.tracker.state(), AlarmState::active_unacked);
  EXPECT_DOUBLE_EQ(r.tracker.raised_time_s(), 1.05);
}

TEST(Alarm, TheDeadbandStopsANoisySignalAtItsLimitFromChattering) {
  std::mt19937 g(7);
  std::normal_distribution<double> noise(0.0, 0.01);
  Signal with(AlarmRule{Severity::major, 0.0, 0.05}), without(AlarmRule{Severity::major, 0.0, 0.0});
  for (int i = 0; i < 1000; ++i) {  // a signal hovering at its limit, then well inside
    const double margin = i < 800 ? noise(g) : 0.2 + noise(g);
    with.sample(margin, i * 0.01);
    without.sample(margin, i * 0.01);
  }
  EXPECT_GT(without.raised, 100);  // what the deadband prevents
  EXPECT_EQ(with.raised, 1);
  EXPECT_EQ(with.returned, 1);
  EXPECT_EQ(with.tracker.state(), AlarmState::returned_unacked);
}

TEST(Alarm, AcknowledgedThenReturnedIsCleared) {
  Signal r(AlarmRule{});
  r.sample(-1, 0);
  const std::uint64_t id = r.tracker.occurrence();
  EXPECT_FALSE(r.tracker.acknowledge(id + 1, 0.5).changed());  // another occurrence: ignored
  EXPECT_EQ(r.tracker.acknowledge(id, 1).to, AlarmState::active_acked);
  r.sample(1, 2);
  EXPECT_EQ(r.last.to, AlarmState::normal);
  r.sample(-1, 3);
  EXPECT_EQ(r.tracker.state(), AlarmState::active_unacked);
  EXPECT_EQ(r.tracker.occurrence(), id + 1);  // a new occurrence
}

TEST(Alarm, ReturnedThenAcknowledgedIsClearedAndABreachBeforeTheAckReactivatesIt) {
  Signal r(AlarmRule{});
  r.sample(-1, 0);
  const std::uint64_t id = r.tracker.occurrence();
  r.sample(1, 1);
  EXPECT_EQ(r.tracker.state(), AlarmState::returned_unacked);
  r.sample(-1, 2);
  EXPECT_EQ(r.tracker.state(), AlarmState::active_unacked);
  EXPECT_EQ(r.tracker.occurrence(), id);  // the same occurrence, still unacknowledged
  r.sample(1, 3);
  EXPECT_EQ(r.tracker.acknowledge(id, 4).to, AlarmState::normal);
}

// A monitor restarted mid-run takes up what its journal says: the same
// occurrence goes on (a breach still there raises nothing new, the operator's
// acknowledgement of the old id still counts) and returns as usual.
TEST(Alarm, ARestoredAlarmGoesOnAsTheSameOccurrence) {
  Signal acked(AlarmRule{Severity::major, 0.05, 0.0});
  acked.next = 10;
  acked.tracker.restore(AlarmState::active_acked, 7, 1.0, 2.0, 3.0, 4.0);
  EXPECT_TRUE(acked.tracker.active());
  for (int i = 0; i < 10; ++i) acked.sample(-1, 3 + i * 0.01);  // still breached
  EXPECT_EQ(acked.raised, 0);
  EXPECT_EQ(acked.tracker.occurrence(), 7u);
  EXPECT_EQ(acked.tracker.raised_time_s(), 1.0);
  acked.sample(1, 4);
  EXPECT_EQ(acked.last.to, AlarmState::normal);  // it was acknowledged: back inside clears it

  Signal unacked(AlarmRule{});
  unacked.tracker.restore(AlarmState::active_unacked, 7, 1.0, 1.0, 0.0, 0.0);
  unacked.sample(1, 2);
  EXPECT_EQ(unacked.last.to, AlarmState::returned_unacked);
  EXPECT_EQ(unacked.tracker.acknowledge(7, 3).to, AlarmState::normal);

  Signal cleared(AlarmRule{});
  cleared.tracker.restore(AlarmState::normal, 7, 1.0, 1.0, 0.0, 0.0);
  EXPECT_EQ(cleared.tracker.state(), AlarmState::normal);
  EXPECT_EQ(cleared.tracker.occurrence(), 0u);
}

TEST(Alarm, ANotANumberIsABreach) {
  Signal r(AlarmRule{});
  r.sample(std::nan(""), 0);
  EXPECT_TRUE(r.tracker.active());
}

// Power reads in MW, as on the console's charts; the other checks in their SI unit.
TEST(AlarmMessage, GivesEachValueInItsUnit) {
  char text[128];
  format_alarm_message(AlarmKind::power_band, 4.8842e6, 4.8837e6, text, sizeof text);
  EXPECT_STREQ(text, "generated power 4.8842 MW outside its band, limit 4.8837 MW");
  format_alarm_message(AlarmKind::rotor_speed_limit, 1.7352, 1.736, text, sizeof text);
  EXPECT_STREQ(text, "rotor speed 1.7352 rad/s above its limit 1.7360 rad/s");
}

}  // namespace
