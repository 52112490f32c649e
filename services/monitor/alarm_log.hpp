#pragma once
// The monitor's alarm journal. Every alarm transition is appended as a JSON
// line to a file, flushed and synced to disk, and only then published on the
// Alarm topic: whatever an operator has seen is on disk, and survives a
// kill -9 of the monitor. The work happens on a thread of its own; the
// monitor's loop only hands transitions over through a fixed ring, which
// neither blocks nor allocates.

#include <array>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include "windpitch/msg/windpitch.hpp"

namespace windpitch::services {

class AlarmJournal {
 public:
  // Every transition goes to `publish` (the Alarm writer) once it is on disk,
  // from the journal's thread.
  using Publish = std::function<void(const msg::Alarm&)>;
  // Opens `path` for appending (created if missing); throws std::runtime_error
  // with the reason if it cannot.
  AlarmJournal(const std::string& path, Publish publish);
  ~AlarmJournal();  // writes and publishes what is queued, then stops
  AlarmJournal(const AlarmJournal&) = delete;
  AlarmJournal& operator=(const AlarmJournal&) = delete;

  // Queues one transition. False (and counted) if the ring is full.
  bool push(const msg::Alarm& alarm);
  // Waits until every queued transition is written and published (at most
  // `timeout`); false if some are still queued.
  bool drain(std::chrono::milliseconds timeout);
  std::uint64_t dropped() const { return dropped_; }
  std::uint64_t written() const { return written_; }
  // Transitions that could not be put on disk (published all the same).
  std::uint64_t write_failures() const { return write_failures_; }

 private:
  void run();
  void write_one(const msg::Alarm& alarm);

  static constexpr std::size_t kCapacity = 1024;
  std::array<msg::Alarm, kCapacity> ring_{};
  std::atomic<std::size_t> head_{0}, tail_{0};  // single producer (push), single consumer (run)
  std::atomic<bool> stopping_{false};
  std::atomic<std::uint64_t> dropped_{0}, written_{0}, write_failures_{0};
  Publish publish_;
  std::string path_;
  int fd_ = -1;
  std::thread thread_;
};

// What a monitor's journal says is still to be dealt with: the last
// transition of each (turbine, kind) alarm that is not cleared, for a
// monitor restarted mid-run to take up. Lines that are not whole (a crash in
// the middle of a write) are skipped and counted. A missing file, or a path
// that is no regular file (/dev/full), is an empty journal; a file that
// cannot be read throws std::runtime_error.
struct JournalRecovery {
  std::vector<msg::Alarm> unresolved;
  std::uint64_t next_alarm_id = 1;  // above every id in the journal
  // Per turbine, the wall time its last transition was journaled
  // (CLOCK_REALTIME [ns]): every sample written before had been judged.
  std::map<std::uint32_t, std::int64_t> judged_until_wall_ns;
  std::size_t lines = 0, unreadable_lines = 0;
};
JournalRecovery read_alarm_journal(const std::string& path);

}  // namespace windpitch::services
