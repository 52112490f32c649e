#pragma once
// A windpitch pitch law behind the DISCON interface: what the library's
// DISCON entry point (discon_entry.cpp) holds between the host's first and
// last calls. The first call reads the input file and makes the law; every
// call then turns the swap array's measurements into a ControllerInput,
// steps the law behind GuardedLaw's checks and writes the demands back.
// Nothing allocates after the first call.

#include <cstddef>
#include <cstdio>
#include <memory>
#include <string>

#include "windpitch/control/guarded_law.hpp"
#include "windpitch/control/pitch_law.hpp"
#include "windpitch/discon/bus_bridge.hpp"
#include "windpitch/discon/discon_settings.hpp"
#include "windpitch/discon/swap_array.hpp"
#include "windpitch/plant/setup.hpp"
#include "windpitch/plant/turbine.hpp"

namespace windpitch::discon {

class DisconController {
 public:
  // The host's accINFILE and avcOUTNAME. Throws config::ConfigError (file
  // and key) or std::runtime_error.
  DisconController(const std::string& infile, const std::string& outname);
  ~DisconController();
  DisconController(const DisconController&) = delete;
  DisconController& operator=(const DisconController&) = delete;

  // One host call (status 0 or 1): reads `swap`, writes the demands into
  // it. Returns aviFAIL; `message` (capacity bytes) says why when not 0.
  int step(float* swap, char* message, std::size_t capacity);

  const DisconSettings& settings() const { return settings_; }

 private:
  int check_host(const float* swap, char* message, std::size_t capacity) const;
  // The demands of the law here, or of the controller service (bridge);
  // returns aviFAIL.
  int law_demand(const control::ControllerInput& in, std::array<double, 3>& demand, char* message,
                 std::size_t capacity);
  int bridge_demand(const control::ControllerInput& in, std::array<double, 3>& demand, char* message,
                    std::size_t capacity);
  void write_signals(const float* swap, const char* status, const control::ControllerOutput& out);

  DisconSettings settings_;
  plant::TurbineConfig turbine_;
  std::unique_ptr<control::PitchLaw> law_;
  std::unique_ptr<control::GuardedLaw> guard_;
  plant::ReferenceLimits reference_limits_;
  plant::SupervisionSettings supervision_;
  std::array<double, 3> last_demand_{};   // what the host was last told [rad]
  bool has_demand_ = false;
  std::unique_ptr<BusBridge> bridge_;     // made at the first call, from its pitch
  Exchange reported_exchange_ = Exchange::answered;  // the last exchange a warning named
  std::uint64_t held_since_ = 0;          // samples held when the current run of them began
  double sample_time_s_ = 0;
  bool partial_load_ = false;             // the converter's region switch (torque demand)
  control::LawStatus reported_ = control::LawStatus::ok;  // the last status a warning named
  std::FILE* signals_ = nullptr;
};

}  // namespace windpitch::discon
