// Each check of TurbineMonitor raises its alarm on a scripted breach and lets
// it return to normal once the signal is back; the PM statistics are those of
// the samples.

#include "windpitch/monitor/turbine_monitor.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

namespace {

using namespace windpitch;
using namespace windpitch::monitor;

constexpr double kRef = 162.0 / 95.0;

std::array<AlarmRule, kAlarmKindCount> immediate_rules() {
  std::array<AlarmRule, kAlarmKindCount> r{};
  for (AlarmRule& a : r) a = {Severity::major, 0.0, 0.0};
  return r;
}

PlantSample nominal(double t) {
  PlantSample p;
  p.time_s = t;
  p.rotor_speed_rad_s = kRef;
  p.generator_speed_rad_s = kRef * 95;
  p.electrical_power_w = 4.8e6;
  p.pitch_rad = {0.2, 0.2, 0.2};
  return p;
}

ControllerSample mnacc() {
  ControllerSample c;
  c.present = c.state_of_this_sample = c.has_constraints = true;
  c.e1_upper_rad_s = 0.02;
  c.e1_lower_rad_s = -0.02;
  c.e2_upper_rad_s2 = 0.05;
  c.e2_lower_rad_s2 = -0.05;
  c.pitch_reference_rad = {0.2, 0.2, 0.2};
  return c;
}

bool has(const AlarmEvents& e, AlarmKind k, AlarmState to) {
  for (int i = 0; i < e.count; ++i) {
    if (e.events[i].kind == k && e.events[i].transition.to == to) return true;
  }
  return false;
}

// Nominal, then `breach` applied to one sample, then nominal again: the alarm
// of `kind` is raised on the breach and returns on the next sample; no other
// alarm is raised.
void expect_raised_and_returned(AlarmKind kind, const std::function<void(PlantSample&, ControllerSample&)>& breach) {
  SCOPED_TRACE(to_string(kind));
  std::uint64_t ids = 1;
  TurbineMonitor m(MonitorLimits{}, immediate_rules(), &ids);
  PlantSample p = nominal(0);
  ControllerSample c = mnacc();
  EXPECT_EQ(m.check_sample(p, c).count, 0);
  p = nominal(0.01);
  breach(p, c);
  const AlarmEvents raised = m.check_sample(p, c);
  EXPECT_TRUE(has(raised, kind, AlarmState::active_unacked));
  EXPECT_TRUE(m.alarm(kind).active());
  const AlarmEvents back = m.check_sample(nominal(0.02), mnacc());
  EXPECT_TRUE(has(back, kind, AlarmState::returned_unacked));
  for (int k = 0; k < kAlarmKindCount; ++k) {
    if (static_cast<AlarmKind>(k) != kind && k != static_cast<int>(AlarmKind::power_band) &&
        k != static_cast<int>(AlarmKind::rotor_speed_limit) && k != static_cast<int>(AlarmKind::e1_constraint)) {
      EXPECT_FALSE(m.alarm(static_cast<AlarmKind>(k)).active()) << to_string(static_cast<AlarmKind>(k));
    }
  }
}

TEST(TurbineMonitor, EachSampleCheckRaisesAndReturnsItsAlarm) {
  expect_raised_and_returned(AlarmKind::e1_constraint, [](PlantSample& p, ControllerSample&) {
    p.rotor_speed_rad_s = kRef + 0.021;
  });
  expect_raised_and_returned(AlarmKind::e1_constraint, [](PlantSample& p, ControllerSample& c) {
    p.rotor_speed_rad_s = kRef - 0.005;
    c.e1_lower_rad_s = -0.004;  // a constraint that moves (eq. 40)
  });
  expect_raised_and_returned(AlarmKind::e2_constraint, [](PlantSample& p, ControllerSample& c) {
    p.rotor_acceleration_rad_s2 = 0.03;
    c.alpha1_rad_s2 = -0.03;  // e2 = omega_r' - alpha_1 = 0.06
  });
  expect_raised_and_returned(AlarmKind::rotor_speed_limit, [](PlantSample& p, ControllerSample& c) {
    p.rotor_speed_rad_s = 1.737;
    c.e1_upper_rad_s = 0.05;
  });
  expect_raised_and_returned(AlarmKind::rotor_acceleration_limit, [](PlantSample& p, ControllerSample& c) {
    p.rotor_acceleration_rad_s2 = -0.071;
    c.e2_lower_rad_s2 = -0.1;
  });
  expect_raised_and_returned(AlarmKind::power_band, [](PlantSample& p, ControllerSample&) {
    p.electrical_power_w = 4.8e6 * 0.97;  // the band is +-1.8 %
  });
  expect_raised_and_returned(AlarmKind::value_invalid, [](PlantSample& p, ControllerSample&) {
    p.pitch_rad[1] = std::nan("");
  });
  expect_raised_and_returned(AlarmKind::pitch_at_limit, [](PlantSample&, ControllerSample& c) {
    c.pitch_reference_rad = {-2 * 0.017453292519943295, 0.2, 0.2};
  });
  expect_raised_and_returned(AlarmKind::plant_safe_mode, [](PlantSample& p, ControllerSample&) {
    p.safe_mode = true;
  });
  expect_raised_and_returned(AlarmKind::controller_state_missing, [](PlantSample&, ControllerSample& c) {
    c.state_of_this_sample = false;
  });
}

// A sample without the controller's state of it is not a sample whose
// constraints held: it raises its own alarm and counts as unchecked, even
// with e1 far outside MNACC's last bounds (a dead controller is no pass).
TEST(TurbineMonitor, ASampleWithoutItsControllerStateIsUncheckedAndAlarmed) {
  std::uint64_t ids = 1;
  TurbineMonitor m(MonitorLimits{}, immediate_rules(), &ids);
  ControllerSample c = mnacc();
  for (int i = 0; i < 10; ++i) m.check_sample(nominal(i * 0.01), c);
  c.state_of_this_sample = false;
  PlantSample p = nominal(0.1);
  p.rotor_speed_rad_s = kRef + 0.025;
  const AlarmEvents e = m.check_sample(p, c);
  EXPECT_TRUE(has(e, AlarmKind::controller_state_missing, AlarmState::active_unacked));
  EXPECT_FALSE(m.alarm(AlarmKind::e1_constraint).active());
  const TurbineReport r = m.report();
  EXPECT_EQ(r.constraint_checked_samples, 10u);
  EXPECT_EQ(r.samples_without_controller_state, 1u);
  EXPECT_DOUBLE_EQ(r.last_sample_without_controller_state_s, 0.1);
}

TEST(TurbineMonitor, EachLinkCheckRaisesAndReturnsItsAlarm) {
  const std::array<std::pair<AlarmKind, std::function<void(LinkSample&)>>, 5> cases{{
      {AlarmKind::measurement_stale, [](LinkSample& l) { l.measurement_stale = true; }},
      {AlarmKind::command_stale, [](LinkSample& l) { l.command_stale = true; }},
      {AlarmKind::plant_lost, [](LinkSample& l) { l.plant_alive = false; }},
      {AlarmKind::controller_lost, [](LinkSample& l) { l.controller_alive = false; }},
      {AlarmKind::controller_changed, [](LinkSample& l) { l.controller_changed = true; }},
  }};
  for (const auto& [kind, breach] : cases) {
    SCOPED_TRACE(to_string(kind));
    std::uint64_t ids = 1;
    TurbineMonitor m(MonitorLimits{}, immediate_rules(), &ids);
    EXPECT_EQ(m.check_links({}, 0).count, 0);
    LinkSample l;
    breach(l);
    EXPECT_TRUE(has(m.check_links(l, 0.1), kind, AlarmState::active_unacked));
    EXPECT_TRUE(has(m.check_links({}, 0.2), kind, AlarmState::returned_unacked));
  }
}

TEST(TurbineMonitor, NoConstraintAlarmsForALawWithoutConstraintsAndIdsAreSharedAcrossTurbines) {
  std::uint64_t ids = 1;
  TurbineMonitor a(MonitorLimits{}, immediate_rules(), &ids), b(MonitorLimits{}, immediate_rules(), &ids);
  PlantSample p = nominal(0);
  p.rotor_speed_rad_s = kRef + 0.025;  // outside MNACC's e1 bound, inside the speed limit
  ControllerSample pi;
  pi.present = pi.state_of_this_sample = true;
  pi.pitch_reference_rad = {0.2, 0.2, 0.2};
  a.check_sample(p, pi);
  EXPECT_FALSE(a.alarm(AlarmKind::e1_constraint).active());
  p.rotor_speed_rad_s = 1.74;
  a.check_sample(p, pi);
  b.check_sample(p, pi);
  EXPECT_NE(a.alarm(AlarmKind::rotor_speed_limit).occurrence(), b.alarm(AlarmKind::rotor_speed_limit).occurrence());
}

TEST(TurbineMonitor, AcknowledgingTheOccurrenceMovesItOn) {
  std::uint64_t ids = 1;
  TurbineMonitor m(MonitorLimits{}, immediate_rules(), &ids);
  PlantSample p = nominal(0);
  p.safe_mode = true;
  m.check_sample(p, mnacc());
  const std::uint64_t id = m.alarm(AlarmKind::plant_safe_mode).occurrence();
  EXPECT_EQ(m.acknowledge(AlarmKind::plant_safe_mode, id + 7, 0.1).count, 0);
  EXPECT_TRUE(has(m.acknowledge(AlarmKind::plant_safe_mode, id, 0.1), AlarmKind::plant_safe_mode,
                  AlarmState::active_acked));
  EXPECT_TRUE(has(m.check_sample(nominal(0.2), mnacc()), AlarmKind::plant_safe_mode, AlarmState::normal));
}

TEST(TurbineMonitor, PmStatisticsAreThoseOfEquation48OverTheSamples) {
  MonitorLimits limits;
  limits.window_s = 0.05;  // five samples
  std::uint64_t ids = 1;
  TurbineMonitor m(limits, immediate_rules(), &ids);
  RunningStatistics whole;
  WindowStatistics window(5);
  for (int i = 0; i < 200; ++i) {
    PlantSample p = nominal(i * 0.01);
    p.electrical_power_w = 4.8e6 * (1 + 0.01 * std::sin(0.1 * i));
    m.check_sample(p, mnacc());
    const double pm = 100 * std::abs(p.electrical_power_w - 4.8e6) / 4.8e6;
    whole.add(pm);
    window.add(pm);
  }
  const TurbineReport r = m.report();
  EXPECT_EQ(r.whole_run.count, 200u);
  EXPECT_DOUBLE_EQ(r.whole_run.max, whole.summary().max);
  EXPECT_DOUBLE_EQ(r.whole_run.mean, whole.summary().mean);
  EXPECT_DOUBLE_EQ(r.window.std_dev, window.summary().std_dev);
  EXPECT_EQ(r.window.count, 5u);
  EXPECT_NEAR(r.pm_percent, 100 * std::abs(0.01 * std::sin(0.1 * 199)), 1e-9);
}

// The whole-run statistics leave out the start (the paper's x(0) gives
// PM(0) = 8.07 %); every sample is still judged and counted.
TEST(TurbineMonitor, PmStatisticsStartAtTheirConfiguredTime) {
  MonitorLimits limits;
  limits.pm_statistics_from_s = 1.0;
  std::uint64_t ids = 1;
  TurbineMonitor m(limits, immediate_rules(), &ids);
  RunningStatistics after_start;
  for (int i = 0; i < 200; ++i) {
    PlantSample p = nominal(i * 0.01);
    p.electrical_power_w = 4.8e6 * (i < 100 ? 1.08 : 1 + 0.001 * std::sin(0.1 * i));
    m.check_sample(p, mnacc());
    if (i >= 100) after_start.add(100 * std::abs(p.electrical_power_w - 4.8e6) / 4.8e6);
  }
  const TurbineReport r = m.report();
  EXPECT_EQ(r.samples, 200u);
  EXPECT_EQ(r.whole_run.count, 100u);
  EXPECT_DOUBLE_EQ(r.whole_run.max, after_start.summary().max);
  EXPECT_LT(r.whole_run.max, 1.0);  // not the start's 8 %
}

TEST(LinksFrom, StaleAndLostAreDecidedFromWritersAndArrivalTimes) {
  StreamObservation flowing;
  flowing.since_measurement_s = 0.01;
  flowing.since_command_s = 0.01;
  flowing.command_seen = true;
  flowing.plant_writers_alive = flowing.controller_writers_alive = 1;
  flowing.plant_ever_alive = flowing.controller_ever_alive = true;
  const LinkSample fine = links_from(flowing);
  EXPECT_FALSE(fine.measurement_stale || fine.command_stale);
  EXPECT_TRUE(fine.plant_alive && fine.controller_alive);

  StreamObservation o = flowing;
  o.since_measurement_s = 0.2;  // past the 0.1 s deadline, the plant alive
  EXPECT_TRUE(links_from(o).measurement_stale);
  o.since_command_s = 0.2;      // the plant silent too: not the controller's fault
  EXPECT_FALSE(links_from(o).command_stale);
  o = flowing;
  o.since_command_s = 0.2;
  EXPECT_TRUE(links_from(o).command_stale);
  o.command_seen = false;       // no controller has answered yet: nothing to be stale
  EXPECT_FALSE(links_from(o).command_stale);
  o = flowing;
  o.plant_writers_alive = o.controller_writers_alive = 0;
  EXPECT_FALSE(links_from(o).plant_alive);
  EXPECT_FALSE(links_from(o).controller_alive);
  EXPECT_FALSE(links_from(o).measurement_stale);  // a lost plant is lost, not stale
  o.plant_ever_alive = o.controller_ever_alive = false;  // never there: not lost
  EXPECT_TRUE(links_from(o).plant_alive && links_from(o).controller_alive);
  o = flowing;
  o.controller_changed = true;
  EXPECT_TRUE(links_from(o).controller_changed);
}

}  // namespace
