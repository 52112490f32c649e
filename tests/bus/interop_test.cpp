// Every topic between every pair of vendors: a writer process and a reader
// process, every field set to a distinct non-default value, received exactly.
// And late joiners: a reader that starts after the only write still receives
// every transient-local topic.

#include <gtest/gtest.h>

#include <algorithm>
#include <ostream>
#include <string>
#include <tuple>
#include <vector>

#include "../common/child_process.hpp"
#include "../common/vendor_print.hpp"
#include "windpitch/bus/participant.hpp"
#include "common/test_domains.hpp"

namespace {

using namespace windpitch;
using test::ChildProcess;
using namespace std::chrono_literals;

std::vector<std::string> topic_names(bool transient_local_only) {
  std::vector<std::string> names;
  msg::for_each_topic([&](auto tag) {
    using T = typename decltype(tag)::type;
    const bool tl = bus::topic_qos(msg::TopicTraits<T>::descriptor()).durability == bus::Durability::transient_local;
    if (!transient_local_only || tl) names.emplace_back(msg::TopicTraits<T>::name);
  });
  return names;
}

using Case = std::tuple<std::string, bus::Vendor, bus::Vendor>;

std::string case_name(const ::testing::TestParamInfo<Case>& info) {
  return std::get<0>(info.param) + "_" + bus::to_string(std::get<1>(info.param)) + "_to_" +
         bus::to_string(std::get<2>(info.param));
}

std::vector<std::string> peer(const std::string& mode, const Case& c, int domain, const std::string& last) {
  return {INTEROP_PEER_PATH, mode, std::get<0>(c),
          bus::to_string(mode == "write" ? std::get<1>(c) : std::get<2>(c)), std::to_string(domain), last};
}

class EveryTopicEveryPair : public ::testing::TestWithParam<Case> {};

TEST_P(EveryTopicEveryPair, WriterToReaderExactly) {
  const int domain = test::take_domain();
  ChildProcess writer(peer("write", GetParam(), domain, ""));
  ChildProcess reader(peer("read", GetParam(), domain, "15"));
  const auto code = reader.wait(20s);
  ASSERT_TRUE(code.has_value()) << "reader hung";
  EXPECT_EQ(*code, 0) << reader.drain_output();
}

INSTANTIATE_TEST_SUITE_P(Interop, EveryTopicEveryPair,
                         ::testing::Combine(::testing::ValuesIn(topic_names(false)),
                                            ::testing::ValuesIn(bus::all_vendors),
                                            ::testing::ValuesIn(bus::all_vendors)),
                         case_name);

class LateJoiner : public ::testing::TestWithParam<Case> {};

TEST_P(LateJoiner, ReceivesWhatWasWrittenBeforeItStarted) {
  const int domain = test::take_domain();
  ChildProcess writer(peer("write", GetParam(), domain, "--once"));
  const auto line = writer.read_line(10s);
  ASSERT_TRUE(line.has_value() && *line == "written") << "writer did not write";
  // The sample was written ("written") before the reader exists.
  ChildProcess reader(peer("read", GetParam(), domain, "15"));
  const auto code = reader.wait(20s);
  ASSERT_TRUE(code.has_value()) << "reader hung";
  EXPECT_EQ(*code, 0) << reader.drain_output();
}

INSTANTIATE_TEST_SUITE_P(Interop, LateJoiner,
                         ::testing::Combine(::testing::ValuesIn(topic_names(true)),
                                            ::testing::ValuesIn(bus::all_vendors),
                                            ::testing::ValuesIn(bus::all_vendors)),
                         case_name);

}  // namespace
