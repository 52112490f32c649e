// json_publisher TOPIC JSON --dds V --domain D [--every-ms N] [--for-s S] [--name NAME]
// A participant of its own that writes one sample of TOPIC, given as JSON
// (the fields of `windpitch echo`'s lines; those not given are zero), again
// and again: a stranger on the bus, for the tests that check what the
// services do with what anybody may send.

#include <CLI/CLI.hpp>
#include <chrono>
#include <iostream>
#include <thread>

#include "common/bus_options.hpp"
#include "common/sample_json.hpp"
#include "common/shutdown.hpp"
#include "windpitch/bus/participant.hpp"

namespace {

using namespace windpitch;

template <class T>
int publish(const services::BusOptions& bus, const std::string& name, const nlohmann::json& fields, int every_ms,
            double for_s) {
  T sample{};
  services::from_json(fields, sample);
  auto participant = bus::Participant::create(bus.participant(name));
  auto writer = participant->create_writer<T>();
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(for_s);
  std::uint64_t written = 0;
  while (!services::stop_requested() && std::chrono::steady_clock::now() < until) {
    if (writer.write(sample) && ++written == 1) std::cout << "writing " << services::to_json(sample).dump() << std::endl;
    std::this_thread::sleep_for(std::chrono::milliseconds(every_ms));  // timed: a stream, --every-ms
  }
  std::cout << written << " written" << std::endl;
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app("Write one sample of a topic, given as JSON, again and again");
  std::string topic, text, name = "json_publisher";
  int every_ms = 100;
  double for_s = 60;
  services::BusOptions bus;
  app.add_option("TOPIC", topic)->required();
  app.add_option("JSON", text)->required();
  app.add_option("--every-ms", every_ms)->check(CLI::Range(1, 60000));
  app.add_option("--for-s", for_s);
  app.add_option("--name", name, "The participant's name (any text: a stranger names itself)");
  bus.add_to(app);
  CLI11_PARSE(app, argc, argv);
  services::install_stop_handlers();
  int result = 2;
  try {
    const nlohmann::json fields = nlohmann::json::parse(text);
    msg::for_each_topic([&](auto tag) {
      using T = typename decltype(tag)::type;
      if (topic == msg::TopicTraits<T>::name) result = publish<T>(bus, name, fields, every_ms, for_s);
    });
  } catch (const std::exception& e) {
    std::cerr << "json_publisher: " << e.what() << "\n";
    return 2;
  }
  if (result == 2) std::cerr << "json_publisher: unknown topic " << topic << "\n";
  return result;
}
