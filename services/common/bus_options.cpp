#include "bus_options.hpp"

#include <cstdlib>

namespace windpitch::services {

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
