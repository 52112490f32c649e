// windpitch topics: every topic with its type, keys and QoS, from the IDL and
// the one QoS table (bus/src/topic_qos.cpp). docs/topics.md is its output.
// With --live, what is on the domain instead (live_topics.cpp).

#include <chrono>
#include <iostream>
#include <memory>
#include <string>

#include "../common/subcommands.hpp"
#include "live_topics.hpp"
#include "windpitch/bus/participant.hpp"

namespace windpitch::services {
namespace {

std::string duration_text(std::chrono::nanoseconds ns) {
  if (ns.count() <= 0) return "none";
  const auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(ns).count();
  return ms % 1000 == 0 ? std::to_string(ms / 1000) + " s" : std::to_string(ms) + " ms";
}

template <class T>
std::string keys_text() {
  std::string keys;
  for (const char* k : msg::TopicTraits<T>::keys) keys += (keys.empty() ? "" : ", ") + std::string(k);
  return keys.empty() ? "none" : keys;
}

void print_markdown(std::ostream& out) {
  out << "| topic | type | key | reliability | durability | history | deadline | liveliness lease | "
         "ownership |\n|---|---|---|---|---|---|---|---|---|\n";
  msg::for_each_topic([&](auto tag) {
    using T = typename decltype(tag)::type;
    const bus::TopicDescriptor& d = msg::TopicTraits<T>::descriptor();
    const bus::TopicQos& q = bus::topic_qos(d);
    out << "| `" << d.topic_name << "` | `" << d.type_name << "` | " << keys_text<T>() << " | "
        << to_string(q.reliability) << " | " << to_string(q.durability) << " | " << to_string(q.history)
        << (q.history == bus::History::keep_last ? " " + std::to_string(q.depth) : "") << " | "
        << duration_text(q.deadline) << " | " << duration_text(q.liveliness_lease) << " | "
        << to_string(q.ownership) << " |\n";
  });
  out << "\nWhy:\n\n";
  msg::for_each_topic([&](auto tag) {
    using T = typename decltype(tag)::type;
    const bus::TopicDescriptor& d = msg::TopicTraits<T>::descriptor();
    out << "- `" << msg::TopicTraits<T>::name << "`: " << bus::topic_qos(d).why << "\n";
  });
}

}  // namespace

void add_topics_command(CLI::App& app, int& exit_code) {
  auto live = std::make_shared<LiveTopicsOptions>();
  CLI::App* cmd = app.add_subcommand(
      "topics", "List every topic with its type, key and QoS (a Markdown table); --live: what is on the domain");
  auto* listen = cmd->add_flag("--live",
                "The topics, types and participants on the domain now, from DDS discovery (ros2 topic list -t, info -v); "
                "status 4 if no participant is found");
  auto* wait = cmd->add_option("--wait", live->wait_s, "With --live: seconds of discovery before the listing")
                   ->check(CLI::Range(0.1, 600.0))
                   ->capture_default_str();
  auto* json = cmd->add_flag("--json", live->json, "With --live: one JSON object");
  live->bus.add_to(*cmd);
  cmd->callback([live, listen, wait, json, &exit_code] {
    if (listen->count() == 0 && (wait->count() > 0 || json->count() > 0)) {
      throw CLI::ValidationError("--wait, --json", "only with --live");
    }
    if (listen->count() > 0) {
      exit_code = run_live_topics(*live);
      return;
    }
    print_markdown(std::cout);
    exit_code = 0;
  });
}

}  // namespace windpitch::services
