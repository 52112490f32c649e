// The library's one exported symbol: DISCON, as ServoDyn's BladedInterface
// and Bladed call it. It holds one controller from the first call (status 0)
// to the last (-1), and lets no exception out: every failure is aviFAIL = -1
// with the reason in avcMSG, never an abort of the host.

#include <cmath>
#include <cstdio>
#include <cstring>
#include <exception>
#include <memory>
#include <string>

#include "windpitch/discon/discon_controller.hpp"
#include "windpitch/discon/swap_array.hpp"

namespace {

std::unique_ptr<windpitch::discon::DisconController> g_controller;

// A host's string argument of `length` characters, its NUL included.
std::string host_text(const char* text, long length) {
  if (text == nullptr || length <= 0) return {};
  return std::string(text, strnlen(text, static_cast<std::size_t>(length)));
}

}  // namespace

extern "C" __attribute__((visibility("default"))) void DISCON(float* avrSWAP, int* aviFAIL, const char* accINFILE,
                                                              const char* avcOUTNAME, char* avcMSG) {
  using namespace windpitch::discon;
  const long capacity_records = std::lround(at(avrSWAP, record::message_capacity));
  const std::size_t capacity = avcMSG != nullptr && capacity_records > 0 ? static_cast<std::size_t>(capacity_records) : 0;
  if (capacity > 0) avcMSG[0] = '\0';
  *aviFAIL = kCallOk;
  try {
    const long status = std::lround(at(avrSWAP, record::status));
    if (status == kStatusLastCall) {
      g_controller.reset();  // closes the signals file
      return;
    }
    if (status == kStatusFirstCall) {
      g_controller.reset();
      g_controller = std::make_unique<DisconController>(
          host_text(accINFILE, std::lround(at(avrSWAP, record::infile_length))),
          host_text(avcOUTNAME, std::lround(at(avrSWAP, record::outname_length))));
    } else if (status != kStatusStep) {
      std::snprintf(avcMSG, capacity, "windpitch DISCON: status avrSWAP(1) = %ld is not supported (0, 1 or -1)", status);
      *aviFAIL = kCallFailed;
      return;
    }
    if (!g_controller) {
      std::snprintf(avcMSG, capacity, "windpitch DISCON: a step (status 1) before a first call (status 0) that succeeded");
      *aviFAIL = kCallFailed;
      return;
    }
    *aviFAIL = g_controller->step(avrSWAP, avcMSG, capacity);
  } catch (const std::exception& e) {
    g_controller.reset();
    std::snprintf(avcMSG, capacity, "windpitch DISCON: %s", e.what());
    *aviFAIL = kCallFailed;
  }
}
