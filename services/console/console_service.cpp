// windpitch console: the live monitoring console. Its own DDS participant
// gathers every turbine's state, the alarms and the services on the domain;
// a web server on 127.0.0.1 serves the page (services/console/web, nothing
// from the internet), pushes the state to it twenty times a second (server-
// sent events), and takes acknowledgements and fault orders. The same data
// is under /api for scripts. Who may use it: console_access.hpp.

#include <httplib.h>
#include <termios.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>

#include "../common/log.hpp"
#include "../common/bus_options.hpp"
#include "../common/service_status.hpp"
#include "../common/shutdown.hpp"
#include "../common/subcommands.hpp"
#include "../common/wall_clock.hpp"
#include "console_access.hpp"
#include "console_requests.hpp"
#include "console_state.hpp"
#include "windpitch/config_path.hpp"
#include "windpitch/monitor/monitor_config.hpp"

namespace windpitch::services {
namespace {

using Clock = std::chrono::steady_clock;
using nlohmann::json;

struct ConsoleOptions {
  BusOptions bus;
  std::string address = "127.0.0.1";
  int port = 8080;
  std::string name = "console";
  std::string monitor_config = "monitor/monitor.yaml";  // the limits the page draws: the monitor's own file
  double duration_s = 0;
  std::vector<std::string> allowed_hosts;  // names it answers to besides loopback and its address
  std::string password_file;               // the operator's password hash (required off loopback)
  bool hash_password = false;              // print the hash of the password on stdin, and exit
};

// The operator's password hash from its file (its first line); exits 2
// (CLI::ValidationError) when the file is missing or not a hash.
std::string read_password_hash(const std::string& file) {
  std::ifstream in(file);
  std::string line;
  if (!in || !std::getline(in, line)) throw CLI::ValidationError("--password-file", file + ": cannot read");
  try {
    password_matches("", line);
  } catch (const std::invalid_argument& e) {
    throw CLI::ValidationError("--password-file", file + ": " + e.what() + " (make one: windpitch console --hash-password)");
  }
  return line;
}

// One line of stdin; on a terminal, asked for and not echoed.
std::string read_password_from_stdin() {
  termios before{};
  const bool terminal = ::isatty(STDIN_FILENO) == 1 && ::tcgetattr(STDIN_FILENO, &before) == 0;
  if (terminal) {
    termios quiet = before;
    quiet.c_lflag &= ~static_cast<tcflag_t>(ECHO);
    ::tcsetattr(STDIN_FILENO, TCSANOW, &quiet);
    std::fprintf(stderr, "operator's password: ");
  }
  std::string password;
  std::getline(std::cin, password);
  if (terminal) {
    ::tcsetattr(STDIN_FILENO, TCSANOW, &before);
    std::fprintf(stderr, "\n");
  }
  return password;
}

std::string web_dir() {
  const char* dir = std::getenv("WINDPITCH_CONSOLE_WEB");
  return dir != nullptr ? dir : installed_data("console", WINDPITCH_CONSOLE_WEB);
}

// Chart.js, as Debian's libjs-chart.js installs it (the page loads it from
// this console, never from the internet).
std::string read_chart_library() {
  const char* path = std::getenv("WINDPITCH_CHART_JS");
  const std::string file = path != nullptr ? path : WINDPITCH_CHART_JS;
  std::ifstream in(file, std::ios::binary);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (text.empty()) {
    throw std::runtime_error("the console's chart library is not in " + file +
                             " (apt-get install libjs-chart.js, or set WINDPITCH_CHART_JS)");
  }
  return text;
}

// GET /api/limits: the limits of the monitor's configuration file.
std::string limits_response(const std::string& monitor_config) {
  const std::string file = config_file(monitor_config);
  return limits_json(monitor::load_monitor_config(file).limits, file).dump();
}

class ConsoleService {
 public:
  explicit ConsoleService(const ConsoleOptions& o)
      : options_(o),
        participant_(bus::Participant::create(o.bus.participant(o.name))),
        truths_(participant_->create_reader<msg::PlantTruth>()),
        states_(participant_->create_reader<msg::ControllerState>()),
        reports_(participant_->create_reader<msg::MonitorReport>()),
        alarms_(participant_->create_reader<msg::Alarm>()),
        statuses_(participant_->create_reader<msg::ServiceStatus>()),
        faults_(participant_->create_writer<msg::FaultCommand>()),
        acks_(participant_->create_writer<msg::AlarmAck>()),
        status_(*participant_, o.name, msg::ServiceRole::ROLE_CONSOLE, msg::ControlLaw::LAW_NONE),
        hosts_(services::allowed_hosts(o.address, o.port, o.allowed_hosts)),
        token_(make_session_token()),
        limits_(limits_response(o.monitor_config)),
        chart_library_(read_chart_library()) {
    if (!o.password_file.empty()) password_hash_ = read_password_hash(o.password_file);
    if (!std::filesystem::exists(web_dir() + "/index.html")) {
      throw std::runtime_error("the console's page is not in " + web_dir() + " (set WINDPITCH_CONSOLE_WEB)");
    }
    routes();
  }

