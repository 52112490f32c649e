// The monitor service with a real plant (no controller: it holds, then
// feathers): alarms reach a reader of the other vendor; a late-joining
// `windpitch alarms` lists those still active; `windpitch alarms --ack`
// acknowledges one; `windpitch inject` refuses an order without its value
// and sends one with it; the journal survives a kill -9 of the monitor dealt
// the instant a transition arrives, with that one and every other transition
// published before it; on a normal exit every transition published is in the
// journal and none was dropped; a monitor restarted mid-run takes up every
// alarm its journal leaves unresolved.

#include <gtest/gtest.h>
#include <signal.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "../common/child_process.hpp"
#include "windpitch/bus/participant.hpp"
#include "common/test_domains.hpp"

namespace {

using namespace windpitch;
using namespace std::chrono_literals;

class MonitorService : public ::testing::Test {
 protected:
  virtual std::string journal_file() const { return ""; }  // "": one in the test's directory

  void start_monitor(const std::vector<std::string>& extra = {}) {
    std::vector<std::string> argv{WINDPITCH_PATH, "monitor",  "--dds",     "fastdds",
                                  "--domain",     std::to_string(kDomain), "--journal", journal_,
                                  "--report",     (dir_ / "report.json").string()};
    argv.insert(argv.end(), extra.begin(), extra.end());
    monitor_ = std::make_unique<test::ChildProcess>(argv);
  }

  void SetUp() override {
    kDomain = test::take_domain();
    dir_ = std::filesystem::path(::testing::TempDir()) / ("monitor_service_test_" + std::to_string(kDomain));
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
    journal_ = journal_file().empty() ? (dir_ / "alarms.jsonl").string() : journal_file();
    participant_ = bus::Participant::create({bus::Vendor::cyclonedds, kDomain, "monitor_service_test", {}});
    alarms_ = std::make_unique<bus::Reader<msg::Alarm>>(participant_->create_reader<msg::Alarm>());
    start_monitor();
    plant_ = std::make_unique<test::ChildProcess>(std::vector<std::string>{
        WINDPITCH_PATH, "plant", "--domain", std::to_string(kDomain), "--duration", "60"});
  }

  // Waits (up to 10 s) for an alarm of `kind` in `state`, or finds it among
  // those taken already; every sample taken is kept in seen_. `then`, if
  // given, runs the moment a new one arrives.
  bool wait_for(msg::AlarmKind kind, msg::AlarmState state, const std::function<void()>& then = {}) {
    for (const msg::Alarm& a : taken_) {
      if (!then && a.kind == kind && a.state == state) {
        last_ = a;
        return true;
      }
    }
    const auto until = std::chrono::steady_clock::now() + 10s;
    msg::Alarm a{};
    while (std::chrono::steady_clock::now() < until) {
      if (!alarms_->wait(100ms)) continue;
      while (alarms_->take(a)) {
        keep(a);
        if (a.kind == kind && a.state == state) {
          if (then) then();
          last_ = a;
          return true;
        }
      }
    }
    return false;
  }

  void keep(const msg::Alarm& a) {
    taken_.push_back(a);
    seen_.insert({a.alarm_id, std::string(msg::enum_name(a.state))});
  }

  // Takes what is still on its way, until `quiet` passes without a sample.
  void drain(std::chrono::milliseconds quiet) {
    msg::Alarm a{};
    while (alarms_->wait(quiet)) {
      while (alarms_->take(a)) keep(a);
    }
  }

  // (alarm id, state) of every line of the journal, each line whole JSON.
  std::vector<std::pair<std::uint64_t, std::string>> journaled() const {
    std::vector<std::pair<std::uint64_t, std::string>> lines;
    std::ifstream in(journal_);
    std::string line;
    while (std::getline(in, line)) {
      const nlohmann::json j = nlohmann::json::parse(line);
      lines.emplace_back(j.at("alarm_id").get<std::uint64_t>(), j.at("state").get<std::string>());
    }
    return lines;
  }

  void acknowledge(const msg::Alarm& alarm) {
    if (!acks_) acks_ = std::make_unique<bus::Writer<msg::AlarmAck>>(participant_->create_writer<msg::AlarmAck>());
    ASSERT_TRUE(acks_->wait_for_readers(1, 10s));
    msg::AlarmAck ack{};
    ack.turbine_id = alarm.turbine_id;
    ack.kind = alarm.kind;
    ack.alarm_id = alarm.alarm_id;
    ack.acknowledged_by.assign("monitor_service_test");
    ASSERT_TRUE(acks_->write(ack));
  }

  std::string run_tool(const std::vector<std::string>& args) {
    std::vector<std::string> argv{WINDPITCH_PATH};
    argv.insert(argv.end(), args.begin(), args.end());
    argv.insert(argv.end(), {"--domain", std::to_string(kDomain)});
    test::ChildProcess tool(argv);
    EXPECT_EQ(tool.wait(20s), 0) << args[0];
    return tool.drain_output();
  }

