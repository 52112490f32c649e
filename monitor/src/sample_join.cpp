#include "windpitch/monitor/sample_join.hpp"

#include <algorithm>
#include <cstring>

namespace windpitch::monitor {
namespace {

bool same_name(const ControllerName& a, const ControllerName& b) {
  return std::strncmp(a.data(), b.data(), a.size()) == 0;
}

}  // namespace

void SampleJoin::add_state(const StateOfSample& s) {
  const std::size_t slot = s.sequence % kCapacity;
  auto& states = states_[slot];
  auto& filled = state_filled_[slot];
  // The same controller's again (a repeat) replaces its first; a slot of
  // another sample is reused; with more controllers than kept, the weakest goes.
  std::size_t into = kStatesPerSample;
  for (std::size_t i = 0; i < kStatesPerSample && into == kStatesPerSample; ++i) {
    if (filled[i] && states[i].sequence == s.sequence && same_name(states[i].controller, s.controller)) into = i;
  }
  for (std::size_t i = 0; i < kStatesPerSample && into == kStatesPerSample; ++i) {
    if (!filled[i] || states[i].sequence != s.sequence) into = i;
  }
  if (into == kStatesPerSample) {
    into = 0;
    for (std::size_t i = 1; i < kStatesPerSample; ++i) {
      if (states[i].strength < states[into].strength) into = i;
    }
    if (states[into].strength > s.strength) return;
  }
  states[into] = s;
  filled[into] = true;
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
  // This truth names whose command was applied for the sample before it.
  if (count_ > 0) {
    Waiting& before = waiting_[(head_ + count_ - 1) % kCapacity];
    if (before.truth.sequence + 1 == t.sequence) {
      before.applied_known = true;
      before.applied = t.applied_last;
    }
  }
  waiting_[(head_ + count_) % kCapacity] = {t, came, false, {}};
  ++count_;
  return true;
}

const StateOfSample* SampleJoin::state_of(std::uint64_t sequence, const ControllerName& controller) const {
  const std::size_t slot = sequence % kCapacity;
  for (std::size_t i = 0; i < kStatesPerSample; ++i) {
    const StateOfSample& s = states_[slot][i];
    if (state_filled_[slot][i] && s.sequence == sequence && same_name(s.controller, controller)) return &s;
  }
  return nullptr;
}

const StateOfSample* SampleJoin::strongest_state_of(std::uint64_t sequence) const {
  const std::size_t slot = sequence % kCapacity;
  const StateOfSample* best = nullptr;
  for (std::size_t i = 0; i < kStatesPerSample; ++i) {
    const StateOfSample& s = states_[slot][i];
    if (state_filled_[slot][i] && s.sequence == sequence && (best == nullptr || s.strength > best->strength)) best = &s;
  }
  return best;
}

// The applied controller's, once known; before that (the last truth of a
// run, or no command applied yet) the state of the controller in command
// before the sample, else the strongest.
const StateOfSample* SampleJoin::state_for(const Waiting& w) const {
  if (w.applied_known && w.applied[0] != '\0') return state_of(w.truth.sequence, w.applied);
  if (w.truth.applied_last[0] != '\0') {
    if (const StateOfSample* s = state_of(w.truth.sequence, w.truth.applied_last)) return s;
  }
  return strongest_state_of(w.truth.sequence);
}

SampleJoin::Clock::time_point SampleJoin::judge_without_state_at(Clock::time_point came) const {
  if (pacing_ == Pacing::plant) return Clock::time_point::max();
  if (!state_writer_matched_) return came + kStateWaitBeforeDiscovery;
  return std::max(came + kStateWait, state_writer_matched_at_ + kHistoryRepair);
}

bool SampleJoin::take_ready(Clock::time_point now, JoinedSample& out) {
  if (count_ == 0) return false;
  const Waiting& w = waiting_[head_];
  const bool complete = w.applied_known && state_for(w) != nullptr;
  if (!complete && now < judge_without_state_at(w.came)) return false;
  return take_oldest(out);
}

bool SampleJoin::take_oldest(JoinedSample& out) {
  if (count_ == 0) return false;
  const Waiting& w = waiting_[head_];
  const StateOfSample* s = state_for(w);
  out.truth = w.truth;
  head_ = (head_ + 1) % kCapacity;
  --count_;
  ControllerSample& c = latest_;
  c.state_of_this_sample = s != nullptr;
  c.present = command_seen_ || c.state_of_this_sample;
  if (s != nullptr) {
    c.has_constraints = s->has_constraints;
    c.e1_upper_rad_s = s->e1_upper_rad_s;
    c.e1_lower_rad_s = s->e1_lower_rad_s;
    c.e2_upper_rad_s2 = s->e2_upper_rad_s2;
    c.e2_lower_rad_s2 = s->e2_lower_rad_s2;
    c.alpha1_rad_s2 = s->alpha1_rad_s2;
    c.pitch_reference_rad = s->pitch_reference_rad;
  } else {
    c.has_constraints = false;  // no signals for this sample: judge the limits only
  }
  out.controller = c;
  return true;
}

}  // namespace windpitch::monitor
