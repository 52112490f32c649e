// WriterOptions::history_depth: a writer keeps fewer samples per instance
// than its topic's history, and a late-joining reader of the transient-local
// topic gets exactly those, the newest; without it, the topic's history.
// Both vendors: the writer in this process, the reader `windpitch echo` in
// its own (on a domain of the test pool). The reader takes as many samples
// as expected, however long discovery takes (up to 30 s): the history
// arrives oldest first, so one sample kept too many shows as a wrong first
// one, one too few as a timeout. (It read for 3 s before, and failed once
// in CI.)

#include <gtest/gtest.h>

#include <chrono>
#include <vector>

#include <nlohmann/json.hpp>

#include "../common/child_process.hpp"
#include "common/test_domains.hpp"
#include "windpitch/bus/participant.hpp"

namespace {

using namespace windpitch;
using namespace std::chrono_literals;

// The sample_sequence of the first `count` PlantTruths a reader made after
// 10 writes gets.
std::vector<std::uint64_t> late_reader_gets(bus::Vendor vendor, int domain, std::int32_t history_depth,
                                            std::size_t count) {
  auto writing = bus::Participant::create({vendor, domain, "history-writer", {}});
  bus::WriterOptions options;
  options.history_depth = history_depth;
  auto writer = writing->create_writer<msg::PlantTruth>(options);
  msg::PlantTruth truth{};
  truth.turbine_id = 1;
  for (std::uint64_t k = 0; k < 10; ++k) {
    truth.sample_sequence = k;
    writer.write(truth);
  }
  writer.flush();
  test::ChildProcess echo({WINDPITCH_PATH, "echo", "PlantTruth", "--dds", bus::to_string(vendor), "--domain",
                           std::to_string(domain), "--count", std::to_string(count), "--timeout", "30"});
  std::vector<std::uint64_t> got;
  while (auto line = echo.read_line(35s)) {
    got.push_back(nlohmann::json::parse(*line).at("sample_sequence").get<std::uint64_t>());
  }
  EXPECT_EQ(echo.wait(5s), std::optional<int>(0)) << "echo: not " << count << " samples within 30 s";
  return got;
}

class WriterHistory : public ::testing::TestWithParam<bus::Vendor> {};

TEST_P(WriterHistory, KeepsTheNewestOfItsOwnDepthForALateReader) {
  const bool fastdds = GetParam() == bus::Vendor::fastdds;
  const int domain = test::take_domain();
  std::vector<std::uint64_t> all(10);
  for (std::uint64_t k = 0; k < 10; ++k) all[k] = k;
  if (fastdds) {
    EXPECT_EQ(late_reader_gets(GetParam(), domain, 3, 3), (std::vector<std::uint64_t>{7, 8, 9}));
    EXPECT_EQ(late_reader_gets(GetParam(), domain, 0, 10), all);  // the topic's 1000
  } else {
    // Cyclone keeps for late joiners what the durability service's history
    // says (keep-last 1, unset by windpitch), whatever the writer's history:
    // the newest sample of each turbine, with either depth.
    EXPECT_EQ(late_reader_gets(GetParam(), domain, 3, 1), std::vector<std::uint64_t>{9});
    EXPECT_EQ(late_reader_gets(GetParam(), domain, 0, 1), std::vector<std::uint64_t>{9});
  }
}

INSTANTIATE_TEST_SUITE_P(BothVendors, WriterHistory, ::testing::Values(bus::Vendor::fastdds, bus::Vendor::cyclonedds),
                         [](const auto& test) { return std::string(bus::to_string(test.param)); });

}  // namespace
