// windpitch up: the whole system on this machine. Starts plant, controller,
// monitor and console as separate processes (each its own DDS participant,
// each on the vendor asked for), prefixes every line they print with their
// name, restarts nothing, and on Ctrl-C or SIGTERM (or after --duration)
// stops them all and says how each ended.

#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <cstring>
#include <map>
#include <string>
#include <vector>

#include "../common/bus_options.hpp"
#include "../common/child.hpp"
#include "../common/shutdown.hpp"
#include "../common/subcommands.hpp"
#include "windpitch/config/yaml_reader.hpp"
#include "windpitch/control/law_config.hpp"

namespace windpitch::services {
namespace {

using Clock = std::chrono::steady_clock;

const std::vector<std::string> kServices{"plant", "controller", "monitor", "console"};

struct UpOptions {
  std::string dds = bus::to_string(bus::kDefaultVendor);  // one vendor, or service=vendor,... for each
  int domain = 0;
  std::string scenario = "scenarios/fault_free.yaml";
  std::uint32_t turbines = 1;
  std::string law = "mnacc";
  int port = 8080;
  double speed = 1;
  double duration_s = 0;         // 0: until Ctrl-C
  std::string run_dir = "out/up";  // the monitor's journal and report
  bool standby = false;          // a second controller, on the other vendor, weaker: hot standby
  std::string secure_dir;        // DDS Security: DIR/<role> for each service (scripts/make-security); empty: none
};

// The identity each service runs with under --secure (config/security/permissions.xml).
const std::map<std::string, std::string> kIdentity{
    {"plant", "plant"}, {"controller", "controller"}, {"standby", "controller"}, {"monitor", "monitor"},
    {"console", "operator"}};

// --secure: one vendor for every service, and every identity there; throws
// CLI::ValidationError (status 2) saying why not.
void check_secure(const UpOptions& o, const std::map<std::string, std::string>& vendor) {
  for (const auto& [service, v] : vendor) {
    if (service != "standby" && v != vendor.at("plant")) {
      throw CLI::ValidationError(
          "--secure", "mixed DDS vendors cannot be secured: Fast DDS 2.9.1 and Cyclone DDS 0.10 fail the "
                      "authentication handshake whenever Fast DDS begins it (Cyclone cannot read its Diffie-Hellman "
                      "key; docs/security.md, across vendors). Give one vendor: --dds fastdds or --dds cyclonedds");
    }
  }
  for (const auto& [service, identity] : kIdentity) {
    try {
      bus::security_files(o.secure_dir + "/" + identity);
    } catch (const bus::BusError& e) {
      throw CLI::ValidationError("--secure", e.what());
    }
  }
}

// The standby controller's vendor: the other one, so that a vendor's fault
// does not take both controllers.
std::string other_vendor(const std::string& vendor) {
  return bus::to_string(*bus::parse_vendor(vendor) == bus::Vendor::fastdds ? bus::Vendor::cyclonedds
                                                                            : bus::Vendor::fastdds);
}

// "fastdds" for all, or "plant=fastdds,controller=cyclonedds,..." (the
// services not named take fastdds).
std::map<std::string, std::string> vendors_of(const std::string& spec) {
  std::map<std::string, std::string> v;
  for (const std::string& s : kServices) v[s] = bus::to_string(bus::kDefaultVendor);
  if (spec.find('=') == std::string::npos) {
    if (!bus::parse_vendor(spec)) throw config::ConfigError("--dds: unknown vendor '" + spec + "'");
    for (auto& [s, vendor] : v) vendor = spec;
    return v;
  }
  std::size_t start = 0;
  while (start <= spec.size()) {
    const std::size_t end = std::min(spec.find(',', start), spec.size());
    const std::string item = spec.substr(start, end - start);
    const std::size_t eq = item.find('=');
    const std::string service = item.substr(0, eq), vendor = eq == std::string::npos ? "" : item.substr(eq + 1);
    if (v.count(service) == 0) throw config::ConfigError("--dds: unknown service '" + service + "' in '" + spec + "'");
    if (!bus::parse_vendor(vendor)) {
      throw config::ConfigError("--dds: unknown vendor '" + vendor + "' for " + service);
    }
    v[service] = vendor;
    start = end + 1;
  }
  return v;
}

// A service up started: its merged stdout and stderr piped to up, which
// prints each line with the service's name.
struct Child {
  std::string name;
  ChildProcess process;
  bool reported = false;  // its end has been said
};

void print_lines(Child& c) {
  while (const auto line = c.process.buffered_line()) std::printf("[%s] %s\n", c.name.c_str(), line->c_str());
  std::fflush(stdout);
}

// Reads what the children printed for up to `timeout`; reaps those that ended.
void pump(std::vector<Child>& children, std::chrono::milliseconds timeout) {
  std::vector<pollfd> fds;
  for (const Child& c : children) {
    if (c.process.output_fd() >= 0) fds.push_back({c.process.output_fd(), POLLIN, 0});
  }
  if (!fds.empty() && ::poll(fds.data(), fds.size(), static_cast<int>(timeout.count())) > 0) {
    for (const pollfd& p : fds) {
      if ((p.revents & (POLLIN | POLLHUP)) == 0) continue;
      for (Child& c : children) {
        if (c.process.output_fd() != p.fd) continue;
        c.process.read_available();
        print_lines(c);
      }
    }
  } else if (fds.empty()) {
    ::usleep(static_cast<useconds_t>(timeout.count() * 1000));
  }
  for (Child& c : children) {
    if (c.process.running() && c.process.poll_exit()) {
      // What it printed last, a line without its newline included.
      const std::string rest = c.process.drain_output();
      for (std::size_t from = 0; from < rest.size();) {
        const std::size_t nl = std::min(rest.find('\n', from), rest.size());
        std::printf("[%s] %.*s\n", c.name.c_str(), static_cast<int>(nl - from), rest.data() + from);
        from = nl + 1;
      }
      std::fflush(stdout);
    }
  }
}

std::string how_it_ended(const Child& c, bool stopped_by_us) {
  if (c.process.running()) return "still running";
  const int status = *c.process.raw_status();
  if (WIFEXITED(status)) return "exited with status " + std::to_string(WEXITSTATUS(status));
  const int sig = WTERMSIG(status);
  std::string s = std::string("ended by signal ") + std::to_string(sig) + " (" + strsignal(sig) + ")";
  if (stopped_by_us && sig == SIGTERM) s += ", as asked";
  return s;
}

// Each service's command line: on its vendor and the run's domain, with its
// identity when secure.
std::map<std::string, std::vector<std::string>> service_commands(const UpOptions& o,
                                                                 const std::map<std::string, std::string>& vendor,
                                                                 const std::string& exe) {
  const std::string domain = std::to_string(o.domain);
  auto common = [&](const std::string& service, std::vector<std::string> args) {
    args.insert(args.begin(), {exe, service == "standby" ? "controller" : service});
    args.insert(args.end(), {"--dds", vendor.at(service), "--domain", domain});
    if (!o.secure_dir.empty()) args.insert(args.end(), {"--secure", o.secure_dir + "/" + kIdentity.at(service)});
    return args;
  };
  return {
      // A new run of the whole system: the journal keeps the last run's
      // alarms, but they are not this run's to take up.
      {"monitor", common("monitor", {"--journal", o.run_dir + "/monitor-alarms.jsonl", "--report",
                                     o.run_dir + "/monitor-report.json", "--no-recover"})},
      {"console", common("console", {"--port", std::to_string(o.port)})},
      {"controller", common("controller", {"--law", o.law})},
      {"standby", common("standby", {"--law", o.law, "--name", "standby", "--strength", "50"})},
      // The plant starts once every controller is matched, so that the
      // strongest is in command from the first sample on.
      {"plant", common("plant", {"--scenario", o.scenario, "--turbines", std::to_string(o.turbines), "--speed",
                                 std::to_string(o.speed), "--await-controllers", "--wait-for-controllers",
                                 o.standby ? "2" : "1", "--report", o.run_dir + "/plant-report.json"})},
  };
}

// SIGTERM to every service, 5 s to end, then SIGKILL; true if each ended
// cleanly (status 0, or the SIGTERM it was sent).
bool stop_all(std::vector<Child>& children) {
  std::printf("[up] stopping\n");
  for (const Child& c : children) c.process.signal(SIGTERM);
  const auto deadline = Clock::now() + std::chrono::seconds(5);
  while (Clock::now() < deadline && std::any_of(children.begin(), children.end(), [](const Child& c) {
           return c.process.running() || c.process.output_fd() >= 0;
         })) {
    pump(children, std::chrono::milliseconds(100));
  }
  bool clean = true;
  for (Child& c : children) {
    if (c.process.running()) {
      c.process.signal(SIGKILL);
      c.process.wait();
      std::printf("[up] %s did not stop within 5 s: killed\n", c.name.c_str());
      clean = false;
      continue;
    }
    const int status = *c.process.raw_status();
    const bool ok = (WIFEXITED(status) && WEXITSTATUS(status) == 0) ||
                    (WIFSIGNALED(status) && WTERMSIG(status) == SIGTERM);
    clean = clean && ok;
    std::printf("[up] %s %s\n", c.name.c_str(), how_it_ended(c, true).c_str());
  }
  std::fflush(stdout);
  return clean;
}

int run(const UpOptions& o) {
  std::map<std::string, std::string> vendor = vendors_of(o.dds);
  // Secure, the standby shares the primary's vendor: mixed vendors cannot be secured.
  vendor["standby"] = o.secure_dir.empty() ? other_vendor(vendor.at("controller")) : vendor.at("controller");
  if (!o.secure_dir.empty()) check_secure(o, vendor);
  char self[4096];
  const ssize_t n = ::readlink("/proc/self/exe", self, sizeof self - 1);
  if (n <= 0) throw std::runtime_error("cannot find this executable (/proc/self/exe)");
  const std::string exe(self, static_cast<std::size_t>(n));
  std::filesystem::create_directories(o.run_dir);

  const auto commands = service_commands(o, vendor, exe);
  std::vector<std::string> order{"monitor", "console", "controller", "plant"};
  if (o.standby) order.insert(order.begin() + 3, "standby");
  std::vector<Child> children;
  children.reserve(order.size());
  // The plant last, so that its first samples are answered and watched.
  for (const std::string& name : order) {
    std::printf("[up] starting %s on %s%s\n", name.c_str(), vendor.at(name).c_str(),
                o.secure_dir.empty() ? "" : (", secure as " + kIdentity.at(name)).c_str());
    children.push_back({name, ChildProcess(commands.at(name), {ChildOptions::Output::pipe_both, "", {}, false})});
    pump(children, std::chrono::milliseconds(300));
  }
  std::printf("[up] console: http://127.0.0.1:%d/  (Ctrl-C stops everything)\n", o.port);
  std::fflush(stdout);

  const auto started = Clock::now();
  while (!stop_requested() &&
         (o.duration_s <= 0 || Clock::now() - started < std::chrono::duration<double>(o.duration_s))) {
    pump(children, std::chrono::milliseconds(100));
    for (Child& c : children) {
      if (!c.process.running() && !c.reported) {
        std::printf("[up] %s %s; not restarted\n", c.name.c_str(), how_it_ended(c, false).c_str());
        c.reported = true;
      }
    }
    if (std::none_of(children.begin(), children.end(), [](const Child& c) { return c.process.running(); })) break;
  }

  return stop_all(children) ? 0 : 1;
}

}  // namespace

void add_up_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<UpOptions>();
  CLI::App* cmd = app.add_subcommand("up", "Start plant, controller, monitor and console on this machine");
  cmd->add_option("--dds", o->dds,
                  "One vendor for all, or each: plant=fastdds,controller=cyclonedds,monitor=cyclonedds,console=fastdds")
      ->capture_default_str();
  cmd->add_option("--domain", o->domain, "DDS domain")->check(CLI::Range(0, bus::kMaxDomainId))->capture_default_str();
  cmd->add_option("--scenario", o->scenario, "Scenario file")->capture_default_str();
  cmd->add_option("--turbines", o->turbines, "Turbines simulated")->check(CLI::Range(1, 64))->capture_default_str();
  cmd->add_option("--law", o->law, "Pitch law")->check(CLI::IsMember(control::law_names()))->capture_default_str();
  cmd->add_option("--port", o->port, "The console's port on 127.0.0.1")->check(CLI::Range(1, 65535))
      ->capture_default_str();
  cmd->add_option("--speed", o->speed, "Simulation speed (1: real time)")->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--duration", o->duration_s, "Wall-clock seconds to run (0: until Ctrl-C)");
  cmd->add_option("--run-dir", o->run_dir, "Where the monitor's journal and report, and the plant's report, go")->capture_default_str();
  cmd->add_flag("--standby", o->standby,
                "Also start a standby controller on the other vendor (strength 50, the primary's 100): hot standby");
  cmd->add_option("--secure", o->secure_dir,
                  "DDS Security: DIR/plant, DIR/controller, DIR/monitor, DIR/operator (the console) from "
                  "scripts/make-security; one vendor only, the standby on it too");
  cmd->callback([o, &exit_code] { exit_code = run(*o); });
}

}  // namespace windpitch::services
