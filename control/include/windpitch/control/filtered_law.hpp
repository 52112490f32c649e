#pragma once
// Any law with its measured rotor and generator speeds filtered first
// (speed_filter.hpp): the low-pass and notch a turbine controller puts on
// them (ROSCO). A law file's `speed_filter` map asks for it; none ships on.

#include <memory>

#include "windpitch/control/pitch_law.hpp"
#include "windpitch/control/speed_filter.hpp"

namespace windpitch::control {

class FilteredLaw final : public PitchLaw {
 public:
  FilteredLaw(std::unique_ptr<PitchLaw> law, const SpeedFilterSettings& settings, double dt_s);

  void reset(const ControllerInput& first) override;
  ControllerOutput step(const ControllerInput& input, double dt_s) override;
  const char* name() const override { return law_->name(); }
  bool state_finite() const override { return law_->state_finite(); }
  std::optional<double> virtual_control_rad_s2(double e1_rad_s, double time_s) const override {
    return law_->virtual_control_rad_s2(e1_rad_s, time_s);
  }

 private:
  std::unique_ptr<PitchLaw> law_;
  SpeedFilter rotor_speed_, generator_speed_;
};

}  // namespace windpitch::control
