#pragma once
// The DDS implementations windpitch runs on. Each process picks one at run time.

#include <array>
#include <optional>
#include <string_view>

namespace windpitch::bus {

enum class Vendor { fastdds, cyclonedds };

inline constexpr std::array<Vendor, 2> all_vendors{Vendor::fastdds, Vendor::cyclonedds};

constexpr const char* to_string(Vendor vendor) {
  return vendor == Vendor::fastdds ? "fastdds" : "cyclonedds";
}

// "fastdds" or "cyclonedds"; anything else gives nothing.
inline std::optional<Vendor> parse_vendor(std::string_view name) {
  for (Vendor v : all_vendors) {
    if (name == to_string(v)) return v;
  }
  return std::nullopt;
}

}  // namespace windpitch::bus
