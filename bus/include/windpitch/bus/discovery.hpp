#pragma once
// What a participant has discovered of its domain: the other participants
// and their endpoints, from the vendor's built-in discovery (Fast DDS's
// participant listener, Cyclone DDS's DCPSParticipant, DCPSPublication and
// DCPSSubscription topics), whatever vendor or program they are. Everything
// in it came from the wire: names are text anyone chose (printable() before
// a terminal shows them).

#include <string>
#include <vector>

namespace windpitch::bus {

struct DiscoveredParticipant {
  std::string guid_prefix;  // the 12-byte RTPS GUID prefix in hex, "010f..."; unique on the domain
  std::string name;         // its entity name, "" when it gave none
  std::string vendor;       // from its RTPS vendor id: "eProsima Fast DDS", "Eclipse Cyclone DDS", "vendor 01.02"
};

struct DiscoveredEndpoint {
  std::string participant_guid_prefix;  // whose
  std::string topic_name;
  std::string type_name;
  bool writer = false;                  // else a reader
};

struct DomainGraph {
  std::vector<DiscoveredParticipant> participants;  // alive, sorted by name then GUID; the observer not among them
  std::vector<DiscoveredEndpoint> endpoints;        // theirs, sorted by topic
};

// The vendor an RTPS vendor id names (the OMG's list, the two here by name).
std::string vendor_name(unsigned char high, unsigned char low);
// `text` with every byte that is not printable ASCII as \xHH: a name from
// the bus cannot move a terminal's cursor or colour its output.
std::string printable(const std::string& text);
// Participants and endpoints sorted; endpoints of a participant not in the
// list (gone, or not yet known) dropped.
DomainGraph tidy(DomainGraph graph);

}  // namespace windpitch::bus
