// scripted_controller VENDOR DOMAIN TURBINES SAMPLES OUT: answers every
// Measurement with the scripted reference (script.hpp) and writes each
// measurement it got to OUT as hex floats (exact), one line per sample:
//   turbine sequence time rotor_speed generator_speed pitch0 pitch1 pitch2 torque power wind
// Stops after SAMPLES measurements of each of TURBINES turbines.

#include <cstdio>
#include <cstdlib>
#include <map>

#include "common/shutdown.hpp"
#include "script.hpp"
#include "windpitch/bus/participant.hpp"

int main(int argc, char** argv) {
  using namespace windpitch;
  if (argc != 6) {
    std::fprintf(stderr, "usage: scripted_controller VENDOR DOMAIN TURBINES SAMPLES OUT\n");
    return 64;
  }
  services::install_stop_handlers();
  const auto vendor = bus::parse_vendor(argv[1]);
  if (!vendor) return 64;
  auto participant = bus::Participant::create({*vendor, std::atoi(argv[2]), "scripted_controller", {}});
  auto measurements = participant->create_reader<msg::Measurement>();
  auto commands = participant->create_writer<msg::PitchCommand>();
  const long turbines = std::atol(argv[3]), samples = std::atol(argv[4]);
  std::FILE* out = std::fopen(argv[5], "w");
  if (out == nullptr) return 1;
  msg::Measurement m{};
  msg::PitchCommand c{};
  c.law = msg::ControlLaw::LAW_SCRIPTED;
  c.vendor = *vendor == bus::Vendor::fastdds ? msg::DdsVendor::VENDOR_FASTDDS : msg::DdsVendor::VENDOR_CYCLONEDDS;
  c.controller_name.assign("scripted");
  long received = 0;
  std::map<std::uint32_t, std::uint64_t> last_sequence;  // a repeated measurement is answered, not recorded again
  while (received < turbines * samples && !services::stop_requested()) {
    if (!measurements.wait(std::chrono::milliseconds(100))) continue;
    while (measurements.take(m)) {
      c.turbine_id = m.turbine_id;
      c.measurement_sequence = m.sample_sequence;
      c.sim_time_s = m.sim_time_s;
      c.pitch_reference_rad = test::scripted_reference(m.rotor_speed_rad_s);
      commands.write(c);
      const auto seen = last_sequence.find(m.turbine_id);
      if (seen != last_sequence.end() && seen->second == m.sample_sequence && received > 0) continue;
      last_sequence[m.turbine_id] = m.sample_sequence;
      std::fprintf(out, "%u %llu %a %a %a %a %a %a %a %a %a\n", m.turbine_id,
                   static_cast<unsigned long long>(m.sample_sequence), m.sim_time_s, m.rotor_speed_rad_s,
                   m.generator_speed_rad_s, m.pitch_rad[0], m.pitch_rad[1], m.pitch_rad[2], m.generator_torque_nm,
                   m.electrical_power_w, m.wind_speed_m_s);
      ++received;
    }
  }
  std::fclose(out);
  return received == turbines * samples ? 0 : 1;
}
