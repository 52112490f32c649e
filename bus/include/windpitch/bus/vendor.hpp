#pragma once
// The DDS implementations windpitch runs on. Each process picks one at run time.

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace windpitch::bus {

enum class Vendor { fastdds, cyclonedds };

inline constexpr std::array<Vendor, 2> all_vendors{Vendor::fastdds, Vendor::cyclonedds};
inline constexpr Vendor kDefaultVendor = Vendor::fastdds;

// The largest DDS domain id: the RTPS port mapping (7400 + 250 d + ...) stays
// below 65536 up to it on both vendors.
inline constexpr int kMaxDomainId = 232;

// The UDP ports of a domain under the RTPS port mapping (PB 7400, DG 250):
// every participant's discovery and user ports lie in [lowest, highest].
struct DomainPorts {
  int lowest, highest;
  bool overlaps(int first, int last) const { return !(highest < first || lowest > last); }
  bool contains(int port) const { return port >= lowest && port <= highest; }
};
constexpr DomainPorts domain_ports(int domain_id) {
  return {7400 + 250 * domain_id, 7400 + 250 * domain_id + 249};
}

constexpr const char* to_string(Vendor vendor) {
  return vendor == Vendor::fastdds ? "fastdds" : "cyclonedds";
}

// "fastdds" or "cyclonedds" (to_string of each); anything else gives nothing.
inline std::optional<Vendor> parse_vendor(std::string_view name) {
  for (Vendor v : all_vendors) {
    if (name == to_string(v)) return v;
  }
  return std::nullopt;
}

inline std::vector<std::string> vendor_names() {
  std::vector<std::string> names;
  for (Vendor v : all_vendors) names.emplace_back(to_string(v));
  return names;
}

}  // namespace windpitch::bus
