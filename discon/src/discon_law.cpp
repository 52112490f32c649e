#include "windpitch/discon/discon_law.hpp"

#include <dlfcn.h>
#include <unistd.h>

#include <cctype>
#include <cstdio>
#include <cstring>
#include <fstream>

namespace windpitch::discon {

class LoadedLibrary {
 public:
  explicit LoadedLibrary(const std::string& path) {
    std::ifstream source(path, std::ios::binary);
    if (!source) throw DisconError("cannot read the DISCON library " + path);
    // A private copy: dlopen of one file twice gives one copy of its globals.
    char copy[] = "/tmp/windpitch-discon-XXXXXX";
    const int fd = mkstemp(copy);
    if (fd < 0) throw DisconError("cannot make a private copy of " + path + " in /tmp");
    close(fd);
    {
      std::ofstream target(copy, std::ios::binary | std::ios::trunc);
      target << source.rdbuf();
      if (!target.flush()) {
        unlink(copy);
        throw DisconError("cannot make a private copy of " + path + " in /tmp");
      }
    }
    handle_ = dlopen(copy, RTLD_NOW | RTLD_LOCAL);
    unlink(copy);  // the mapping stays; the file need not
    if (handle_ == nullptr) throw DisconError("cannot load the DISCON library " + path + ": " + dlerror());
    function_ = reinterpret_cast<DisconFunction>(dlsym(handle_, "DISCON"));
    if (function_ == nullptr) {
      dlclose(handle_);
      throw DisconError(path + " has no DISCON function: not a Bladed-style controller library");
    }
  }
  ~LoadedLibrary() { dlclose(handle_); }
  LoadedLibrary(const LoadedLibrary&) = delete;
  LoadedLibrary& operator=(const LoadedLibrary&) = delete;
  DisconFunction function() const { return function_; }

