// windpitch topics --live: the topics, types and participants actually on the
// domain (ros2 topic list -t, ros2 topic info -v), from the vendor's
// built-in discovery: whoever is there, windpitch or not, any vendor.
// Every name came from the wire: shown escaped (bus::printable), never as
// terminal control.

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "../common/shutdown.hpp"
#include "live_topics.hpp"
#include "windpitch/bus/participant.hpp"

namespace windpitch::services {
namespace {

using nlohmann::json;

// A topic as the domain has it: a name and a type (two types under one name
// are two rows: their endpoints do not match), who writes and who reads.
struct TopicRow {
  std::vector<std::string> writers, readers;  // participant names, one per endpoint
};

std::string participant_label(const bus::DiscoveredParticipant& p) {
  return p.name.empty() ? "(unnamed " + p.guid_prefix.substr(0, 8) + ")" : p.name;
}

std::string joined(const std::vector<std::string>& names) {
  std::map<std::string, int> counted;
  for (const auto& n : names) ++counted[n];
  std::string out;
  for (const auto& [name, count] : counted) {
    out += (out.empty() ? "" : ", ") + bus::printable(name) + (count > 1 ? " (" + std::to_string(count) + ")" : "");
  }
  return out.empty() ? "-" : out;
}

json to_json(const bus::DomainGraph& g, const std::map<std::pair<std::string, std::string>, TopicRow>& topics) {
  json participants = json::array();
  for (const auto& p : g.participants) {
    std::set<std::string> writes, reads;
    for (const auto& e : g.endpoints) {
      if (e.participant_guid_prefix == p.guid_prefix) (e.writer ? writes : reads).insert(e.topic_name);
    }
    participants.push_back({{"name", p.name}, {"vendor", p.vendor}, {"guid_prefix", p.guid_prefix},
                            {"writes", writes}, {"reads", reads}});
  }
  json rows = json::array();
  for (const auto& [key, row] : topics) {
    rows.push_back({{"name", key.first}, {"type", key.second}, {"writers", row.writers}, {"readers", row.readers}});
  }
  return {{"participants", participants}, {"topics", rows}};
}

void print_table(const std::vector<std::vector<std::string>>& rows) {
  std::vector<std::size_t> width;
  for (const auto& r : rows) {
    width.resize(std::max(width.size(), r.size()));
    for (std::size_t c = 0; c < r.size(); ++c) width[c] = std::max(width[c], r[c].size());
  }
  for (const auto& r : rows) {
    for (std::size_t c = 0; c + 1 < r.size(); ++c) std::printf("%-*s  ", static_cast<int>(width[c]), r[c].c_str());
    if (!r.empty()) std::printf("%s\n", r.back().c_str());
  }
}

}  // namespace

int run_live_topics(const LiveTopicsOptions& o) {
  bus::ParticipantConfig config = o.bus.participant("topics");
  config.observe_discovery = true;
  auto participant = bus::Participant::create(config);
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(o.wait_s);
  while (!stop_requested() && std::chrono::steady_clock::now() < until) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  const bus::DomainGraph g = participant->discovered();

  std::map<std::string, std::string> labels;  // GUID prefix -> name shown
  for (const auto& p : g.participants) labels[p.guid_prefix] = participant_label(p);
  std::map<std::pair<std::string, std::string>, TopicRow> topics;
  for (const auto& e : g.endpoints) {
    TopicRow& row = topics[{e.topic_name, e.type_name}];
    (e.writer ? row.writers : row.readers).push_back(labels[e.participant_guid_prefix]);
  }
  if (o.json) {
    json out = to_json(g, topics);
    out["domain"] = participant->domain_id();
    out["seen_by"] = bus::to_string(participant->vendor());
    out["wait_s"] = o.wait_s;
    std::printf("%s\n", out.dump(-1, ' ', false, json::error_handler_t::replace).c_str());
    return g.participants.empty() ? 4 : 0;
  }

  std::printf("Domain %d, seen from %s after %.1f s: %zu participant(s), %zu topic(s).\n\n", participant->domain_id(),
              bus::to_string(participant->vendor()), o.wait_s, g.participants.size(), topics.size());
  std::vector<std::vector<std::string>> rows{{"topic", "type", "writers", "readers"}};
  for (const auto& [key, row] : topics) {
    rows.push_back({bus::printable(key.first), bus::printable(key.second), joined(row.writers), joined(row.readers)});
  }
  print_table(rows);
  std::printf("\n");
  rows = {{"participant", "vendor", "GUID prefix"}};
  for (const auto& p : g.participants) {
    rows.push_back({bus::printable(participant_label(p)), p.vendor, p.guid_prefix});
  }
  print_table(rows);
  return g.participants.empty() ? 4 : 0;
}

}  // namespace windpitch::services
