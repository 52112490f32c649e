#pragma once
// Has the actuator's input offset gone back to 0? While the actuator
// observer carries an offset (a bias, an effectiveness loss), the end of
// that fault moves the blade at its rate limit towards where a healthy
// actuator would take it, and the observer, slow enough to keep the pitch
// sensors' noise out of the reference, learns the new offset late: with
// noise Set 3 (2 deg per sensor) Table 2's bias end left the constraints
// in 11 of 200 runs (docs/mnacc.md, "The offset-return detector").
//
// A generalised likelihood-ratio test of two hypotheses for each onset
// sample theta of the last window_samples: the offset kept (the observer's
// estimate, low-passed, at theta), or 0 from theta on. Each runs the nominal
// actuator open loop from the observer's prediction at theta on the
// references sent since; the log-likelihood ratio of the measured pitches,
// with Gaussian noise of pitch_noise_rad, is sum((m - kept)^2 - (m - healthy)^2)
// / (2 sigma^2). When the largest passes the threshold the test decides for
// that onset, and the observer takes the healthy hypothesis's state and an
// offset of 0.
//
// Fixed storage, no allocation. Two banks, so that the last sample can be
// taken back (undo) when the law runs it again on the reference the
// actuator really followed (a hot standby).

#include <array>
#include <optional>

#include "windpitch/control/actuator_model.hpp"

namespace windpitch::control {

struct OffsetReturnSettings {
  bool enabled = false;         // `offset_return: glrt` (off: the observer alone finds the end)
  double threshold = 0;         // log-likelihood ratio to decide at [-], > 0
  int window_samples = 40;      // onsets tested: this many latest samples, at most kMaxOffsetReturnWindow
  double pitch_noise_rad = 0;   // the measured collective pitch's standard deviation [rad]
  double min_offset_rad = 0;    // tested only while |offset estimate| is at least this [rad]
  // The kept hypothesis's offset is the observer's estimate low-passed with
  // this time constant [s]: the estimate itself wanders by a degree under
  // Set 3's noise, and a kept offset a degree off looks like a return.
  double offset_smoothing_s = 1.0;
};

inline constexpr int kMaxOffsetReturnWindow = 200;

class OffsetReturnDetector {
 public:
  OffsetReturnDetector(const MnaccPlantConstants& plant, const OffsetReturnSettings& settings);

  bool enabled() const { return settings_.enabled; }
  // One sample: the collective pitch measured now [rad], the observer's
  // prediction of it before its correction and its offset estimate [rad],
  // and the reference the actuator is given until the next sample [rad].
  // Returns the healthy hypothesis's state at the next sample when the test
  // decides that the offset is 0 (and starts again from no onsets).
  std::optional<ActuatorState> step(double measured_pitch_rad, const ActuatorState& predicted, double offset_rad,
                                    double reference_rad, double dt_s);
  void undo();   // the bank as it was before the last step
  void clear();  // no onsets
  double largest_log_likelihood_ratio() const { return largest_; }

 private:
  struct Hypotheses {
    ActuatorState kept, healthy;  // the blade at the next sample under each [rad, rad/s]
    double offset_rad = 0;        // the observer's estimate at the onset
    double log_likelihood_ratio = 0;
  };
  struct Bank {
    std::array<Hypotheses, kMaxOffsetReturnWindow> onsets;  // newest first
    int count = 0;
  };

  MnaccPlantConstants plant_;
  OffsetReturnSettings settings_;
  std::array<Bank, 2> banks_;
  int current_ = 0;
  double smoothed_offset_rad_ = 0, previous_smoothed_offset_rad_ = 0;  // this sample's and, for undo, the last's
  double largest_ = 0;
};

}  // namespace windpitch::control
