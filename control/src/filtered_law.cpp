#include "windpitch/control/filtered_law.hpp"

#include <utility>

namespace windpitch::control {

FilteredLaw::FilteredLaw(std::unique_ptr<PitchLaw> law, const SpeedFilterSettings& settings, double dt)
    : law_(std::move(law)), rotor_speed_(settings, dt), generator_speed_(settings, dt) {}

void FilteredLaw::reset(const ControllerInput& first) {
  rotor_speed_.reset(first.rotor_speed_rad_s);
  generator_speed_.reset(first.generator_speed_rad_s);
  law_->reset(first);
}

ControllerOutput FilteredLaw::step(const ControllerInput& input, double dt) {
  ControllerInput filtered = input;
  filtered.rotor_speed_rad_s = rotor_speed_.step(input.rotor_speed_rad_s);
  filtered.generator_speed_rad_s = generator_speed_.step(input.generator_speed_rad_s);
  return law_->step(filtered, dt);
}

}  // namespace windpitch::control
