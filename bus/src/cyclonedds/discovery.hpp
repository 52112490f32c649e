#pragma once
// Cyclone DDS tells what it discovers through its built-in topics: readers of
// DCPSParticipant, DCPSPublication and DCPSSubscription, read (not taken) for
// the instances alive now, for Participant::discovered().

#include <dds/dds.h>

#include "windpitch/bus/discovery.hpp"

namespace windpitch::bus::detail {

class DiscoveryReaders {
 public:
  explicit DiscoveryReaders(dds_entity_t participant);  // throws BusError
  ~DiscoveryReaders();
  DiscoveryReaders(const DiscoveryReaders&) = delete;
  DiscoveryReaders& operator=(const DiscoveryReaders&) = delete;

  DomainGraph graph();

 private:
  dds_entity_t participant_;
  dds_entity_t participants_, publications_, subscriptions_;
};

}  // namespace windpitch::bus::detail
