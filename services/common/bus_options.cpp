#include "bus_options.hpp"

#include <cstdlib>
#include <fstream>

#include "log.hpp"

namespace windpitch::services {
namespace {

// Any process's socket may be bound to a port of the kernel's ephemeral
// range, and one on a discovery port of this domain joins its participant
// to this domain whatever its own: Cyclone DDS 0.10 reads its transmit
// socket, and takes in a Fast DDS 2.9 participant of any domain (Fast DDS
// announces none). Said as the participant is configured (docs/dds-configuration.md).
void warn_if_ports_ephemeral(int domain_id) {
  std::ifstream range("/proc/sys/net/ipv4/ip_local_port_range");
  int first = 0, last = 0;
  if (!(range >> first >> last)) return;  // not Linux: nothing known
  const bus::DomainPorts ports = bus::domain_ports(domain_id);
  if (!ports.overlaps(first, last)) return;
  log::warn("DDS domain %d uses UDP ports %d-%d, in this machine's ephemeral port range %d-%d: another process's "
            "socket may take one and join a participant of another domain to this one; domains 0 to 100 and 215 to "
            "232 are clear of Linux's default range (docs/dds-configuration.md)",
            domain_id, ports.lowest, ports.highest, first, last);
}

}  // namespace

void BusOptions::add_to(CLI::App& app) {
  const char* env_vendor = std::getenv("WINDPITCH_DDS");
  vendor_name = env_vendor && *env_vendor ? env_vendor : bus::to_string(bus::kDefaultVendor);
  app.add_option("--dds", vendor_name, "DDS implementation of this process: fastdds or cyclonedds")
      ->envname("WINDPITCH_DDS")
      ->check(CLI::IsMember(bus::vendor_names()))
      ->capture_default_str();
  app.add_option("--domain", domain_id, "DDS domain id (0 to " + std::to_string(bus::kMaxDomainId) + ")")
      ->envname("WINDPITCH_DOMAIN")
      ->check(CLI::Range(0, bus::kMaxDomainId))
      ->capture_default_str();
  app.add_option("--secure", secure_dir,
                 "DDS Security: the directory of this participant's identity and the signed documents "
                 "(scripts/make-security makes them; docs/security.md)")
      ->envname("WINDPITCH_SECURE");
}

void BusOptions::add_batch_writes_to(CLI::App& app) {
  app.add_flag("--batch-writes", batch_writes,
               "Send each cycle's writes as one burst (Cyclone DDS; for a farm: a datagram for many samples). "
               "After a network partition a batched writer is heard again only at its next heartbeat, up to a "
               "second later");
}

bus::ParticipantConfig BusOptions::participant(const std::string& name) const {
  bus::ParticipantConfig config;
  config.batch_writes = batch_writes;
  const auto vendor = bus::parse_vendor(vendor_name);
  if (!vendor) throw CLI::ValidationError("--dds", "unknown DDS vendor '" + vendor_name + "'");
  config.vendor = *vendor;
  config.domain_id = domain_id;
  warn_if_ports_ephemeral(domain_id);
  config.name = name;
  if (!secure_dir.empty()) {
    try {
      config.security = bus::security_files(secure_dir);
    } catch (const bus::BusError& e) {
      throw CLI::ValidationError("--secure", e.what());
    }
  }
  return config;
}

}  // namespace windpitch::services
