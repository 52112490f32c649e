#include "discovery.hpp"

#include <fastdds/rtps/participant/ParticipantDiscoveryInfo.h>
#include <fastdds/rtps/reader/ReaderDiscoveryInfo.h>
#include <fastdds/rtps/writer/WriterDiscoveryInfo.h>

#include <utility>

#include "../backends.hpp"

namespace windpitch::bus::detail {

namespace rtps = eprosima::fastrtps::rtps;

namespace {

std::string endpoint_key(const rtps::GUID_t& guid) {
  return prefix_hex(guid) + hex(guid.entityId.value, sizeof guid.entityId.value);
}

}  // namespace

std::string prefix_hex(const rtps::GUID_t& guid) {
  return hex(guid.guidPrefix.value, sizeof guid.guidPrefix.value);
}

void DiscoveryListener::on_participant_discovery(eprosima::fastdds::dds::DomainParticipant*,
                                                 rtps::ParticipantDiscoveryInfo&& info) {
  const std::string prefix = prefix_hex(info.info.m_guid);
  std::lock_guard<std::mutex> lock(mutex_);
  if (info.status == rtps::ParticipantDiscoveryInfo::REMOVED_PARTICIPANT ||
      info.status == rtps::ParticipantDiscoveryInfo::DROPPED_PARTICIPANT) {
    participants_.erase(prefix);
    for (auto it = endpoints_.begin(); it != endpoints_.end();) {
      it = it->second.participant_guid_prefix == prefix ? endpoints_.erase(it) : std::next(it);
    }
    return;
  }
  participants_[prefix] = {prefix, info.info.m_participantName.to_string(),
                           vendor_name(info.info.m_VendorId[0], info.info.m_VendorId[1])};
}

void DiscoveryListener::on_publisher_discovery(eprosima::fastdds::dds::DomainParticipant*,
                                               rtps::WriterDiscoveryInfo&& info) {
  const auto& w = info.info;
  endpoint(info.status != rtps::WriterDiscoveryInfo::REMOVED_WRITER, endpoint_key(w.guid()),
           {prefix_hex(w.guid()), w.topicName().to_string(), w.typeName().to_string(), true});
}

void DiscoveryListener::on_subscriber_discovery(eprosima::fastdds::dds::DomainParticipant*,
                                                rtps::ReaderDiscoveryInfo&& info) {
  const auto& r = info.info;
  endpoint(info.status != rtps::ReaderDiscoveryInfo::REMOVED_READER, endpoint_key(r.guid()),
           {prefix_hex(r.guid()), r.topicName().to_string(), r.typeName().to_string(), false});
}

void DiscoveryListener::endpoint(bool alive, const std::string& key, DiscoveredEndpoint e) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (alive) {
    endpoints_[key] = std::move(e);
  } else {
    endpoints_.erase(key);
  }
}

DomainGraph DiscoveryListener::graph(const std::string& own_prefix) {
  DomainGraph g;
  std::lock_guard<std::mutex> lock(mutex_);
  for (const auto& [prefix, p] : participants_) {
    if (prefix != own_prefix) g.participants.push_back(p);
  }
  for (const auto& [key, e] : endpoints_) g.endpoints.push_back(e);
  return tidy(std::move(g));
}

}  // namespace windpitch::bus::detail
