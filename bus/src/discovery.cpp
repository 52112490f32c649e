#include "windpitch/bus/discovery.hpp"

#include "backends.hpp"

#include <algorithm>
#include <cstdio>
#include <set>
#include <tuple>

namespace windpitch::bus {

std::string vendor_name(unsigned char high, unsigned char low) {
  const int id = high << 8 | low;
  if (id == 0x010f) return "eProsima Fast DDS";
  if (id == 0x0110) return "Eclipse Cyclone DDS";
  char text[24];
  std::snprintf(text, sizeof text, "vendor %02x.%02x", high, low);
  return text;
}

std::string printable(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte >= 0x20 && byte < 0x7f && byte != '\\') {
      out += c;
    } else {
      char escaped[8];
      std::snprintf(escaped, sizeof escaped, "\\x%02x", byte);
      out += escaped;
    }
  }
  return out;
}

namespace detail {

std::string hex(const unsigned char* bytes, std::size_t n) {
  std::string out;
  out.reserve(2 * n);
  char two[3];
  for (std::size_t i = 0; i < n; ++i) {
    std::snprintf(two, sizeof two, "%02x", bytes[i]);
    out += two;
  }
  return out;
}

}  // namespace detail

DomainGraph tidy(DomainGraph g) {
  std::sort(g.participants.begin(), g.participants.end(), [](const auto& a, const auto& b) {
    return std::tie(a.name, a.guid_prefix) < std::tie(b.name, b.guid_prefix);
  });
  std::set<std::string> known;
  for (const auto& p : g.participants) known.insert(p.guid_prefix);
  g.endpoints.erase(std::remove_if(g.endpoints.begin(), g.endpoints.end(),
                                   [&](const auto& e) { return known.count(e.participant_guid_prefix) == 0; }),
                    g.endpoints.end());
  std::sort(g.endpoints.begin(), g.endpoints.end(), [](const auto& a, const auto& b) {
    return std::tie(a.topic_name, a.writer, a.participant_guid_prefix, a.type_name) <
           std::tie(b.topic_name, b.writer, b.participant_guid_prefix, b.type_name);
  });
  return g;
}

}  // namespace windpitch::bus
