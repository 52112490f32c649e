// interop_peer: one side of a cross-vendor check, run as its own process.
//
//   interop_peer write TOPIC VENDOR DOMAIN [--once]
//     writes the topic's distinct sample every 20 ms (with --once: once, then
//     prints "written" and stays alive so a late reader can join);
//   interop_peer read TOPIC VENDOR DOMAIN TIMEOUT_S
//     exits 0 when it receives a sample equal to the distinct sample,
//     1 when it receives a different one (both printed as JSON), 2 on timeout.

#include <chrono>
#include <cstdlib>
#include <iostream>
#include <string>
#include <thread>

#include "../common/distinct_sample.hpp"
#include "common/sample_json.hpp"
#include "common/shutdown.hpp"
#include "windpitch/bus/participant.hpp"

namespace {

using namespace windpitch;

template <class T>
int write(bus::Participant& participant, bool once) {
  auto writer = participant.create_writer<T>();
  const T sample = test::distinct_sample<T>();
  if (once) {
    if (!writer.write(sample)) return 1;
    std::cout << "written" << std::endl;
  }
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (!services::stop_requested() && std::chrono::steady_clock::now() < until) {
    if (!once) writer.write(sample);
    std::this_thread::sleep_for(std::chrono::milliseconds(20));  // timed: a stream, one sample per 20 ms
  }
  return 0;
}

template <class T>
int read(bus::Participant& participant, double timeout_s) {
  auto reader = participant.create_reader<T>();
  const T expected = test::distinct_sample<T>();
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  T received{};
  while (std::chrono::steady_clock::now() < until) {
    if (!reader.wait(std::chrono::milliseconds(50))) continue;
    if (!reader.take(received)) continue;
    if (received == expected) {
      std::cout << "received " << services::to_json(received).dump() << std::endl;
      return 0;
    }
    std::cout << "expected " << services::to_json(expected).dump() << "\nreceived "
              << services::to_json(received).dump() << std::endl;
    return 1;
  }
  std::cout << "timeout: nothing received" << std::endl;
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 5) {
    std::cerr << "usage: interop_peer write|read TOPIC VENDOR DOMAIN [--once | TIMEOUT_S]\n";
    return 64;
  }
  const std::string mode = argv[1], topic = argv[2];
  const auto vendor = bus::parse_vendor(argv[3]);
  if (!vendor) {
    std::cerr << "unknown vendor " << argv[3] << "\n";
    return 64;
  }
  services::install_stop_handlers();
  bus::ParticipantConfig config{*vendor, std::atoi(argv[4]), "interop_" + mode, {}};
  auto participant = bus::Participant::create(config);
  int result = 64;
  msg::for_each_topic([&](auto tag) {
    using T = typename decltype(tag)::type;
    if (topic != msg::TopicTraits<T>::name) return;
    if (mode == "write") result = write<T>(*participant, argc > 5 && std::string(argv[5]) == "--once");
    if (mode == "read") result = read<T>(*participant, argc > 5 ? std::atof(argv[5]) : 10.0);
  });
  return result;
}
