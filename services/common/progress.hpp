#pragma once
// A progress line on stderr for long work: a bar redrawn in place on a
// terminal, a line every 10 % otherwise (logs, CI).

#include <chrono>
#include <cstdint>
#include <string>

namespace windpitch::services {

class Progress {
 public:
  // With a unit ("runs"), the line also counts what is done: "12/600 runs".
  Progress(std::string label, std::uint64_t total, std::string unit = "");
  void update(std::uint64_t done);
  void finish();

 private:
  std::string label_, unit_;
  std::uint64_t total_;
  bool terminal_;
  int last_percent_ = -1;
  std::chrono::steady_clock::time_point started_;
};

}  // namespace windpitch::services
