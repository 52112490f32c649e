// windpitch inject: an operator injects or clears a fault on one turbine
// (FaultCommand). The order is sent only when a plant is listening, and the
// command waits until the plant has received it.

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "../common/bus_options.hpp"
#include "windpitch/messages/fault_messages.hpp"
#include "../common/operator_name.hpp"
#include "../common/seconds.hpp"
#include "../common/subcommands.hpp"
#include "../common/wall_clock.hpp"
#include "windpitch/config/yaml_reader.hpp"
#include "windpitch/units.hpp"

namespace windpitch::services {
using messages::to_msg;
using messages::fault_command;
using messages::to_fault;
namespace {

struct InjectOptions {
  BusOptions bus;
  std::uint32_t turbine = 1;
  std::string kind;
  bool clear = false;
  std::vector<int> blades;   // empty: all
  double duration_s = 0;     // 0: until cleared
  double bias_deg = NAN, effectiveness = NAN, alpha_f1 = NAN, alpha_f2 = NAN, aero_torque_scale = NAN,
         efficiency = NAN;
  std::string by;
  double timeout_s = 5;
};

// The value a kind needs (a clear needs none); its range is the plant's
// (plant::check_fault), checked in command_of.
double required(double value, const char* option) {
  if (std::isnan(value)) throw config::ConfigError(std::string("this fault needs ") + option);
  return value;
}

msg::FaultCommand command_of(const InjectOptions& o) {
  msg::FaultCommand c = fault_command(o.turbine, to_msg(*plant::fault_kind_from_string(o.kind)), o.clear);
  c.command_id = static_cast<std::uint64_t>(wall_time_ns() / 1000);  // unique per invocation [us]
  for (int b : o.blades) c.blade_mask |= 1u << b;
  c.duration_s = o.duration_s;
  if (!o.clear) {
    switch (c.kind) {
      case msg::FaultKind::FAULT_PITCH_BIAS:
        c.pitch_bias_rad = deg_to_rad(required(o.bias_deg, "--bias-deg"));
        break;
      case msg::FaultKind::FAULT_PITCH_EFFECTIVENESS:
        c.pitch_effectiveness = required(o.effectiveness, "--effectiveness");
        break;
      case msg::FaultKind::FAULT_PITCH_DYNAMICS:
        c.alpha_f1 = required(o.alpha_f1, "--alpha-f1");
        c.alpha_f2 = required(o.alpha_f2, "--alpha-f2");
        break;
      case msg::FaultKind::FAULT_BLADE_AERO_PROFILE:
        c.aero_torque_scale = required(o.aero_torque_scale, "--aero-torque-scale");
        break;
      case msg::FaultKind::FAULT_DRIVETRAIN_EFFICIENCY:
        c.drivetrain_efficiency = required(o.efficiency, "--efficiency");
        break;
    }
  }
  c.issued_by.assign(operator_name(o.by));
  if (!o.clear) {
    try {
      plant::check_fault(to_fault(c));  // the plant's own rule, checked before sending
    } catch (const std::invalid_argument& e) {
      throw config::ConfigError(e.what());
    }
  }
  return c;
}

int run(const InjectOptions& o) {
  const msg::FaultCommand c = command_of(o);  // a mistake stops here, before DDS
  auto participant = bus::Participant::create(o.bus.participant("inject"));
  auto writer = participant->create_writer<msg::FaultCommand>();
  const auto timeout = from_seconds(o.timeout_s);
  if (!writer.wait_for_readers(1, timeout)) {
    std::fprintf(stderr, "windpitch inject: no plant is listening on %s domain %d (waited %.0f s)\n",
                 bus::to_string(participant->vendor()), participant->domain_id(), o.timeout_s);
    return 3;
  }
  writer.write(c);
  if (!writer.wait_for_acknowledgments(timeout)) {
    std::fprintf(stderr, "windpitch inject: the plant did not confirm the order within %.0f s\n", o.timeout_s);
    return 3;
  }
  std::printf("%s %s on turbine %u (command %llu)\n", o.clear ? "cleared" : "injected", o.kind.c_str(), o.turbine,
              static_cast<unsigned long long>(c.command_id));
  return 0;
}

}  // namespace

void add_inject_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<InjectOptions>();
  CLI::App* cmd = app.add_subcommand("inject", "Inject or clear a fault on a turbine (FaultCommand)");
  cmd->add_option("kind", o->kind, "The fault")->required()->check(CLI::IsMember(plant::fault_kind_names()));
  cmd->add_option("--turbine", o->turbine, "Turbine id")->capture_default_str();
  cmd->add_flag("--clear", o->clear, "End this kind of fault now instead");
  cmd->add_option("--blades", o->blades, "Blades 0, 1, 2 (default: all)")->check(CLI::Range(0, 2))->delimiter(',');
  cmd->add_option("--duration", o->duration_s, "Seconds of simulation time it lasts (0: until cleared)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--bias-deg", o->bias_deg, "pitch_bias: Phi [deg]");
  cmd->add_option("--effectiveness", o->effectiveness, "pitch_effectiveness: rho [-]");
  cmd->add_option("--alpha-f1", o->alpha_f1, "pitch_dynamics: alpha_f1 [-]");
  cmd->add_option("--alpha-f2", o->alpha_f2, "pitch_dynamics: alpha_f2 [-]");
  cmd->add_option("--aero-torque-scale", o->aero_torque_scale, "blade_aero_profile: C_q multiplier [-]");
  cmd->add_option("--efficiency", o->efficiency, "drivetrain_efficiency: eta_dt [-]");
  cmd->add_option("--by", o->by, "Who gives the order (default: $USER)");
  cmd->add_option("--timeout", o->timeout_s, "Seconds to wait for a plant")->capture_default_str();
  o->bus.add_to(*cmd);
  cmd->callback([o, &exit_code] { exit_code = run(*o); });
}

}  // namespace windpitch::services
