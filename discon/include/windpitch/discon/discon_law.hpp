#pragma once
// Any DISCON controller library as a windpitch pitch law: each sample fills
// the swap array from the measurements as OpenFAST's ServoDyn does
// (BladedInterface.f90, Fill_avrSWAP), calls DISCON (status 0 the first
// time, 1 after, -1 when the law is destroyed or restarted) and applies the
// per-blade demands (records 42 to 44, ServoDyn's Ptch_Cntrl = 1). So ROSCO,
// a vendor's controller or windpitch's own library runs on the benchmark
// plant, its faults and its noise.
//
// A DISCON library keeps its state in globals, so each DisconLaw loads a
// private copy of the file (as FAST.Farm does for its turbines): laws in one
// process, a Monte-Carlo study's threads, never share a controller.

#include <array>
#include <memory>
#include <stdexcept>
#include <string>

#include "windpitch/control/pitch_law.hpp"
#include "windpitch/discon/swap_array.hpp"
#include "windpitch/turbine/parameters.hpp"

namespace windpitch::discon {

// The library failed a call (aviFAIL < 0): ServoDyn would end the
// simulation, and so does the loop that steps this law.
class DisconError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class LoadedLibrary;  // dlopen of a private copy

struct DisconLawSettings {
  std::string library;  // the DISCON shared library
  std::string infile;   // accINFILE (ServoDyn's DLL_InFile)
  std::string outname;  // avcOUTNAME (ServoDyn's RootName): where the library may write
};

class DisconLaw final : public control::PitchLaw {
 public:
  // Throws DisconError when the library cannot be loaded or has no DISCON.
  DisconLaw(const DisconLawSettings& settings, const turbine::TurbineConstants& turbine);
  ~DisconLaw() override;

  void reset(const control::ControllerInput& first) override;
  // Throws DisconError with the library's message when aviFAIL < 0.
  control::ControllerOutput step(const control::ControllerInput& input, double dt_s) override;
  const char* name() const override { return "discon"; }
  bool state_finite() const override { return true; }  // the library's state is its own

  // The message of the last call that had one (a warning), "" if none.
  const char* last_message() const { return last_message_.data(); }
  std::uint64_t warnings() const { return warnings_; }

 private:
  void call(int status);

  std::unique_ptr<LoadedLibrary> library_;
  DisconFunction discon_ = nullptr;
  std::string infile_, outname_;
  turbine::TurbineConstants turbine_;
  std::array<float, 2000> swap_{};  // ServoDyn's array is longer than the records it fills; so is this
  std::array<char, 1025> message_{}, last_message_{};
  bool running_ = false, first_call_pending_ = true;
  std::uint64_t warnings_ = 0;
};

// A law seen through a single-precision swap array: its inputs rounded to
// float as the host writes them, without the drives' echo (a DISCON host
// has none), and its demands rounded to float as the host reads them. With
// this, a built-in law and the same law behind DISCON are the same
// computation, bit for bit.
class SinglePrecisionLaw final : public control::PitchLaw {
 public:
  explicit SinglePrecisionLaw(std::unique_ptr<control::PitchLaw> law) : law_(std::move(law)) {}
  void reset(const control::ControllerInput& first) override { law_->reset(rounded(first)); }
  control::ControllerOutput step(const control::ControllerInput& input, double dt_s) override;
  const char* name() const override { return law_->name(); }
  bool state_finite() const override { return law_->state_finite(); }
  std::optional<double> virtual_control_rad_s2(double e1_rad_s, double time_s) const override {
    return law_->virtual_control_rad_s2(e1_rad_s, time_s);
  }
  static control::ControllerInput rounded(const control::ControllerInput& in);

 private:
  std::unique_ptr<control::PitchLaw> law_;
};

}  // namespace windpitch::discon
