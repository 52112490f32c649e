#include "windpitch/control/offset_return_detector.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace windpitch::control {

OffsetReturnDetector::OffsetReturnDetector(const MnaccPlantConstants& plant, const OffsetReturnSettings& settings)
    : plant_(plant), settings_(settings) {
  if (!enabled()) return;
  if (!(settings.threshold > 0)) throw std::invalid_argument("the offset-return detector's threshold must be above 0");
  if (settings.window_samples < 2 || settings.window_samples > kMaxOffsetReturnWindow) {
    throw std::invalid_argument("the offset-return detector's window must be 2 to " +
                                std::to_string(kMaxOffsetReturnWindow) + " samples");
  }
  if (!(settings.pitch_noise_rad > 0)) {
    throw std::invalid_argument("the offset-return detector needs the pitch's noise");
  }
  if (!(settings.offset_smoothing_s >= 0)) throw std::invalid_argument("the offset's smoothing must be 0 or more");
}

void OffsetReturnDetector::clear() {
  banks_[current_].count = 0;
  smoothed_offset_rad_ = previous_smoothed_offset_rad_ = 0;
  largest_ = 0;
}

void OffsetReturnDetector::undo() {
  current_ = 1 - current_;
  smoothed_offset_rad_ = previous_smoothed_offset_rad_;
}

std::optional<ActuatorState> OffsetReturnDetector::step(double measured, const ActuatorState& predicted,
                                                        double offset, double reference, double dt) {
  const Bank& from = banks_[current_];
  Bank& to = banks_[1 - current_];
  current_ = 1 - current_;
  to.count = 0;
  largest_ = 0;
  previous_smoothed_offset_rad_ = smoothed_offset_rad_;
  if (!enabled()) return std::nullopt;
  if (std::abs(offset) < settings_.min_offset_rad) {
    smoothed_offset_rad_ = offset;  // no fault to end: the smoothing starts again from the estimate
    return std::nullopt;
  }
  const double tau = settings_.offset_smoothing_s;
  const double share = tau > 0 ? 1 - std::exp(-dt / tau) : 1.0;
  smoothed_offset_rad_ += share * (offset - smoothed_offset_rad_);

  // The newest onset, between this sample and the next: both hypotheses
  // start from the prediction, which this sample's pitch does not tell
  // apart. Each older one adds this sample's pitch to its ratio. Then every
  // hypothesis runs on to the next sample.
  to.onsets[to.count++] = {predicted, predicted, smoothed_offset_rad_, 0.0};
  const double weight = 1 / (2 * settings_.pitch_noise_rad * settings_.pitch_noise_rad);
  for (int i = 0; i < from.count && to.count < settings_.window_samples; ++i) {
    Hypotheses h = from.onsets[i];
    const double kept_error = measured - h.kept.pitch_rad, healthy_error = measured - h.healthy.pitch_rad;
    h.log_likelihood_ratio += weight * (kept_error * kept_error - healthy_error * healthy_error);
    to.onsets[to.count++] = h;
  }
  int best = 0;
  for (int i = 0; i < to.count; ++i) {
    Hypotheses& h = to.onsets[i];
    advance_actuator(plant_, reference + h.offset_rad, plant_.min_pitch_rad, plant_.max_pitch_rad, 0, 0, dt, h.kept);
    advance_actuator(plant_, reference, plant_.min_pitch_rad, plant_.max_pitch_rad, 0, 0, dt, h.healthy);
    if (h.log_likelihood_ratio > to.onsets[best].log_likelihood_ratio) best = i;
  }
  largest_ = to.onsets[best].log_likelihood_ratio;
  if (largest_ < settings_.threshold) return std::nullopt;
  const ActuatorState decided = to.onsets[best].healthy;
  to.count = 0;
  smoothed_offset_rad_ = 0;
  return decided;
}

}  // namespace windpitch::control
