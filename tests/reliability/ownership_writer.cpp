// ownership_writer VENDOR DOMAIN STRENGTH NAME: writes a PitchCommand for
// turbine 1 every 10 ms, with the vendors' EXCLUSIVE ownership at STRENGTH,
// until killed (the probe of vendor_ownership_test).

#include <cstdlib>
#include <thread>

#include "common/shutdown.hpp"
#include "ownership_qos.hpp"

int main(int argc, char** argv) {
  using namespace windpitch;
  if (argc != 5) return 64;
  services::install_stop_handlers();
  const auto vendor = bus::parse_vendor(argv[1]);
  if (!vendor) return 64;
  auto participant = bus::Participant::create({*vendor, std::atoi(argv[2]), argv[4], {}});
  const bus::TopicDescriptor& topic = msg::TopicTraits<msg::PitchCommand>::descriptor();
  bus::Writer<msg::PitchCommand> writer(
      participant->create_raw_writer(topic, test::exclusive_command_qos(), {std::atoi(argv[3])}));
  msg::PitchCommand c{};
  c.turbine_id = 1;
  c.controller_name.assign(argv[4]);
  c.ownership_strength = std::atoi(argv[3]);
  auto next = std::chrono::steady_clock::now();
  while (!services::stop_requested()) {
    ++c.measurement_sequence;
    writer.write(c);
    next += std::chrono::milliseconds(10);
    std::this_thread::sleep_until(next);
  }
  return 0;
}
