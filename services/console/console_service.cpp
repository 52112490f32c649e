// windpitch console: the live monitoring console. Its own DDS participant
// gathers every turbine's state, the alarms and the services on the domain;
// a web server on 127.0.0.1 serves the page (services/console/web, nothing
// from the internet), pushes the state to it twenty times a second (server-
// sent events), and takes acknowledgements and fault orders. The same data
// is under /api for scripts.

#include <httplib.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>

#include "../common/bus_options.hpp"
#include "../common/fault_messages.hpp"
#include "../common/sample_json.hpp"
#include "../common/service_status.hpp"
#include "../common/shutdown.hpp"
#include "../common/subcommands.hpp"
#include "../common/wall_clock.hpp"

namespace windpitch::services {
namespace {

using Clock = std::chrono::steady_clock;
using nlohmann::json;

struct ConsoleOptions {
  BusOptions bus;
  std::string address = "127.0.0.1";
  int port = 8080;
  std::string name = "console";
  double duration_s = 0;
};

std::string web_dir() {
  const char* dir = std::getenv("WINDPITCH_CONSOLE_WEB");
  return dir != nullptr ? dir : WINDPITCH_CONSOLE_WEB;
}

struct TurbineView {
  msg::PlantTruth truth{};
  msg::ControllerState controller{};
  msg::MonitorReport report{};
  bool has_truth = false, has_controller = false, has_report = false;
};

struct ServiceView {
  msg::ServiceStatus status{};
  Clock::time_point seen;
};

// What the DDS side knows; the web side reads it under the mutex.
class ConsoleState {
 public:
  template <class F>
  void update(F&& f) {
    const std::lock_guard<std::mutex> lock(mutex_);
    f(*this);
  }

  // Every turbine's state, or only that of `only` (0: all), with its alarms.
  json snapshot(std::uint32_t only = 0) {
    const std::lock_guard<std::mutex> lock(mutex_);
    const Clock::time_point now = Clock::now();
    json turbines = json::array();
    json known = json::array();
    for (const auto& [id, t] : turbines_) {
      known.push_back(id);
      if (only != 0 && id != only) continue;
      json v = {{"turbine_id", id}};
      if (t.has_truth) v["truth"] = to_json(t.truth);
      if (t.has_controller) v["controller"] = to_json(t.controller);
      if (t.has_report) v["report"] = to_json(t.report);
      turbines.push_back(v);
    }
    json alarms = json::array();
    for (const auto& [key, a] : alarms_) {
      if (only == 0 || a.turbine_id == only) alarms.push_back(to_json(a));
    }
    json services = json::array();
    for (const auto& [name, s] : services_) {
      json v = to_json(s.status);
      v["seconds_since_seen"] = std::chrono::duration<double>(now - s.seen).count();
      v["alive"] = now - s.seen < std::chrono::seconds(3);
      services.push_back(v);
    }
    return {{"turbines", turbines}, {"alarms", alarms},         {"services", services},
            {"known_turbines", known}, {"updates", updates_}};
  }

  std::map<std::uint32_t, TurbineView> turbines_;
  std::map<std::pair<std::uint32_t, int>, msg::Alarm> alarms_;
  std::map<std::string, ServiceView> services_;
  std::uint64_t updates_ = 0;

 private:
  std::mutex mutex_;
};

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
        status_(*participant_, o.name, msg::ServiceRole::ROLE_CONSOLE, msg::ControlLaw::LAW_NONE) {
    if (!std::filesystem::exists(web_dir() + "/index.html")) {
      throw std::runtime_error("the console's page is not in " + web_dir() + " (set WINDPITCH_CONSOLE_WEB)");
    }
    routes();
  }

