// windpitch alarms: the alarms of the monitor, for an operator's terminal.
// Live, a line per change; with --once the list of alarms not cleared, then
// exit; with --ack ID the acknowledgement of one alarm. The Alarm topic is
// transient-local, so a late start sees every alarm still active.

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>
#include <utility>

#include "../common/bus_options.hpp"
#include "../common/operator_name.hpp"
#include "../common/seconds.hpp"
#include "../common/shutdown.hpp"
#include "../common/subcommands.hpp"
#include "../common/wall_clock.hpp"

namespace windpitch::services {
namespace {

using Clock = std::chrono::steady_clock;

struct AlarmsOptions {
  BusOptions bus;
  bool once = false;
  std::uint64_t ack = 0;  // 0: none
  std::string by;
  double wait_s = 2;      // --once, --ack: how long to gather the alarms present
  double duration_s = 0;  // live: 0 until Ctrl-C
};

void print_header() {
  std::printf("%-8s %-7s %-30s %-6s %-17s %-22s %12s %12s  %s\n", "sim_s", "turbine", "kind", "id", "severity",
              "state", "value", "limit", "message");
}

void print(const msg::Alarm& a) {
  std::printf("%-8.2f %-7u %-30s %-6llu %-17s %-22s %12.6g %12.6g  %s\n", a.changed_sim_time_s, a.turbine_id,
              msg::enum_name(a.kind), static_cast<unsigned long long>(a.alarm_id), msg::enum_name(a.severity),
              msg::enum_name(a.state), a.value, a.limit, std::string(a.message.view()).c_str());
  std::fflush(stdout);
}

using AlarmKey = std::pair<std::uint32_t, int>;  // (turbine, kind)

// Takes every Alarm sample available within `wait` of the first matched
// writer (the monitor's transient-local history comes only after discovery,
// which a loaded machine may take a while to finish), waiting as long for that
// match; keeps the latest per key.
void gather(bus::Reader<msg::Alarm>& reader, std::map<AlarmKey, msg::Alarm>& alarms, std::chrono::nanoseconds wait) {
  reader.wait_for_writers(1, wait);
  const auto until = Clock::now() + wait;
  msg::Alarm a{};
  while (Clock::now() < until) {
    if (!reader.wait(std::chrono::milliseconds(50))) continue;
    while (reader.take(a)) alarms[{a.turbine_id, static_cast<int>(a.kind)}] = a;
  }
}

int acknowledge(const AlarmsOptions& o, bus::Participant& p, bus::Reader<msg::Alarm>& reader,
                std::map<AlarmKey, msg::Alarm>& alarms, std::chrono::nanoseconds wait) {
  const msg::Alarm* target = nullptr;
  for (const auto& [key, a] : alarms) {
    if (a.alarm_id == o.ack) target = &a;
  }
  if (target == nullptr || target->state == msg::AlarmState::ALARM_CLEARED) {
    std::fprintf(stderr, "windpitch alarms: no alarm with id %llu to acknowledge on domain %d\n",
                 static_cast<unsigned long long>(o.ack), p.domain_id());
    return 1;
  }
  auto writer = p.create_writer<msg::AlarmAck>();
  if (!writer.wait_for_readers(1, wait)) {
    std::fprintf(stderr, "windpitch alarms: no monitor is listening for acknowledgements\n");
    return 3;
  }
  msg::AlarmAck ack{};
  ack.turbine_id = target->turbine_id;
  ack.kind = target->kind;
  ack.alarm_id = target->alarm_id;
  ack.acknowledged_by.assign(operator_name(o.by));
  ack.wall_time_ns = wall_time_ns();
  const AlarmKey key{target->turbine_id, static_cast<int>(target->kind)};
  const msg::AlarmState before = target->state;
  writer.write(ack);
  writer.wait_for_acknowledgments(wait);
  // The monitor answers with the alarm's new state.
  const auto until = Clock::now() + wait;
  while (Clock::now() < until && alarms[key].state == before) gather(reader, alarms, std::chrono::milliseconds(100));
  print_header();
  print(alarms[key]);
  return alarms[key].state == before ? 1 : 0;
}

int run(const AlarmsOptions& o) {
  auto participant = bus::Participant::create(o.bus.participant("alarms"));
  auto reader = participant->create_reader<msg::Alarm>();
  std::map<AlarmKey, msg::Alarm> alarms;
  const auto wait = from_seconds(o.wait_s);
  if (o.once || o.ack != 0) {
    gather(reader, alarms, wait);
    if (o.ack != 0) return acknowledge(o, *participant, reader, alarms, wait);
    print_header();
    for (const auto& [key, a] : alarms) {
      if (a.state != msg::AlarmState::ALARM_CLEARED) print(a);
    }
    return 0;
  }
  print_header();
  const auto until = Clock::now() + from_seconds(o.duration_s);
  msg::Alarm a{};
  while (!stop_requested() && (o.duration_s <= 0 || Clock::now() < until)) {
    if (!reader.wait(std::chrono::milliseconds(100))) continue;
    while (reader.take(a)) print(a);
  }
  return 0;
}

}  // namespace

void add_alarms_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<AlarmsOptions>();
  CLI::App* cmd = app.add_subcommand("alarms", "The monitor's alarms: live, --once, or --ack ID");
  cmd->add_flag("--once", o->once, "Print the alarms not cleared, then exit");
  cmd->add_option("--ack", o->ack, "Acknowledge the alarm with this id")->check(CLI::PositiveNumber);
  cmd->add_option("--by", o->by, "Who acknowledges (default: $USER)");
  cmd->add_option("--wait", o->wait_s, "Seconds to gather the alarms present (--once, --ack)")->capture_default_str();
  cmd->add_option("--duration", o->duration_s, "Live: seconds to run (0: until Ctrl-C)");
  o->bus.add_to(*cmd);
  cmd->callback([o, &exit_code] { exit_code = run(*o); });
}

}  // namespace windpitch::services
