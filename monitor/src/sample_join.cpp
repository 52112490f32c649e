#include "windpitch/monitor/sample_join.hpp"

#include <algorithm>

namespace windpitch::monitor {

void SampleJoin::add_state(const StateOfSample& s) {
  const std::size_t slot = s.sequence % kCapacity;
  // Two controllers' states of one sample (hot standby, before the plant has
  // said who is in command): the stronger's is the one judged.
  if (state_filled_[slot] && states_[slot].sequence == s.sequence && states_[slot].strength > s.strength) return;
  states_[slot] = s;
  state_filled_[slot] = true;
}

void SampleJoin::note_command(const std::array<double, 3>& pitch_reference_rad) {
  command_seen_ = true;
  latest_.pitch_reference_rad = pitch_reference_rad;
}

void SampleJoin::state_writer_matched(Clock::time_point now) {
  if (state_writer_matched_) return;
  state_writer_matched_ = true;
  state_writer_matched_at_ = now;
}

bool SampleJoin::add_truth(const TruthOfSample& t, Clock::time_point came) {
  if (count_ == kCapacity) return false;
  const std::size_t slot = (head_ + count_) % kCapacity;
  truths_[slot] = t;
  came_[slot] = came;
  ++count_;
  return true;
}

bool SampleJoin::has_state(const TruthOfSample& t) const {
  const std::size_t slot = t.sequence % kCapacity;
  return state_filled_[slot] && states_[slot].sequence == t.sequence;
}

SampleJoin::Clock::time_point SampleJoin::judge_without_state_at(Clock::time_point came) const {
  if (!state_writer_matched_) return came + kStateWaitBeforeDiscovery;
  return std::max(came + kStateWait, state_writer_matched_at_ + kHistoryRepair);
}

bool SampleJoin::take_ready(Clock::time_point now, JoinedSample& out) {
  if (count_ == 0) return false;
  if (!has_state(truths_[head_]) && now < judge_without_state_at(came_[head_])) return false;
  return take_oldest(out);
}

bool SampleJoin::take_oldest(JoinedSample& out) {
  if (count_ == 0) return false;
  out.truth = truths_[head_];
  head_ = (head_ + 1) % kCapacity;
  --count_;
  ControllerSample& c = latest_;
  c.state_of_this_sample = has_state(out.truth);
  c.present = command_seen_ || c.state_of_this_sample;
  if (c.state_of_this_sample) {
    const StateOfSample& s = states_[out.truth.sequence % kCapacity];
    c.has_constraints = s.has_constraints;
    c.e1_upper_rad_s = s.e1_upper_rad_s;
    c.e1_lower_rad_s = s.e1_lower_rad_s;
    c.e2_upper_rad_s2 = s.e2_upper_rad_s2;
    c.e2_lower_rad_s2 = s.e2_lower_rad_s2;
    c.alpha1_rad_s2 = s.alpha1_rad_s2;
    c.pitch_reference_rad = s.pitch_reference_rad;
  } else {
    c.has_constraints = false;  // no signals for this sample: judge the limits only
  }
  out.controller = c;
  return true;
}

}  // namespace windpitch::monitor
