#include "progress.hpp"

#include <unistd.h>

#include <cstdio>

namespace windpitch::services {

Progress::Progress(std::string label, std::uint64_t total, std::string unit)
    : label_(std::move(label)), unit_(std::move(unit)), total_(total ? total : 1), terminal_(::isatty(STDERR_FILENO) != 0),
      started_(std::chrono::steady_clock::now()) {}

void Progress::update(std::uint64_t done) {
  const int percent = static_cast<int>(100 * done / total_);
  if (percent == last_percent_ || (!terminal_ && percent % 10 != 0)) return;
  last_percent_ = percent;
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
  const double left = done > 0 ? elapsed * static_cast<double>(total_ - done) / static_cast<double>(done) : 0;
  char count[64] = "";
  if (!unit_.empty()) {
    std::snprintf(count, sizeof count, " %llu/%llu %s", static_cast<unsigned long long>(done),
                  static_cast<unsigned long long>(total_), unit_.c_str());
  }
  if (terminal_) {
    const int filled = percent / 4;
    std::fprintf(stderr, "\r%s [%.*s%*s] %3d%%%s  %.0f s left ", label_.c_str(), filled,
                 "#########################", 25 - filled, "", percent, count, left);
  } else {
    std::fprintf(stderr, "%s: %d%%%s (%.0f s left)\n", label_.c_str(), percent, count, left);
  }
  std::fflush(stderr);
}

void Progress::finish() {
  if (terminal_) std::fprintf(stderr, "\n");
}

}  // namespace windpitch::services
