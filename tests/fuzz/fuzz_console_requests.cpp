// libFuzzer: any bytes as the body of the console's POST /api/ack and
// /api/inject and as ?turbine=. Each is refused with a reason or parsed
// whole; what is accepted is within its ranges. A crash, undefined behaviour
// or an accepted request out of range is a bug.

#include <cstdint>
#include <cstdlib>
#include <string>

#include "console/console_requests.hpp"
#include "windpitch/msg/enum_names.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace windpitch;
  const std::string text(reinterpret_cast<const char*>(data), size);
  msg::AlarmAck ack{};
  if (services::parse_ack(text, ack).empty()) {
    if (ack.turbine_id == 0 || msg::enum_name(ack.kind) == nullptr) std::abort();
  }
  msg::FaultCommand order{};
  if (services::parse_inject(text, order).empty()) {
    if (order.turbine_id == 0 || !(order.duration_s >= 0) || msg::enum_name(order.kind) == nullptr) std::abort();
  }
  std::uint32_t id = 0;
  if (services::parse_turbine_id(text, id).empty() && id == 0) std::abort();
  return 0;
}
