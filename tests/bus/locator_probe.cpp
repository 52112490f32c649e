// locator_probe DOMAIN SECONDS: joins DOMAIN (with windpitch's default Fast DDS
// profile, so on loopback only) and prints, for every participant it
// discovers, the locators that participant announces, as one JSON line:
//   {"name":"echo","vendor_id":"0x010f","locators":[{"kind":"UDPv4","address":"127.0.0.1","port":7413,
//    "multicast":false}, ...]}
// Test tooling: it reads Fast DDS's discovery data directly, which no service
// may do.

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/rtps/common/Locator.h>
#include <fastrtps/utils/IPLocator.h>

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

class Probe : public fdds::DomainParticipantListener {
 public:
  void on_participant_discovery(fdds::DomainParticipant*, rtps::ParticipantDiscoveryInfo&& info) override {
    if (info.status != rtps::ParticipantDiscoveryInfo::DISCOVERED_PARTICIPANT) return;
    nlohmann::json locators = nlohmann::json::array();
    for (const auto& l : info.info.metatraffic_locators.unicast) locators.push_back(locator_json(l, false));
    for (const auto& l : info.info.metatraffic_locators.multicast) locators.push_back(locator_json(l, true));
    for (const auto& l : info.info.default_locators.unicast) locators.push_back(locator_json(l, false));
    for (const auto& l : info.info.default_locators.multicast) locators.push_back(locator_json(l, true));
    char vendor[16];
    std::snprintf(vendor, sizeof vendor, "0x%02x%02x", info.info.m_VendorId[0], info.info.m_VendorId[1]);
    const nlohmann::json line = {
        {"name", info.info.m_participantName.to_string()}, {"vendor_id", vendor}, {"locators", locators}};
    std::lock_guard<std::mutex> lock(mutex_);
    std::cout << line.dump() << std::endl;
  }

 private:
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
  fdds::DomainParticipantQos qos = factory->get_default_participant_qos();
  qos.name("locator_probe");
  fdds::DomainParticipant* participant = factory->create_participant(std::atoi(argv[1]), qos, &probe);
  if (participant == nullptr) return 1;
  std::this_thread::sleep_for(std::chrono::duration<double>(std::atof(argv[2])));
  factory->delete_participant(participant);
  return 0;
}
