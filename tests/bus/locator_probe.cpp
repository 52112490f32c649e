// locator_probe DOMAIN SECONDS: joins DOMAIN (with windpitch's default Fast DDS
// profile, so on loopback only) and prints, for every participant, writer and
// reader it discovers, the locators announced for it, as one JSON line each:
//   {"entity":"participant","guid_prefix":"01.0f...","name":"plant","vendor_id":"0x010f",
//    "locators":[{"kind":"UDPv4","address":"127.0.0.1","port":7413,"multicast":false}, ...]}
//   {"entity":"writer","guid_prefix":"01.0f...","topic":"Measurement","locators":[...]}
// Test tooling: it reads Fast DDS's discovery data directly, which no service
// may do.

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/rtps/common/Locator.h>
#include <fastrtps/utils/IPLocator.h>

#include <sstream>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <mutex>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>

namespace {

namespace fdds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;

nlohmann::json locator_json(const rtps::Locator_t& l, bool multicast) {
  std::string kind = l.kind == LOCATOR_KIND_UDPv4   ? "UDPv4"
                     : l.kind == LOCATOR_KIND_UDPv6 ? "UDPv6"
                     : l.kind == LOCATOR_KIND_SHM   ? "SHM"
                                                    : "kind" + std::to_string(l.kind);
  std::string address = l.kind == LOCATOR_KIND_UDPv4 ? rtps::IPLocator::toIPv4string(l)
                        : l.kind == LOCATOR_KIND_UDPv6 ? rtps::IPLocator::toIPv6string(l)
                                                       : "";
  return {{"kind", kind}, {"address", address}, {"port", l.port}, {"multicast", multicast}};
}

template <class LocatorList>
void add_locators(const LocatorList& list, bool multicast, nlohmann::json& out) {
  for (const auto& l : list) out.push_back(locator_json(l, multicast));
}

std::string prefix_text(const rtps::GuidPrefix_t& prefix) {
  std::ostringstream s;
  s << prefix;
  return s.str();
}

class Probe : public fdds::DomainParticipantListener {
 public:
  void on_participant_discovery(fdds::DomainParticipant*, rtps::ParticipantDiscoveryInfo&& info) override {
    if (info.status != rtps::ParticipantDiscoveryInfo::DISCOVERED_PARTICIPANT) return;
    nlohmann::json locators = nlohmann::json::array();
    add_locators(info.info.metatraffic_locators.unicast, false, locators);
    add_locators(info.info.metatraffic_locators.multicast, true, locators);
    add_locators(info.info.default_locators.unicast, false, locators);
    add_locators(info.info.default_locators.multicast, true, locators);
    char vendor[16];
    std::snprintf(vendor, sizeof vendor, "0x%02x%02x", info.info.m_VendorId[0], info.info.m_VendorId[1]);
    print({{"entity", "participant"}, {"guid_prefix", prefix_text(info.info.m_guid.guidPrefix)},
           {"name", info.info.m_participantName.to_string()}, {"vendor_id", vendor}, {"locators", locators}});
  }

  // An endpoint's own locators (Fast DDS fills in its participant's default
  // ones when it announced none).
  void on_publisher_discovery(fdds::DomainParticipant*, rtps::WriterDiscoveryInfo&& info) override {
    if (info.status != rtps::WriterDiscoveryInfo::DISCOVERED_WRITER) return;
    print_endpoint("writer", info.info.guid().guidPrefix, info.info.topicName().to_string(),
                   info.info.remote_locators());
  }
  void on_subscriber_discovery(fdds::DomainParticipant*, rtps::ReaderDiscoveryInfo&& info) override {
    if (info.status != rtps::ReaderDiscoveryInfo::DISCOVERED_READER) return;
    print_endpoint("reader", info.info.guid().guidPrefix, info.info.topicName().to_string(),
                   info.info.remote_locators());
  }

 private:
  void print_endpoint(const char* entity, const rtps::GuidPrefix_t& prefix, const std::string& topic,
                      const rtps::RemoteLocatorList& remote) {
    nlohmann::json locators = nlohmann::json::array();
    add_locators(remote.unicast, false, locators);
    add_locators(remote.multicast, true, locators);
    print({{"entity", entity}, {"guid_prefix", prefix_text(prefix)}, {"topic", topic}, {"locators", locators}});
  }

  void print(const nlohmann::json& line) {
    std::lock_guard<std::mutex> lock(mutex_);
    std::cout << line.dump() << std::endl;
  }

  std::mutex mutex_;
};

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: locator_probe DOMAIN SECONDS\n";
    return 64;
  }
  if (std::getenv("FASTRTPS_DEFAULT_PROFILES_FILE") == nullptr) {
    std::cerr << "locator_probe: set FASTRTPS_DEFAULT_PROFILES_FILE (it must not run on Fast DDS defaults)\n";
    return 64;
  }
  Probe probe;
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  // The default QoS is the XML profile's only once the profiles are loaded:
  // before, it is Fast DDS's own (every interface, multicast, shared memory).
  if (factory->load_profiles() != ReturnCode_t::RETCODE_OK) return 1;
  fdds::DomainParticipantQos qos = factory->get_default_participant_qos();
  qos.name("locator_probe");
  fdds::DomainParticipant* participant = factory->create_participant(std::atoi(argv[1]), qos, &probe);
  if (participant == nullptr) return 1;
  std::this_thread::sleep_for(std::chrono::duration<double>(std::atof(argv[2])));  // timed: the probe lives argv[2] s
  factory->delete_participant(participant);
  return 0;
}
