#pragma once
// The options every DDS subcommand shares: --dds, --domain and --secure, with
// the environment (WINDPITCH_DDS, WINDPITCH_DOMAIN, WINDPITCH_SECURE) as
// their defaults.

#include <CLI/CLI.hpp>
#include <string>

#include "windpitch/bus/participant.hpp"

namespace windpitch::services {

struct BusOptions {
  std::string vendor_name;
  int domain_id = 0;
  std::string secure_dir;  // DDS Security identity and documents (bus/security.hpp); empty: none
  bool batch_writes = false;  // a service's burst of writes in a few datagrams (bus::ParticipantConfig)

  // Adds --dds and --domain to `app`, defaulting from the environment.
  void add_to(CLI::App& app);
  // Adds --batch-writes: for a service that flushes its writers after each burst.
  void add_batch_writes_to(CLI::App& app);
  // The participant configuration; throws CLI::ValidationError on a bad vendor.
  bus::ParticipantConfig participant(const std::string& name) const;
};

}  // namespace windpitch::services
