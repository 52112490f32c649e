// The monitor's alarm journal without DDS: every transition is on disk before
// it is published, in order; a full ring drops and counts, never blocks; a
// journal is read back as what is still unresolved (a line cut short by a
// crash skipped and counted).

#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <string>
#include <vector>

#include "monitor/alarm_log.hpp"

namespace {

using namespace windpitch;
using services::AlarmJournal;

std::string fresh_file(const std::string& name) {
  const std::string path = (std::filesystem::path(::testing::TempDir()) / name).string();
  std::filesystem::remove(path);
  return path;
}

std::size_t lines_in(const std::string& path) {
  std::ifstream in(path);
  std::size_t n = 0;
  for (std::string line; std::getline(in, line);) ++n;
  return n;
}

msg::Alarm alarm(std::uint64_t id, msg::AlarmKind kind, msg::AlarmState state, std::uint32_t turbine = 1) {
  msg::Alarm a{};
  a.turbine_id = turbine;
  a.kind = kind;
  a.alarm_id = id;
  a.state = state;
  a.raised_sim_time_s = 1.5;
  a.changed_sim_time_s = 2.5;
  a.message.assign("a message, \"quoted\"");
  return a;
}

TEST(AlarmJournal, PutsEachTransitionOnDiskBeforePublishingItInOrder) {
  const std::string path = fresh_file("journal_order.jsonl");
  std::mutex mutex;
  std::vector<std::uint64_t> published;
  std::vector<std::size_t> lines_when_published;
  {
    AlarmJournal journal(path, [&](const msg::Alarm& a) {
      const std::lock_guard<std::mutex> lock(mutex);
      published.push_back(a.alarm_id);
      lines_when_published.push_back(lines_in(path));
    });
    for (std::uint64_t id = 1; id <= 200; ++id) {
      ASSERT_TRUE(journal.push(alarm(id, msg::AlarmKind::ALARM_POWER_BAND, msg::AlarmState::ALARM_ACTIVE_UNACKED)));
    }
    ASSERT_TRUE(journal.drain(std::chrono::seconds(20)));
    EXPECT_EQ(journal.written(), 200u);
    EXPECT_EQ(journal.dropped(), 0u);
    EXPECT_EQ(journal.write_failures(), 0u);
  }
  const std::lock_guard<std::mutex> lock(mutex);
  ASSERT_EQ(published.size(), 200u);
  for (std::size_t i = 0; i < published.size(); ++i) {
    EXPECT_EQ(published[i], i + 1);
    EXPECT_EQ(lines_when_published[i], i + 1) << "alarm " << published[i] << " published before it was on disk";
  }
}

TEST(AlarmJournal, AFullRingDropsAndCountsWithoutBlocking) {
  const std::string path = fresh_file("journal_full.jsonl");
  std::atomic<bool> release{false};
  std::size_t accepted = 0;
  const std::size_t pushed = 3000;
  {
    AlarmJournal journal(path, [&](const msg::Alarm&) {
      while (!release) std::this_thread::sleep_for(std::chrono::milliseconds(1));  // poll
    });
    for (std::uint64_t id = 1; id <= pushed; ++id) {
      accepted += journal.push(alarm(id, msg::AlarmKind::ALARM_POWER_BAND, msg::AlarmState::ALARM_ACTIVE_UNACKED));
    }
    EXPECT_LT(accepted, pushed);
    EXPECT_EQ(journal.dropped(), pushed - accepted);
    release = true;
    ASSERT_TRUE(journal.drain(std::chrono::seconds(20)));
    EXPECT_EQ(journal.written(), accepted);
  }
  EXPECT_EQ(lines_in(path), accepted);
}

TEST(AlarmJournal, IsReadBackAsWhatIsStillUnresolved) {
  const std::string path = fresh_file("journal_read.jsonl");
  {
    AlarmJournal journal(path, [](const msg::Alarm&) {});
    journal.push(alarm(3, msg::AlarmKind::ALARM_POWER_BAND, msg::AlarmState::ALARM_ACTIVE_UNACKED));
    journal.push(alarm(4, msg::AlarmKind::ALARM_PLANT_SAFE_MODE, msg::AlarmState::ALARM_ACTIVE_UNACKED));
    journal.push(alarm(3, msg::AlarmKind::ALARM_POWER_BAND, msg::AlarmState::ALARM_CLEARED));
    journal.push(alarm(4, msg::AlarmKind::ALARM_PLANT_SAFE_MODE, msg::AlarmState::ALARM_ACTIVE_ACKED));
    journal.push(alarm(9, msg::AlarmKind::ALARM_E1_CONSTRAINT, msg::AlarmState::ALARM_RETURNED_UNACKED, 2));
    ASSERT_TRUE(journal.drain(std::chrono::seconds(20)));
  }
  std::ofstream(path, std::ios::app) << "{\"alarm_id\": 12, \"kind\": \"ALARM_E2_CONS";  // a write cut short
  const services::JournalRecovery r = services::read_alarm_journal(path);
  EXPECT_EQ(r.lines, 6u);
  EXPECT_EQ(r.unreadable_lines, 1u);
  EXPECT_EQ(r.next_alarm_id, 10u);
  ASSERT_EQ(r.unresolved.size(), 2u);
  EXPECT_EQ(r.unresolved[0].alarm_id, 4u);
  EXPECT_EQ(r.unresolved[0].state, msg::AlarmState::ALARM_ACTIVE_ACKED);
  EXPECT_EQ(r.unresolved[0].raised_sim_time_s, 1.5);
  EXPECT_STREQ(r.unresolved[0].message.c_str(), "a message, \"quoted\"");
  EXPECT_EQ(r.unresolved[1].turbine_id, 2u);
  EXPECT_EQ(r.unresolved[1].state, msg::AlarmState::ALARM_RETURNED_UNACKED);
  EXPECT_EQ(r.judged_until_wall_ns.size(), 2u);
  EXPECT_GT(r.judged_until_wall_ns.at(1), 0);

  EXPECT_TRUE(services::read_alarm_journal(fresh_file("no_such_journal.jsonl")).unresolved.empty());
  EXPECT_EQ(services::read_alarm_journal("/dev/full").lines, 0u);  // endless zeros: not a journal
}

}  // namespace
