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