 private:
  void* handle_ = nullptr;
  DisconFunction function_ = nullptr;
};

DisconLaw::DisconLaw(const DisconLawSettings& settings, const turbine::TurbineConstants& turbine)
    : library_(std::make_unique<LoadedLibrary>(settings.library)),
      discon_(library_->function()),
      infile_(settings.infile),
      outname_(settings.outname),
      turbine_(turbine) {
  infile_.reserve(infile_.size() + 1);  // c_str() below allocates nothing
  // The turbine's constants, as ServoDyn's Fill_avrSWAP gives them: once.
  float* sw = swap_.data();
  at(sw, record::min_pitch_rad) = static_cast<float>(turbine_.min_pitch_rad);
  at(sw, record::max_pitch_rad) = static_cast<float>(turbine_.max_pitch_rad);
  at(sw, record::min_pitch_rate_rad_s) = static_cast<float>(-turbine_.max_pitch_rate_rad_s);
  at(sw, record::max_pitch_rate_rad_s) = static_cast<float>(turbine_.max_pitch_rate_rad_s);
  at(sw, record::pitch_actuator_type) = 0.0f;
  at(sw, record::demanded_power_w) = static_cast<float>(turbine_.generator.rated_power_w);
  at(sw, record::demanded_generator_speed_rad_s) = static_cast<float>(turbine_.generator.nominal_speed_rad_s);
  at(sw, record::demanded_generator_torque_nm) =
      static_cast<float>(turbine::nominal_generator_torque_nm(turbine_.generator));
  at(sw, record::pitch_control_type) = 1.0f;  // individual: the demands are records 42 to 44
  at(sw, record::blade_count) = 3.0f;
}

DisconLaw::~DisconLaw() {
  if (running_) call(kStatusLastCall);  // cannot throw: a last call's failure is not acted on
}

void DisconLaw::reset(const control::ControllerInput&) {
  if (running_) call(kStatusLastCall);
  running_ = false;
  first_call_pending_ = true;
}

void DisconLaw::call(int status) {
  float* s = swap_.data();
  at(s, record::status) = static_cast<float>(status);
  at(s, record::message_capacity) = static_cast<float>(message_.size());
  at(s, record::infile_length) = static_cast<float>(infile_.size() + 1);
  at(s, record::outname_length) = static_cast<float>(outname_.size() + 1);
  at(s, record::array_size) = static_cast<float>(swap_.size());
  int fail = 0;
  message_[0] = '\0';
  discon_(s, &fail, infile_.c_str(), outname_.c_str(), message_.data());
  message_.back() = '\0';  // whatever the library wrote
  // Fortran libraries pad the message with blanks (ROSCO): a blank one says nothing.
  for (std::size_t n = std::strlen(message_.data()); n > 0 && std::isspace(static_cast<unsigned char>(message_[n - 1]));) {
    message_[--n] = '\0';
  }
  if (status == kStatusLastCall) return;
  if (fail < 0) throw DisconError(std::string("DISCON failed (aviFAIL ") + std::to_string(fail) + "): " + message_.data());
  if (fail > 0 || message_[0] != '\0') {
    ++warnings_;
    std::memcpy(last_message_.data(), message_.data(), message_.size());
  }
}

control::ControllerOutput DisconLaw::step(const control::ControllerInput& in, double dt_s) {
  // The sample's measurements, as ServoDyn's Fill_avrSWAP gives them (the
  // constants are in from the constructor).
  float* s = swap_.data();
  at(s, record::time_s) = static_cast<float>(in.time_s);
  at(s, record::communication_interval_s) = static_cast<float>(dt_s);
  at(s, record::blade1_pitch_rad) = static_cast<float>(in.pitch_rad[0]);
  at(s, record::blade2_pitch_rad) = static_cast<float>(in.pitch_rad[1]);
  at(s, record::blade3_pitch_rad) = static_cast<float>(in.pitch_rad[2]);
  at(s, record::measured_shaft_power_w) = static_cast<float>(in.generator_torque_nm * in.generator_speed_rad_s);
  at(s, record::measured_electrical_power_w) = static_cast<float>(in.electrical_power_w);
  at(s, record::generator_speed_rad_s) = static_cast<float>(in.generator_speed_rad_s);
  at(s, record::rotor_speed_rad_s) = static_cast<float>(in.rotor_speed_rad_s);
  at(s, record::measured_generator_torque_nm) = static_cast<float>(in.generator_torque_nm);
  at(s, record::hub_wind_speed_m_s) = static_cast<float>(in.hub_wind_speed_m_s);
  call(first_call_pending_ ? kStatusFirstCall : kStatusStep);
  running_ = true;
  first_call_pending_ = false;

  control::ControllerOutput out;
  for (int blade = 0; blade < 3; ++blade) {
    out.pitch_reference_rad[blade] = at(s, record::blade1_pitch_demand_rad + blade);
  }
  at(s, record::last_pitch_demand_rad) = at(s, record::blade1_pitch_demand_rad);
  return out;
}

control::ControllerInput SinglePrecisionLaw::rounded(const control::ControllerInput& in) {
  const auto f = through_float;
  control::ControllerInput r;
  r.time_s = f(in.time_s);
  r.rotor_speed_rad_s = f(in.rotor_speed_rad_s);
  r.generator_speed_rad_s = f(in.generator_speed_rad_s);
  for (int blade = 0; blade < 3; ++blade) r.pitch_rad[blade] = f(in.pitch_rad[blade]);
  r.generator_torque_nm = f(in.generator_torque_nm);
  r.electrical_power_w = f(in.electrical_power_w);
  r.hub_wind_speed_m_s = f(in.hub_wind_speed_m_s);
  r.has_applied_reference = false;
  return r;
}

control::ControllerOutput SinglePrecisionLaw::step(const control::ControllerInput& input, double dt_s) {
  control::ControllerOutput out = law_->step(rounded(input), dt_s);
  for (double& x : out.pitch_reference_rad) x = through_float(x);
  return out;
}

}  // namespace windpitch::discon
