#pragma once
// Fast DDS tells what it discovers only to a participant listener, as it
// happens: this one keeps it, for Participant::discovered().

#include <fastdds/dds/domain/DomainParticipantListener.hpp>

#include <map>
#include <mutex>
#include <string>

#include "windpitch/bus/discovery.hpp"

namespace windpitch::bus::detail {

class DiscoveryListener final : public eprosima::fastdds::dds::DomainParticipantListener {
 public:
  void on_participant_discovery(eprosima::fastdds::dds::DomainParticipant* self,
                                eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) override;
  void on_publisher_discovery(eprosima::fastdds::dds::DomainParticipant* self,
                              eprosima::fastrtps::rtps::WriterDiscoveryInfo&& info) override;
  void on_subscriber_discovery(eprosima::fastdds::dds::DomainParticipant* self,
                               eprosima::fastrtps::rtps::ReaderDiscoveryInfo&& info) override;
  // What is known now, without the observer itself (`own_prefix`).
  DomainGraph graph(const std::string& own_prefix);

 private:
  void endpoint(bool alive, const std::string& key, DiscoveredEndpoint e);

  std::mutex mutex_;
  std::map<std::string, DiscoveredParticipant> participants_;  // by GUID prefix
  std::map<std::string, DiscoveredEndpoint> endpoints_;        // by endpoint GUID
};

// The GUID prefix of a Fast DDS GUID, in hex.
std::string prefix_hex(const eprosima::fastrtps::rtps::GUID_t& guid);

}  // namespace windpitch::bus::detail
