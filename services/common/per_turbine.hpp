#pragma once
// A service's entry per turbine, made on the turbine's first sample.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace windpitch::services {

// The entry whose turbine_id is `turbine_id`, or a new one from make() if fewer than `most` exist;
// nullptr past that. The caller reserves `most` at start, so an entry never moves and a known
// turbine's sample allocates nothing.
template <typename Entry, typename Make>
Entry* entry_of_turbine(std::vector<Entry>& entries, std::size_t most, std::uint32_t turbine_id, Make&& make) {
  for (Entry& e : entries) {
    if (e.turbine_id == turbine_id) return &e;
  }
  if (entries.size() >= most) return nullptr;
  return &entries.emplace_back(std::forward<Make>(make)());
}

// Keep-last samples per turbine of a real-time PlantTruth or ControllerState
// writer serving `turbines`: 10,000 samples over them all, between a second
// and the topic's ten seconds at 100 Hz. A writer's history is kept for
// every turbine (ten seconds of 200 cost a gigabyte and the loop's
// deadlines: docs/benchmarks.md), and a reader that was cut off gets the
// samples it missed from it, so it stays ten seconds where the farm is
// small (a second's history makes a reader wait for the next heartbeat to
// skip what was dropped: bad_networks' partition).
inline std::int32_t per_turbine_history(std::uint32_t turbines) {
  return static_cast<std::int32_t>(std::clamp<std::uint32_t>(10000 / std::max<std::uint32_t>(turbines, 1), 100, 1000));
}

}  // namespace windpitch::services
