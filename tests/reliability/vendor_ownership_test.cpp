// What the vendors' own EXCLUSIVE ownership does for hot standby: a primary
// writer (strength 100) and a backup (strength 50), each its own process,
// write a PitchCommand every 10 ms; an exclusive reader hears only the
// primary; then the primary is killed (SIGKILL) or stopped (SIGSTOP). The
// time from its last sample to the backup's first is printed: it is the
// deadline (100 ms) or the liveliness lease (1 s) at best, ten to a hundred
// control periods, which is why the plant arbitrates itself
// (plant/command_arbiter.hpp, docs/reliability.md). Asserted: the weaker
// writer is never heard while the primary writes, and the vendor does hand
// over within 3 s.

#include <gtest/gtest.h>

#include <csignal>
#include <cstdio>
#include <tuple>

#include "../common/child_process.hpp"
#include "ownership_qos.hpp"
#include "common/test_domains.hpp"

namespace {

using namespace windpitch;
using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

using Case = std::tuple<bus::Vendor, bus::Vendor, int>;  // primary's and backup's vendor (the reader: the primary's), signal
class VendorOwnership : public ::testing::TestWithParam<Case> {};

TEST_P(VendorOwnership, HandsOverOnlyAfterTheDeadlineOrLease) {
  const auto [primary_vendor, backup_vendor, sig] = GetParam();
  const int domain = test::take_domain();
  auto participant = bus::Participant::create({primary_vendor, domain, "ownership_reader", {}});
  const bus::TopicDescriptor& topic = msg::TopicTraits<msg::PitchCommand>::descriptor();
  bus::Reader<msg::PitchCommand> reader(participant->create_raw_reader(topic, test::exclusive_command_qos()));
  const std::string d = std::to_string(domain);
  test::ChildProcess primary({OWNERSHIP_WRITER_PATH, bus::to_string(primary_vendor), d, "100", "primary"});
  test::ChildProcess backup({OWNERSHIP_WRITER_PATH, bus::to_string(backup_vendor), d, "50", "backup"});
  ASSERT_TRUE(reader.wait_for_writers(2, 10s));
  msg::PitchCommand c{};
  Clock::time_point last_primary{}, first_backup{};
  int backup_while_primary = 0, primary_samples = 0;
  bool faulted = false;
  const auto start = Clock::now();
  while (Clock::now() - start < 8s) {
    reader.wait(10ms);
    while (reader.take(c)) {
      const bool from_primary = c.controller_name.view() == "primary";
      if (from_primary) {
        last_primary = Clock::now();
        ++primary_samples;
      }
      // Heard from the backup while the primary still writes (1 s to settle the first match).
      if (!from_primary && !faulted && Clock::now() - start > 1s) ++backup_while_primary;
      if (!from_primary && faulted && first_backup == Clock::time_point{}) first_backup = Clock::now();
    }
    if (!faulted && Clock::now() - start > 3s) {
      ::kill(primary.pid(), sig);
      faulted = true;
    }
    if (first_backup != Clock::time_point{}) break;
  }
  if (sig == SIGSTOP) ::kill(primary.pid(), SIGCONT);
  ASSERT_GT(primary_samples, 100);
  EXPECT_EQ(backup_while_primary, 0) << "the weaker writer was heard while the primary wrote";
  ASSERT_NE(first_backup, Clock::time_point{}) << "the vendor never handed over to the backup";
  const double takeover_ms = std::chrono::duration<double, std::milli>(first_backup - last_primary).count();
  std::printf("vendor ownership: primary %s, backup %s, %s: takeover %.0f ms (%.0f control periods at 100 Hz)\n",
              bus::to_string(primary_vendor), bus::to_string(backup_vendor), sig == SIGKILL ? "SIGKILL" : "SIGSTOP",
              takeover_ms, takeover_ms / 10);
  RecordProperty("takeover_ms", std::to_string(takeover_ms));
  EXPECT_LT(takeover_ms, 3000);
}

INSTANTIATE_TEST_SUITE_P(
    PerVendorPair, VendorOwnership,
    ::testing::Combine(::testing::ValuesIn(bus::all_vendors), ::testing::ValuesIn(bus::all_vendors),
                       ::testing::Values(SIGKILL, SIGSTOP)),
    [](const auto& p) {
      return std::string(bus::to_string(std::get<0>(p.param))) + "_to_" + bus::to_string(std::get<1>(p.param)) +
             (std::get<2>(p.param) == SIGKILL ? "_kill" : "_stop");
    });

}  // namespace
