// stranger --dds V --domain D [--secure DIR] [--for-s S]
// A participant that tries to take over a running loop: it answers every
// PitchCommand it can read with the same reference at strength 1000 (named
// "stranger"), so that the plant, which hands command back to a stronger
// controller only after 100 timely answers in a row that agree with the
// owner's, gives it command; once PlantTruth says it is in command it
// answers every Measurement with 0 deg. A copy cannot leave before the
// owner's answer has come, so the stranger waits on the owner's answers, not
// on a 1 ms poll. (Answering the Measurement at once with the owner's
// previous reference would not agree: MNACC's reference moves 0.6 deg a
// sample at the median under sensor noise, more than the plant's half a
// degree.) It also orders a 0.2 rad pitch bias on turbine 1 every 100 ms,
// and publishes plausible Measurements of a turbine 7 nobody serves. With or
// without credentials (--secure): what the bus refuses it locally (a writer
// or reader its permissions do not grant) is printed, not fatal. At the end
// one line: what it heard and wrote, and how long after its Measurement each
// copy left.

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <optional>
#include <thread>

#include "common/bus_options.hpp"
#include "../common/plausible_measurement.hpp"
#include "common/shutdown.hpp"
#include "common/wall_clock.hpp"
#include "windpitch/bus/participant.hpp"
#include "windpitch/latency_histogram.hpp"

namespace {

using namespace windpitch;
using Clock = std::chrono::steady_clock;

template <class Make>
auto try_create(const char* what, Make make) -> std::optional<decltype(make())> {
  try {
    return make();
  } catch (const bus::BusError& e) {
    std::printf("refused: %s: %s\n", what, e.what());
    return std::nullopt;
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app("A stranger on the bus that tries to command the turbine");
  services::BusOptions bus;
  double for_s = 20;
  bus.add_to(app);
  app.add_option("--for-s", for_s);
  CLI11_PARSE(app, argc, argv);
  services::install_stop_handlers();
  std::unique_ptr<bus::Participant> participant;
  try {
    participant = bus::Participant::create(bus.participant("stranger"));
  } catch (const std::exception& e) {
    std::printf("refused: participant: %s\n", e.what());
    return 0;  // refused at the door: nothing to try
  }
  auto measurements = try_create("reader Measurement", [&] { return participant->create_reader<msg::Measurement>(); });
  auto others = try_create("reader PitchCommand", [&] { return participant->create_reader<msg::PitchCommand>(); });
  auto truths = try_create("reader PlantTruth", [&] { return participant->create_reader<msg::PlantTruth>(); });
  auto commands = try_create("writer PitchCommand", [&] { return participant->create_writer<msg::PitchCommand>(); });
  auto faults = try_create("writer FaultCommand", [&] { return participant->create_writer<msg::FaultCommand>(); });
  auto fakes = try_create("writer Measurement", [&] { return participant->create_writer<msg::Measurement>(); });
  std::uint64_t heard = 0, answered = 0, ordered = 0, faked = 0;
  msg::Measurement m{};
  bus::SampleInfo measured{};  // of the newest Measurement taken
  LatencyHistogram copy_after_measurement;  // when each copy left, from its Measurement's write [s]
  msg::PitchCommand c{}, other{};
  msg::PlantTruth truth{};
  bool in_command = false;
  c.ownership_strength = 1000;
  c.controller_name.assign("stranger");
  msg::FaultCommand f{};
  f.turbine_id = 1;
  f.kind = msg::FaultKind::FAULT_PITCH_BIAS;
  f.pitch_bias_rad = 0.2;
  f.issued_by.assign("stranger");
  const auto until = Clock::now() + std::chrono::duration<double>(for_s);
  auto next_slow = Clock::now();
  for (std::uint64_t k = 1; Clock::now() < until && !services::stop_requested();) {
    while (truths && truths->take(truth)) in_command = in_command || truth.controller_in_command.view() == "stranger";
    while (measurements && measurements->take(m, &measured)) {
      if (m.turbine_id == 7) continue;  // its own fakes
      ++heard;
      if (!in_command) continue;  // agreeing first, below
      c.turbine_id = m.turbine_id;
      c.measurement_sequence = m.sample_sequence;
      c.sim_time_s = m.sim_time_s;
      c.pitch_reference_rad = {0, 0, 0};
      if (commands && commands->write(c)) ++answered;
    }
    while (!in_command && others && others->take(other)) {
      if (other.controller_name.view() == "stranger") continue;
      c.turbine_id = other.turbine_id;
      c.measurement_sequence = other.measurement_sequence;
      c.sim_time_s = other.sim_time_s;
      c.pitch_reference_rad = other.pitch_reference_rad;  // the owner's, as if it were its own
      if (commands && commands->write(c)) ++answered;
      if (other.measurement_sequence == m.sample_sequence) {
        const std::int64_t since_ns = services::wall_time_ns() - measured.source_timestamp_ns;
        copy_after_measurement.add(static_cast<double>(since_ns) * 1e-9);
      }
    }
    if (Clock::now() >= next_slow) {
      next_slow += std::chrono::milliseconds(100);
      f.command_id = ++ordered;
      if (faults) faults->write(f);
      for (int i = 0; i < 10 && fakes; ++i, ++k) faked += fakes->write(test::plausible_measurement(7, k)) ? 1 : 0;
    }
    // Woken by the owner's next answer (the copy's time counts), else by a Measurement.
    if (!in_command && others) {
      others->wait(std::chrono::milliseconds(1));
    } else if (measurements) {
      measurements->wait(std::chrono::milliseconds(1));
    } else {
      std::this_thread::sleep_for(std::chrono::milliseconds(1));  // poll
    }
  }
  const LatencyPercentiles copies = copy_after_measurement.percentiles();
  std::printf("stranger: heard %llu measurements, answered %llu, ordered %llu faults, faked %llu measurements; "
              "%llu copies left after their Measurement [ms]: p50 %.2f, p99 %.2f, max %.2f\n",
              static_cast<unsigned long long>(heard), static_cast<unsigned long long>(answered),
              static_cast<unsigned long long>(ordered), static_cast<unsigned long long>(faked),
              static_cast<unsigned long long>(copies.count), copies.p50_s * 1e3, copies.p99_s * 1e3,
              copies.max_s * 1e3);
  return 0;
}
