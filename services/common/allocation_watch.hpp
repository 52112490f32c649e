#pragma once
// Counts the heap allocations a service's per-sample loop makes after
// start-up, where the allocation test (tests/alloc) preloads its counting
// allocator; elsewhere the counter is absent and this costs a null check.
// Every allocation the loop's thread makes counts; the counter also says
// which of them the DDS vendor's library made (inside write and take), so
// that windpitch's own, which must be none, stand apart.

#include <cstdint>
#include <cstdio>

extern "C" unsigned long long windpitch_allocations_in_this_thread() __attribute__((weak));
extern "C" unsigned long long windpitch_vendor_allocations_in_this_thread() __attribute__((weak));

namespace windpitch::services {

class AllocationWatch {
 public:
  // From now on (after start-up), in the calling thread; `samples`: how many
  // the loop has handled so far.
  void start(std::uint64_t samples) {
    if (windpitch_allocations_in_this_thread != nullptr) {
      started_ = true;
      samples_at_start_ = samples;
      at_start_ = windpitch_allocations_in_this_thread();
      vendor_at_start_ = windpitch_vendor_allocations_in_this_thread();
    }
  }
  // "<who>: N allocation(s) in the per-sample loop after start-up by
  // windpitch, M by the DDS vendor in S samples", when counted.
  void report(const char* who, std::uint64_t samples) const {
    if (!started_) return;
    const unsigned long long vendor = windpitch_vendor_allocations_in_this_thread() - vendor_at_start_;
    const unsigned long long all = windpitch_allocations_in_this_thread() - at_start_;
    std::fprintf(stderr,
                 "%s: %llu allocation(s) in the per-sample loop after start-up by windpitch, %llu by the DDS vendor "
                 "in %llu samples\n",
                 who, all - vendor, vendor, static_cast<unsigned long long>(samples - samples_at_start_));
  }

 private:
  bool started_ = false;
  unsigned long long at_start_ = 0, vendor_at_start_ = 0;
  std::uint64_t samples_at_start_ = 0;
};

}  // namespace windpitch::services
