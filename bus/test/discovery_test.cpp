// What the bus makes of discovery, without DDS: names from the wire made
// printable, the RTPS vendor ids named, endpoints kept only with their
// participant.

#include <gtest/gtest.h>

#include "windpitch/bus/discovery.hpp"

namespace {

using namespace windpitch::bus;

TEST(Discovery, NamesFromTheWireCannotDriveATerminal) {
  EXPECT_EQ(printable("plant-1"), "plant-1");
  EXPECT_EQ(printable("evil\x1b[31mred"), "evil\\x1b[31mred");
  EXPECT_EQ(printable("a\\x1b"), "a\\x5cx1b");  // a backslash of its own is escaped too: no fake escape
  EXPECT_EQ(printable("caf\xc3\xa9\n"), "caf\\xc3\\xa9\\x0a");
}

TEST(Discovery, NamesTheVendors) {
  EXPECT_EQ(vendor_name(0x01, 0x0f), "eProsima Fast DDS");
  EXPECT_EQ(vendor_name(0x01, 0x10), "Eclipse Cyclone DDS");
  EXPECT_EQ(vendor_name(0x01, 0x02), "vendor 01.02");
}

TEST(Discovery, KeepsEndpointsWithTheirParticipantSorted) {
  DomainGraph g;
  g.participants = {{"bb", "plant", "x"}, {"aa", "controller", "y"}};
  g.endpoints = {{"bb", "windpitch/Measurement", "windpitch::Measurement", true},
                 {"cc", "windpitch/Measurement", "windpitch::Measurement", false},  // a participant gone
                 {"aa", "windpitch/Measurement", "windpitch::Measurement", false},
                 {"aa", "windpitch/PitchCommand", "windpitch::PitchCommand", true}};
  const DomainGraph t = tidy(g);
  ASSERT_EQ(t.participants.size(), 2u);
  EXPECT_EQ(t.participants[0].name, "controller");
  ASSERT_EQ(t.endpoints.size(), 3u);
  EXPECT_EQ(t.endpoints[0].participant_guid_prefix, "aa");  // Measurement: the reader first, then the writer
  EXPECT_FALSE(t.endpoints[0].writer);
  EXPECT_EQ(t.endpoints[1].participant_guid_prefix, "bb");
  EXPECT_EQ(t.endpoints[2].topic_name, "windpitch/PitchCommand");
}

}  // namespace
