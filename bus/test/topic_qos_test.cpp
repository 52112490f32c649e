// The one QoS table covers every IDL topic, and its entries are ones both
// vendors accept.

#include <gtest/gtest.h>

#include <string>

#include "windpitch/config/config_error.hpp"

#include "windpitch/bus/participant.hpp"
#include "common/test_domains.hpp"

namespace {

using namespace windpitch;

TEST(TopicQos, EveryIdlTopicHasAnEntry) {
  std::size_t topics = 0;
  msg::for_each_topic([&](auto tag) {
    using T = typename decltype(tag)::type;
    const bus::TopicDescriptor& d = msg::TopicTraits<T>::descriptor();
    EXPECT_NO_THROW(bus::topic_qos(d)) << d.topic_name;
    ++topics;
  });
  EXPECT_EQ(topics, msg::topic_count);
}

TEST(TopicQos, EntriesAreConsistent) {
  msg::for_each_topic([&](auto tag) {
    using T = typename decltype(tag)::type;
    const bus::TopicDescriptor& d = msg::TopicTraits<T>::descriptor();
    const bus::TopicQos& q = bus::topic_qos(d);
    EXPECT_GE(q.depth, 1) << d.topic_name;
    EXPECT_FALSE(q.why.empty()) << d.topic_name << " says nothing about why";
    // A late joiner can only catch up from a reliable writer.
    if (q.durability == bus::Durability::transient_local) {
      EXPECT_EQ(q.reliability, bus::Reliability::reliable) << d.topic_name;
    }
  });
}

TEST(TopicQos, TheControlLoopStreamsAreKeyedByTurbine) {
  EXPECT_TRUE(msg::TopicTraits<msg::Measurement>::keyed_by_turbine);
  EXPECT_TRUE(msg::TopicTraits<msg::PitchCommand>::keyed_by_turbine);
  EXPECT_TRUE(msg::TopicTraits<msg::PlantTruth>::keyed_by_turbine);
  EXPECT_TRUE(msg::TopicTraits<msg::ControllerState>::keyed_by_turbine);
}

TEST(Participant, RejectsADomainOutOfRange) {
  const int past_the_last = 233;  // outside the pool: the first domain out of range
  EXPECT_THROW(bus::Participant::create({bus::Vendor::fastdds, past_the_last, "t", {}}), bus::BusError);
  EXPECT_THROW(bus::Participant::create({bus::Vendor::cyclonedds, -1, "t", {}}), bus::BusError);
}

TEST(Participant, RefusesToStartWithoutAConfiguration) {
  ::unsetenv("FASTRTPS_DEFAULT_PROFILES_FILE");
  ::setenv("WINDPITCH_CONFIG_DIR", "/nonexistent", 1);
  // The source tree's config/ is still found (compiled in), so point the
  // vendor variable at a file that is not there instead: the user's
  // configuration to mend (exit status 2), named.
  ::setenv("FASTRTPS_DEFAULT_PROFILES_FILE", "/nonexistent/fastdds.xml", 1);
  try {
    bus::Participant::create({bus::Vendor::fastdds, test::take_domain(), "t", {}});
    ADD_FAILURE() << "a participant started without its configuration";
  } catch (const config::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/fastdds.xml: cannot open"), std::string::npos) << e.what();
  }
}

}  // namespace
