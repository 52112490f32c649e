#include "discovery.hpp"

#include <string>
#include <utility>
#include <vector>

#include "../backends.hpp"
#include "windpitch/bus/participant.hpp"

namespace windpitch::bus::detail {
namespace {

constexpr std::size_t kMostInstances = 4096;  // participants or endpoints read at once

// The GUID prefix (its first 12 bytes) in hex.
std::string prefix_hex(const dds_guid_t& guid) { return hex(guid.v, 12); }

// Calls f(sample) for each alive instance's latest sample.
template <class Sample, class F>
void read_alive(dds_entity_t reader, F&& f) {
  std::vector<void*> samples(kMostInstances, nullptr);
  std::vector<dds_sample_info_t> infos(kMostInstances);
  const dds_return_t n = dds_read_mask(reader, samples.data(), infos.data(), kMostInstances, kMostInstances,
                                       DDS_ANY_SAMPLE_STATE | DDS_ANY_VIEW_STATE | DDS_ALIVE_INSTANCE_STATE);
  for (dds_return_t i = 0; i < n; ++i) {
    if (infos[static_cast<std::size_t>(i)].valid_data) f(*static_cast<const Sample*>(samples[static_cast<std::size_t>(i)]));
  }
  if (n > 0) dds_return_loan(reader, samples.data(), n);
}

dds_entity_t builtin_reader(dds_entity_t participant, dds_entity_t topic, const char* what) {
  const dds_entity_t r = dds_create_reader(participant, topic, nullptr, nullptr);
  if (r < 0) throw BusError(std::string("Cyclone DDS could not read its built-in topic ") + what);
  return r;
}

}  // namespace

DiscoveryReaders::DiscoveryReaders(dds_entity_t participant)
    : participant_(participant),
      participants_(builtin_reader(participant, DDS_BUILTIN_TOPIC_DCPSPARTICIPANT, "DCPSParticipant")),
      publications_(builtin_reader(participant, DDS_BUILTIN_TOPIC_DCPSPUBLICATION, "DCPSPublication")),
      subscriptions_(builtin_reader(participant, DDS_BUILTIN_TOPIC_DCPSSUBSCRIPTION, "DCPSSubscription")) {}

DiscoveryReaders::~DiscoveryReaders() {
  dds_delete(subscriptions_);
  dds_delete(publications_);
  dds_delete(participants_);
}

DomainGraph DiscoveryReaders::graph() {
  dds_guid_t own{};
  dds_get_guid(participant_, &own);
  const std::string own_prefix = prefix_hex(own);
  DomainGraph g;
  read_alive<dds_builtintopic_participant_t>(participants_, [&](const dds_builtintopic_participant_t& p) {
    const std::string prefix = prefix_hex(p.key);
    if (prefix == own_prefix) return;
    char* name = nullptr;
    std::string shown;
    if (p.qos != nullptr && dds_qget_entity_name(p.qos, &name) && name != nullptr) {
      shown = name;
      dds_free(name);
    }
    // The RTPS vendor id leads the GUID prefix (DDSI-RTPS 2.4, 9.3.1.5).
    g.participants.push_back({prefix, shown, vendor_name(p.key.v[0], p.key.v[1])});
  });
  for (const auto& [reader, writer] : {std::pair{publications_, true}, std::pair{subscriptions_, false}}) {
    read_alive<dds_builtintopic_endpoint_t>(reader, [&, w = writer](const dds_builtintopic_endpoint_t& e) {
      g.endpoints.push_back({prefix_hex(e.participant_key), e.topic_name ? e.topic_name : "",
                             e.type_name ? e.type_name : "", w});
    });
  }
  return tidy(std::move(g));
}

}  // namespace windpitch::bus::detail