  int run() {
    if (!server_.bind_to_port(options_.address, options_.port)) {
      std::fprintf(stderr, "windpitch console: cannot listen on %s:%d (in use?)\n", options_.address.c_str(),
                   options_.port);
      return 3;
    }
    std::thread web([this] { server_.listen_after_bind(); });
    std::fprintf(stderr, "windpitch console: http://%s:%d/ (%s domain %d)\n", options_.address.c_str(), options_.port,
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
    const std::string text = req.get_param_value("turbine");
    const bool digits = !text.empty() && text.size() <= 10 &&
                        text.find_first_not_of("0123456789") == std::string::npos;
    const unsigned long long id = digits ? std::stoull(text) : 0;
    if (id == 0 || id > UINT32_MAX) {
      reply_error(res, 400, "turbine must be a turbine id (1 to 4294967295), got '" + text + "'");
      return false;
    }
    only = static_cast<std::uint32_t>(id);
    return true;
  }

  void routes() {
    server_.set_mount_point("/", web_dir());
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
    try {
      const json body = json::parse(req.body);
      msg::AlarmAck a{};
      a.turbine_id = body.at("turbine_id").get<std::uint32_t>();
      const auto kind = msg::enum_from_name<msg::AlarmKind>(body.at("kind").get<std::string>());
      if (!kind) return reply_error(res, 400, "unknown alarm kind");
      a.kind = *kind;
      a.alarm_id = body.at("alarm_id").get<std::uint64_t>();
      a.acknowledged_by.assign(body.value("by", std::string("console")));
      a.wall_time_ns = wall_time_ns();
      if (!acks_.write(a)) return reply_error(res, 503, "the acknowledgement could not be sent");
      res.set_content(json{{"sent", true}}.dump(), "application/json");
    } catch (const json::exception& e) {
      reply_error(res, 400, std::string("expected {turbine_id, kind, alarm_id}: ") + e.what());
    }
  }

  void inject(const httplib::Request& req, httplib::Response& res) {
    try {
      const json body = json::parse(req.body);
      const auto kind = msg::enum_from_name<msg::FaultKind>(body.at("kind").get<std::string>());
      if (!kind) return reply_error(res, 400, "unknown fault kind");
      msg::FaultCommand c = fault_command(body.at("turbine_id").get<std::uint32_t>(), *kind, body.value("clear", false));
      c.command_id = ++commands_;
      c.duration_s = body.value("duration_s", 0.0);
      c.blade_mask = body.value("blade_mask", 0u);
      c.pitch_bias_rad = body.value("pitch_bias_rad", c.pitch_bias_rad);
      c.pitch_effectiveness = body.value("pitch_effectiveness", c.pitch_effectiveness);
      c.alpha_f1 = body.value("alpha_f1", c.alpha_f1);
      c.alpha_f2 = body.value("alpha_f2", c.alpha_f2);
      c.aero_torque_scale = body.value("aero_torque_scale", c.aero_torque_scale);
      c.drivetrain_efficiency = body.value("drivetrain_efficiency", c.drivetrain_efficiency);
      if (!(c.duration_s >= 0)) return reply_error(res, 400, "duration_s must not be negative");
      if (!c.clear) plant::check_fault(to_fault(c));  // the plant's own rule, checked before sending
      c.issued_by.assign(body.value("by", std::string("console")));
      if (faults_.status().matched_readers == 0) return reply_error(res, 503, "no plant is listening");
      if (!faults_.write(c)) return reply_error(res, 503, "the order could not be sent");
      res.set_content(json{{"sent", true}, {"command_id", c.command_id}}.dump(), "application/json");
    } catch (const json::exception& e) {
      reply_error(res, 400, std::string("expected {turbine_id, kind, ...}: ") + e.what());
    } catch (const std::invalid_argument& e) {
      reply_error(res, 400, e.what());
    }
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
  cmd->add_option("--address", o->address, "Address to listen on (keep it on loopback)")->capture_default_str();
  cmd->add_option("--duration", o->duration_s, "Wall-clock seconds to run (0: until Ctrl-C)");
  cmd->add_option("--name", o->name, "Service name (unique on the domain)")->capture_default_str();
  o->bus.add_to(*cmd);
  cmd->callback([o, &exit_code] { exit_code = ConsoleService(*o).run(); });
}

}  // namespace windpitch::services
