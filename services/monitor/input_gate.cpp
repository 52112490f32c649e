#include "input_gate.hpp"

#include <cstdio>

#include "windpitch/messages/sample_validation.hpp"

namespace windpitch::services {
using messages::check_sample;
namespace {

// A monitor that fell behind PlantTruth's history (10 s) skips samples; a
// jump further than 100 s is a corrupt number until the next confirms it.
constexpr std::uint64_t kLargestTruthJump = 10000;

}  // namespace

InputGate::InputGate(const turbine::PhysicalRanges& ranges)
    : ranges_(ranges), plant_(kFollowedPlantSilence), truth_sequence_(kLargestTruthJump) {}

const char* InputGate::say(const char* what, const SampleCheck& check) {
  char why[96];
  std::snprintf(reason_, sizeof reason_, "%s%s", what, check.describe(why, sizeof why));
  return reason_;
}

const char* InputGate::check_truth(const msg::PlantTruth& t, std::uint64_t writer, Clock::time_point now) {
  SampleCheck check = check_sample(t, ranges_);
  if (!check.ok()) return say("PlantTruth: ", check);
  const FollowVerdict from = plant_.observe(writer, now);
  if (from == FollowVerdict::other) return say("PlantTruth from a writer that is not the turbine's plant", check);
  if (from == FollowVerdict::adopted) truth_sequence_.reset();
  check.require(truth_sequence_.observe(t.sample_sequence) == SequenceVerdict::next,
                "sample_sequence did not move forward");
  return check.ok() ? nullptr : say("PlantTruth: ", check);
}

const char* InputGate::check_state(const msg::ControllerState& s) {
  const SampleCheck check = check_sample(s, ranges_);
  return check.ok() ? nullptr : say("ControllerState: ", check);
}

const char* InputGate::plant_refusals(const msg::PlantTruth& t) {
  if (t.commands_rejected <= plant_rejected_) return nullptr;
  plant_rejected_ = t.commands_rejected;
  std::snprintf(reason_, sizeof reason_, "the plant refused %llu PitchCommand(s) since its start (not finite, or "
                "out of range)", static_cast<unsigned long long>(plant_rejected_));
  return reason_;
}

const char* InputGate::controller_refusals(const msg::ControllerState& s) {
  ControllerCount* c = nullptr;
  for (int i = 0; i < controller_count_; ++i) {
    if (controllers_[i].name.view() == s.controller_name.view()) c = &controllers_[i];
  }
  if (c == nullptr) {
    // A new name (one more than remembered reuses the last slot).
    c = &controllers_[controller_count_ < kControllers ? controller_count_++ : kControllers - 1];
    c->name = s.controller_name;
    c->rejected = 0;
  }
  if (s.inputs_rejected <= c->rejected) return nullptr;
  c->rejected = s.inputs_rejected;
  const std::string_view name = s.controller_name.view(), why = s.last_rejection.view();
  std::snprintf(reason_, sizeof reason_, "%.*s refused Measurement(s) (%llu): %.*s", static_cast<int>(name.size()),
                name.data(), static_cast<unsigned long long>(s.inputs_rejected), static_cast<int>(why.size()),
                why.data());
  return reason_;
}

}  // namespace windpitch::services
