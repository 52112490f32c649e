#include "windpitch/control/guarded_law.hpp"

#include <cmath>
#include <cstdio>

#include "windpitch/sample_check.hpp"

namespace windpitch::control {
namespace {

bool output_finite(const ControllerOutput& out) {
  for (double v : out.pitch_reference_rad) {
    if (!std::isfinite(v)) return false;
  }
  return true;
}

}  // namespace

const char* to_string(LawStatus status) {
  switch (status) {
    case LawStatus::ok: return "ok";
    case LawStatus::held_invalid_input: return "held_invalid_input";
    case LawStatus::held_law_failed: return "held_law_failed";
    case LawStatus::restarted: return "restarted";
    case LawStatus::silent: return "silent";
  }
  return "?";
}

GuardedLaw::GuardedLaw(PitchLaw& law, const turbine::PhysicalRanges& ranges, double sample_time_s,
                       GuardSettings settings)
    : law_(&law), ranges_(ranges), sample_time_s_(sample_time_s), settings_(settings) {}

bool GuardedLaw::input_valid(const ControllerInput& in) {
  SampleCheck check;
  check_measured_signals(check, "time_s", in.time_s, in, ranges_)
      .require(!started_ || in.time_s > last_time_s_, "time_s did not move forward");
  if (in.has_applied_reference) {
    check.each_within("pitch_reference_applied_rad", in.pitch_reference_applied_rad.data(), 3,
                      ranges_.pitch_reference_rad);
  }
  if (check.ok()) return true;
  check.describe(rejection_, sizeof rejection_);
  ++rejected_inputs_;
  return false;
}

void GuardedLaw::hold(LawStatus status, double time_s) {
  ++held_in_row_;
  const bool stale = time_s - output_time_s_ > settings_.max_gap_s;  // false for a time that is not a number
  status_ = held_in_row_ > settings_.max_held_samples || stale ? LawStatus::silent : status;
}

const ControllerOutput& GuardedLaw::reject(const char* why, double time_s) {
  std::snprintf(rejection_, sizeof rejection_, "%s", why);
  ++rejected_inputs_;
  hold(LawStatus::held_invalid_input, time_s);
  return output_;
}

const ControllerOutput& GuardedLaw::step(const ControllerInput& in) {
  if (!input_valid(in)) {
    hold(LawStatus::held_invalid_input, in.time_s);
    return output_;
  }
  LawStatus status = LawStatus::ok;
  const bool gap = started_ && in.time_s - last_time_s_ > settings_.max_gap_s;
  if (gap && !(jump_pending_ && in.time_s > jumped_to_s_ && in.time_s - jumped_to_s_ <= settings_.max_gap_s)) {
    jump_pending_ = true;
    jumped_to_s_ = in.time_s;
    char why[sizeof rejection_];
    std::snprintf(why, sizeof why, "time_s jumped %g s forward (held until the next sample continues from it)",
                  in.time_s - last_time_s_);
    return reject(why, in.time_s);
  }
  jump_pending_ = false;
  if (!started_ || gap) {
    if (gap) {
      status = LawStatus::restarted;
      ++restarts_;
    }
    law_->reset(in);
    started_ = true;
  }
  last_time_s_ = in.time_s;
  const ControllerOutput out = law_->step(in, sample_time_s_);
  if (!output_finite(out) || !law_->state_finite()) {
    std::snprintf(rejection_, sizeof rejection_, "the %s law's state or output became non-finite: restarted",
                  law_->name());
    ++law_failures_;
    started_ = false;  // reset from the next valid sample
    hold(LawStatus::held_law_failed, in.time_s);
    return output_;
  }
  output_ = out;
  has_output_ = true;
  output_time_s_ = in.time_s;
  held_in_row_ = 0;
  status_ = status;
  return output_;
}

}  // namespace windpitch::control
