#pragma once
// windpitch topics --live (live_topics.cpp).

#include "../common/bus_options.hpp"

namespace windpitch::services {

struct LiveTopicsOptions {
  BusOptions bus;
  double wait_s = 2.0;  // how long discovery runs before the listing [s]
  bool json = false;    // one JSON object instead of the tables
};

// Prints what discovery found within wait_s; 0, or 4 when no participant was.
int run_live_topics(const LiveTopicsOptions& options);

}  // namespace windpitch::services