  int run() {
    if (!server_.bind_to_port(options_.address, options_.port)) {
      log::error("cannot listen on %s:%d (in use?)", options_.address.c_str(),
                   options_.port);
      return 3;
    }
    std::thread web([this] { server_.listen_after_bind(); });
    log::info("http://%s:%d/ (%s domain %d)", options_.address.c_str(), options_.port,
                 bus::to_string(participant_->vendor()), participant_->domain_id());
    const auto started = Clock::now();
    while (!stop_requested() &&
           (options_.duration_s <= 0 || Clock::now() - started < std::chrono::duration<double>(options_.duration_s))) {
      take_samples();
      status_.tick(0, 0, turbines_shown_);
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    stopping_ = true;
    server_.stop();
    web.join();
    return 0;
  }

 private:
  void take_samples() {
    state_.update([this](ConsoleState& s) {
      while (truths_.take(truth_)) {
        TurbineView& t = s.turbines_[truth_.turbine_id];
        t.truth = truth_;
        t.has_truth = true;
      }
      while (states_.take(controller_)) {
        TurbineView& t = s.turbines_[controller_.turbine_id];
        t.controller = controller_;
        t.has_controller = true;
      }
      while (reports_.take(report_)) {
        TurbineView& t = s.turbines_[report_.turbine_id];
        t.report = report_;
        t.has_report = true;
      }
      while (alarms_.take(alarm_)) s.alarms_[{alarm_.turbine_id, static_cast<int>(alarm_.kind)}] = alarm_;
      while (statuses_.take(service_)) s.services_[std::string(service_.service_name.view())] = {service_, Clock::now()};
      turbines_shown_ = s.turbines_.size();
      ++s.updates_;
    });
  }

  static void reply_error(httplib::Response& res, int status, const std::string& message) {
    res.status = status;
    res.set_content(json{{"error", message}}.dump(), "application/json");
  }

  // ?turbine=ID narrows a view to one turbine (a farm's page need not carry
  // every turbine); false, with a 400 sent, when ID is not a turbine id.
  static bool turbine_filter(const httplib::Request& req, httplib::Response& res, std::uint32_t& only) {
    only = 0;
    if (!req.has_param("turbine")) return true;
    const std::string refused = parse_turbine_id(req.get_param_value("turbine"), only);
    if (!refused.empty()) reply_error(res, 400, refused);
    return refused.empty();
  }

  // Every response: no inline script, nothing from another origin, never
  // framed; then the checks of console_access.hpp before any route.
  void guard_requests() {
    server_.set_default_headers({
        {"Content-Security-Policy",
         "default-src 'none'; script-src 'self'; style-src 'self'; img-src 'self'; connect-src 'self'; "
         "base-uri 'none'; form-action 'none'; frame-ancestors 'none'"},
        {"X-Content-Type-Options", "nosniff"},
        {"X-Frame-Options", "DENY"},
        {"Referrer-Policy", "no-referrer"},
        {"Cache-Control", "no-store"}});
    server_.set_pre_routing_handler([this](const httplib::Request& req, httplib::Response& res) {
      if (!password_hash_.empty() && !authorized(req.get_header_value("Authorization"))) {
        res.set_header("WWW-Authenticate", "Basic realm=\"windpitch console\", charset=\"UTF-8\"");
        reply_error(res, 401, "the operator's password is required");
        return httplib::Server::HandlerResponse::Handled;
      }
      const PostHeaders headers{req.get_header_value("Host"), req.get_header_value("Origin"),
                                req.get_header_value("Content-Type"), req.get_header_value("X-Windpitch-Token")};
      const std::string refused = refuse_request(hosts_, token_, headers, req.method != "GET" && req.method != "HEAD");
      if (refused.empty()) return httplib::Server::HandlerResponse::Unhandled;
      reply_error(res, 403, refused);
      return httplib::Server::HandlerResponse::Handled;
    });
  }

  // PBKDF2 is slow by design: a header that matched once is remembered for the run.
  bool authorized(const std::string& authorization) {
    std::lock_guard<std::mutex> lock(authorized_mutex_);
    if (!authorization.empty() && authorization == authorized_header_) return true;
    const auto password = basic_auth_password(authorization);
    if (!password || !password_matches(*password, password_hash_)) return false;
    authorized_header_ = authorization;
    return true;
  }

  void routes() {
    guard_requests();
    // The token state-changing requests carry: readable by this console's
    // own page only (no CORS header: another origin's script cannot read it).
    server_.Get("/api/session", [this](const httplib::Request&, httplib::Response& res) {
      res.set_content(json{{"token", token_}}.dump(), "application/json");
    });
    server_.set_mount_point("/", web_dir());
    server_.Get("/lib/chart.js", [this](const httplib::Request&, httplib::Response& res) {
      res.set_content(chart_library_, "text/javascript");
    });
    server_.Get("/api/limits", [this](const httplib::Request&, httplib::Response& res) {
      res.set_content(limits_, "application/json");
    });
    server_.Get("/api/state", [this](const httplib::Request& req, httplib::Response& res) {
      std::uint32_t only = 0;
      if (turbine_filter(req, res, only)) res.set_content(state_.snapshot(only).dump(), "application/json");
    });
    server_.Get("/api/alarms", [this](const httplib::Request& req, httplib::Response& res) {
      std::uint32_t only = 0;
      if (turbine_filter(req, res, only)) res.set_content(state_.snapshot(only)["alarms"].dump(), "application/json");
    });
    server_.Get("/api/services", [this](const httplib::Request&, httplib::Response& res) {
      res.set_content(state_.snapshot()["services"].dump(), "application/json");
    });
    // Server push: the state (?turbine=ID: one turbine's) every 50 ms, as
    // server-sent events.
    server_.Get("/events", [this](const httplib::Request& req, httplib::Response& res) {
      std::uint32_t only = 0;
      if (!turbine_filter(req, res, only)) return;
      res.set_header("Cache-Control", "no-cache");
      res.set_chunked_content_provider("text/event-stream", [this, only](std::size_t, httplib::DataSink& sink) {
        if (stopping_) return false;
        const std::string event = "data: " + state_.snapshot(only).dump() + "\n\n";
        if (!sink.write(event.data(), event.size())) return false;
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
        return true;
      });
    });
    server_.Post("/api/ack", [this](const httplib::Request& req, httplib::Response& res) { ack(req, res); });
    server_.Post("/api/inject", [this](const httplib::Request& req, httplib::Response& res) { inject(req, res); });
  }

  void ack(const httplib::Request& req, httplib::Response& res) {
    msg::AlarmAck a{};
    if (const std::string refused = parse_ack(req.body, a); !refused.empty()) return reply_error(res, 400, refused);
    a.wall_time_ns = wall_time_ns();
    // AlarmAck is volatile: written before a (restarted) monitor matched,
    // it would be lost while the operator is told it was sent.
    if (acks_.status().matched_readers == 0) return reply_error(res, 503, "no monitor is listening");
    if (!acks_.write(a)) return reply_error(res, 503, "the acknowledgement could not be sent");
    res.set_content(json{{"sent", true}}.dump(), "application/json");
  }

  void inject(const httplib::Request& req, httplib::Response& res) {
    msg::FaultCommand c{};
    if (const std::string refused = parse_inject(req.body, c); !refused.empty()) return reply_error(res, 400, refused);
    c.command_id = ++commands_;
    if (faults_.status().matched_readers == 0) return reply_error(res, 503, "no plant is listening");
    if (!faults_.write(c)) return reply_error(res, 503, "the order could not be sent");
    res.set_content(json{{"sent", true}, {"command_id", c.command_id}}.dump(), "application/json");
  }

  ConsoleOptions options_;
  std::unique_ptr<bus::Participant> participant_;
  bus::Reader<msg::PlantTruth> truths_;
  bus::Reader<msg::ControllerState> states_;
  bus::Reader<msg::MonitorReport> reports_;
  bus::Reader<msg::Alarm> alarms_;
  bus::Reader<msg::ServiceStatus> statuses_;
  bus::Writer<msg::FaultCommand> faults_;
  bus::Writer<msg::AlarmAck> acks_;
  StatusAnnouncer status_;
  ConsoleState state_;
  std::vector<std::string> hosts_;
  std::string token_;
  std::string limits_;         // GET /api/limits
  std::string chart_library_;  // GET /lib/chart.js
  std::string password_hash_;
  std::mutex authorized_mutex_;
  std::string authorized_header_;
  httplib::Server server_;
  std::atomic<bool> stopping_{false};
  std::uint64_t commands_ = 0;
  std::size_t turbines_shown_ = 0;
  msg::PlantTruth truth_{};
  msg::ControllerState controller_{};
  msg::MonitorReport report_{};
  msg::Alarm alarm_{};
  msg::ServiceStatus service_{};
};

}  // namespace

void add_console_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<ConsoleOptions>();
  CLI::App* cmd = app.add_subcommand("console", "The live monitoring console: a web page on 127.0.0.1");
  cmd->add_option("--port", o->port, "TCP port")->check(CLI::Range(1, 65535))->capture_default_str();
  cmd->add_option("--address", o->address, "Address to listen on (off loopback: --password-file is required)")
      ->capture_default_str();
  cmd->add_option("--allow-host", o->allowed_hosts,
                  "Another name the console answers to (NAME or NAME:PORT, e.g. a reverse proxy's); repeatable");
  cmd->add_option("--password-file", o->password_file,
                  "The operator's password hash (from --hash-password): every request must give the password");
  cmd->add_flag("--hash-password", o->hash_password, "Read a password on stdin, print its hash for --password-file");
  cmd->add_option("--duration", o->duration_s, "Wall-clock seconds to run (0: until Ctrl-C)");
  cmd->add_option("--name", o->name, "Service name (unique on the domain)")->capture_default_str();
  cmd->add_option("--monitor-config", o->monitor_config,
                  "The monitor's configuration, whose limits the charts draw (a path, or relative to config/)")
      ->capture_default_str();
  o->bus.add_to(*cmd);
  cmd->callback([o, &exit_code] {
    if (o->hash_password) {
      const std::string password = read_password_from_stdin();
      if (password.size() < 8) {
        throw CLI::ValidationError("--hash-password", "give a password of at least 8 characters on stdin");
      }
      std::cout << hash_password(password) << std::endl;
      exit_code = 0;
      return;
    }
    if (!is_loopback_address(o->address) && o->password_file.empty()) {
      throw CLI::ValidationError("--address", o->address + " is not loopback: the console then needs --password-file "
                                 "(docs/security.md: the console off this machine)");
    }
    exit_code = ConsoleService(*o).run();
  });
}

}  // namespace windpitch::services
