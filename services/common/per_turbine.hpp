#pragma once
// A service's entry per turbine, made on the turbine's first sample.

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

}  // namespace windpitch::services