  int kDomain = 0;
  std::filesystem::path dir_;
  std::string journal_;
  std::unique_ptr<bus::Participant> participant_;
  std::unique_ptr<bus::Reader<msg::Alarm>> alarms_;
  std::unique_ptr<bus::Writer<msg::AlarmAck>> acks_;
  std::unique_ptr<test::ChildProcess> monitor_, plant_;
  std::set<std::pair<std::uint64_t, std::string>> seen_;  // (alarm id, state) of every sample taken
  std::vector<msg::Alarm> taken_;
  msg::Alarm last_{};
};

TEST_F(MonitorService, LateAlarmsListAckAndAJournalThatSurvivesKill9) {
  ASSERT_TRUE(wait_for(msg::AlarmKind::ALARM_PLANT_SAFE_MODE, msg::AlarmState::ALARM_ACTIVE_UNACKED));
  EXPECT_EQ(last_.turbine_id, 1u);
  EXPECT_EQ(last_.severity, msg::AlarmSeverity::SEVERITY_CRITICAL);
  const std::uint64_t id = last_.alarm_id;

  // A late joiner on the other vendor lists it.
  const std::string listed = run_tool({"alarms", "--once", "--dds", "cyclonedds", "--wait", "1.5"});
  EXPECT_NE(listed.find("ALARM_PLANT_SAFE_MODE"), std::string::npos) << listed;
  EXPECT_NE(listed.find("ALARM_ACTIVE_UNACKED"), std::string::npos) << listed;

  // Acknowledged from the command line, the alarm moves on.
  const std::string acked = run_tool({"alarms", "--ack", std::to_string(id), "--by", "test"});
  EXPECT_NE(acked.find("ALARM_ACTIVE_ACKED"), std::string::npos) << acked;
  ASSERT_TRUE(wait_for(msg::AlarmKind::ALARM_PLANT_SAFE_MODE, msg::AlarmState::ALARM_ACTIVE_ACKED));

  // The operator's fault order: refused without its value, sent with it.
  {
    test::ChildProcess refused({WINDPITCH_PATH, "inject", "pitch_bias", "--domain", std::to_string(kDomain)});
    EXPECT_EQ(refused.wait(10s), 2);
  }
  const std::string injected = run_tool({"inject", "pitch_bias", "--bias-deg", "5", "--blades", "1"});
  EXPECT_NE(injected.find("injected pitch_bias on turbine 1"), std::string::npos) << injected;

  // kill -9 the moment a transition arrives (the acknowledgement of the
  // alarm that ALARM_CONTROLLER_STATE_MISSING raised: no controller runs):
  // that transition and every other one published is in the journal, which
  // a monitor that published before it journaled would not have.
  ASSERT_TRUE(wait_for(msg::AlarmKind::ALARM_CONTROLLER_STATE_MISSING, msg::AlarmState::ALARM_ACTIVE_UNACKED));
  acknowledge(last_);
  ASSERT_TRUE(wait_for(msg::AlarmKind::ALARM_CONTROLLER_STATE_MISSING, msg::AlarmState::ALARM_ACTIVE_ACKED,
                       [&] { ASSERT_EQ(::kill(monitor_->pid(), SIGKILL), 0); }));
  EXPECT_EQ(monitor_->wait(5s), 128 + SIGKILL);
  drain(500ms);  // what was on its way when the monitor died
  const auto lines = journaled();
  const std::set<std::pair<std::uint64_t, std::string>> in_journal(lines.begin(), lines.end());
  for (const auto& s : seen_) {
    EXPECT_TRUE(in_journal.count(s)) << "alarm " << s.first << " " << s.second << " was published but not journaled";
  }
}

// A normal exit: the journal has one line for each transition the monitor
// published (its report's count), none was dropped from the journal's ring,
// and every one this reader took is there. (The reader keeps the last
// sample of each alarm, so it need not have taken them all.)
class MonitorServiceExit : public MonitorService {};

TEST_F(MonitorServiceExit, JournalsEveryTransitionItPublishedAndDropsNone) {
  ASSERT_TRUE(wait_for(msg::AlarmKind::ALARM_PLANT_SAFE_MODE, msg::AlarmState::ALARM_ACTIVE_UNACKED));
  run_tool({"alarms", "--ack", std::to_string(last_.alarm_id), "--by", "test"});
  ASSERT_TRUE(wait_for(msg::AlarmKind::ALARM_PLANT_SAFE_MODE, msg::AlarmState::ALARM_ACTIVE_ACKED));
  monitor_->terminate();
  ASSERT_EQ(monitor_->wait(10s), 0);
  drain(500ms);
  const nlohmann::json report = nlohmann::json::parse(std::ifstream((dir_ / "report.json").string()));
  EXPECT_EQ(report.at("alarm_transitions_dropped").get<std::uint64_t>(), 0u);
  const auto lines = journaled();
  EXPECT_EQ(report.at("alarm_transitions_journaled").get<std::size_t>(), lines.size());
  const std::set<std::pair<std::uint64_t, std::string>> in_journal(lines.begin(), lines.end());
  ASSERT_FALSE(seen_.empty());
  for (const auto& s : seen_) {
    EXPECT_TRUE(in_journal.count(s)) << "alarm " << s.first << " " << s.second << " was published but not journaled";
  }
}

// A monitor killed mid-run and started again with its journal: every alarm
// left unresolved is published again with its id and state (a reader that
// joins after the restart sees it), the breach still there raises no new
// occurrence, an acknowledgement of the old id is taken, and new alarms get
// ids above the old ones.
class MonitorServiceRestart : public MonitorService {};

TEST_F(MonitorServiceRestart, TakesUpEveryUnresolvedAlarmFromItsJournal) {
  // No controller: the plant feathers (plant_safe_mode) and every sample is
  // judged without a controller's state (controller_state_missing), both for
  // the whole run. One is acknowledged before the crash, one is not.
  ASSERT_TRUE(wait_for(msg::AlarmKind::ALARM_PLANT_SAFE_MODE, msg::AlarmState::ALARM_ACTIVE_UNACKED));
  const msg::Alarm safe_mode = last_;
  acknowledge(safe_mode);
  ASSERT_TRUE(wait_for(msg::AlarmKind::ALARM_PLANT_SAFE_MODE, msg::AlarmState::ALARM_ACTIVE_ACKED));
  ASSERT_TRUE(wait_for(msg::AlarmKind::ALARM_CONTROLLER_STATE_MISSING, msg::AlarmState::ALARM_ACTIVE_UNACKED));
  const msg::Alarm missing = last_;
  drain(300ms);
  std::uint64_t highest_id = 0;
  std::set<std::uint64_t> ids_before;
  for (const msg::Alarm& a : taken_) {
    highest_id = std::max(highest_id, a.alarm_id);
    ids_before.insert(a.alarm_id);
  }
  ASSERT_EQ(::kill(monitor_->pid(), SIGKILL), 0);
  EXPECT_EQ(monitor_->wait(5s), 128 + SIGKILL);

  // A reader that joins after the restart, as a restarted console would.
  alarms_ = std::make_unique<bus::Reader<msg::Alarm>>(participant_->create_reader<msg::Alarm>());
  taken_.clear();
  start_monitor();
  ASSERT_TRUE(wait_for(msg::AlarmKind::ALARM_PLANT_SAFE_MODE, msg::AlarmState::ALARM_ACTIVE_ACKED));
  EXPECT_EQ(last_.alarm_id, safe_mode.alarm_id);
  EXPECT_EQ(last_.raised_sim_time_s, safe_mode.raised_sim_time_s);
  ASSERT_TRUE(wait_for(msg::AlarmKind::ALARM_CONTROLLER_STATE_MISSING, msg::AlarmState::ALARM_ACTIVE_UNACKED));
  EXPECT_EQ(last_.alarm_id, missing.alarm_id);

  acknowledge(missing);  // the old id, to the new monitor
  ASSERT_TRUE(wait_for(msg::AlarmKind::ALARM_CONTROLLER_STATE_MISSING, msg::AlarmState::ALARM_ACTIVE_ACKED));
  EXPECT_EQ(last_.alarm_id, missing.alarm_id);
  drain(2s);  // both breaches go on: neither is raised again
  for (const msg::Alarm& a : taken_) {
    if (a.kind == msg::AlarmKind::ALARM_PLANT_SAFE_MODE) {
      EXPECT_EQ(a.alarm_id, safe_mode.alarm_id);
    }
    if (a.kind == msg::AlarmKind::ALARM_CONTROLLER_STATE_MISSING) {
      EXPECT_EQ(a.alarm_id, missing.alarm_id);
    }
    if (ids_before.count(a.alarm_id) == 0) {
      EXPECT_GT(a.alarm_id, highest_id) << msg::enum_name(a.kind) << " took an id the journal has";
    }
  }
}

// A journal that cannot be written (/dev/full: every write fails with
// ENOSPC): the monitor says so loudly, with its own critical alarm
// (journal_failed, turbine_id 0) and a failing exit, and still publishes
// every alarm so that the operator sees them.
class MonitorServiceDiskFull : public MonitorService {
 protected:
  std::string journal_file() const override { return "/dev/full"; }
};

TEST_F(MonitorServiceDiskFull, SaysSoWithAnAlarmAndAFailingExit) {
  ASSERT_TRUE(wait_for(msg::AlarmKind::ALARM_PLANT_SAFE_MODE, msg::AlarmState::ALARM_ACTIVE_UNACKED));
  ASSERT_TRUE(wait_for(msg::AlarmKind::ALARM_JOURNAL_FAILED, msg::AlarmState::ALARM_ACTIVE_UNACKED));
  EXPECT_EQ(last_.turbine_id, 0u);
  EXPECT_EQ(last_.severity, msg::AlarmSeverity::SEVERITY_CRITICAL);
  monitor_->terminate();
  EXPECT_EQ(monitor_->wait(10s), 1);
}

}  // namespace
