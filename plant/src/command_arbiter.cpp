#include "windpitch/plant/command_arbiter.hpp"

#include <cmath>
#include <cstddef>

namespace windpitch::plant {

void CommandArbiter::offer(const CommandOffer& o) {
  for (int i = 0; i < offer_count_; ++i) {
    if (offers_[i].writer == o.writer) {
      offers_[i] = o;
      return;
    }
  }
  if (offer_count_ < kMaxControllers) offers_[offer_count_++] = o;
}

void CommandArbiter::offer_late(const CommandOffer& o) {
  if (owner_ == 0 || o.writer != owner_) return;
  late_ = o;
  has_late_ = true;
}

bool CommandArbiter::owner_answered() const {
  for (int i = 0; i < offer_count_; ++i) {
    if (offers_[i].writer == owner_) return true;
  }
  return false;
}

CommandArbiter::Known& CommandArbiter::known(std::uint64_t writer) {
  for (int i = 0; i < known_count_; ++i) {
    if (known_[i].writer == writer) return known_[i];
  }
  // More controllers than remembered: the last slot is reused.
  Known& k = known_[known_count_ < kMaxControllers ? known_count_++ : kMaxControllers - 1];
  k = {writer, 0};
  return k;
}

bool CommandArbiter::agrees(const CommandOffer& o, const CommandOffer* owner) const {
  if (rules_.failback_agreement_rad <= 0 || o.writer == owner_) return true;
  if (owner == nullptr) return false;  // nothing to agree with
  for (std::size_t b = 0; b < o.pitch_reference_rad.size(); ++b) {
    if (!(std::abs(o.pitch_reference_rad[b] - owner->pitch_reference_rad[b]) <= rules_.failback_agreement_rad)) {
      return false;
    }
  }
  return true;
}

void CommandArbiter::count_runs(const CommandOffer* owner) {
  for (int i = 0; i < known_count_; ++i) {
    bool answered = false;
    for (int j = 0; j < offer_count_; ++j) answered = answered || offers_[j].writer == known_[i].writer;
    if (!answered) known_[i].agreed_in_row = 0;
  }
  for (int i = 0; i < offer_count_; ++i) {
    Known& k = known(offers_[i].writer);
    // With the owner silent there is nothing to agree with: a run stands as it was.
    if (owner == nullptr && rules_.failback_agreement_rad > 0 && offers_[i].writer != owner_) continue;
    k.agreed_in_row = agrees(offers_[i], owner) ? k.agreed_in_row + 1 : 0;
  }
}

void CommandArbiter::take_command(const CommandOffer& o) {
  if (owner_ != 0) ++changes_;
  owner_ = o.writer;
  owner_strength_ = o.strength;
  owner_silent_ = 0;
}

const CommandOffer* CommandArbiter::choose() {
  const CommandOffer* owner = nullptr;
  for (int i = 0; i < offer_count_; ++i) {
    if (offers_[i].writer == owner_) owner = &offers_[i];
  }
  count_runs(owner);
  const CommandOffer* strongest = nullptr;
  const CommandOffer* tracking = nullptr;   // the strongest that was tracking the owner
  const CommandOffer* returning = nullptr;  // a stronger controller, agreeing long enough to take back command
  auto stronger = [](const CommandOffer* than, const CommandOffer& o) {
    return than == nullptr || o.strength > than->strength;
  };
  for (int i = 0; i < offer_count_; ++i) {
    const CommandOffer& o = offers_[i];
    const int agreed = known(o.writer).agreed_in_row;
    if (stronger(strongest, o)) strongest = &o;
    if (agreed >= rules_.tracking_after_samples && stronger(tracking, o)) tracking = &o;
    const bool returns = o.writer != owner_ && o.strength > owner_strength_ && rules_.failback_after_samples > 0 &&
                         agreed >= rules_.failback_after_samples;
    if (returns && stronger(returning, o)) returning = &o;
  }
  if (returning != nullptr) {
    take_command(*returning);
    return returning;
  }
  if (owner != nullptr) {
    owner_silent_ = 0;
    return owner;
  }
  if (owner_ == 0) {  // nobody in command yet: the strongest that answered
    if (strongest != nullptr) take_command(*strongest);
    return strongest;
  }
  if (has_late_) {  // the owner is slow, not gone
    owner_silent_ = 0;
    ++late_applied_;
    return &late_;
  }
  owner_silent_ = owner_heard_ ? 0 : owner_silent_ + 1;
  // The strongest controller that was tracking the owner; one that was not
  // (a law just restarted) only once the owner has been silent for long.
  const CommandOffer* taker =
      tracking != nullptr ? tracking : owner_silent_ >= rules_.untracked_takeover_after_samples ? strongest : nullptr;
  if (taker == nullptr) return nullptr;  // the plant holds the last reference
  if (owner_silent_ >= rules_.takeover_after_samples) {
    take_command(*taker);
  } else {
    ++stood_in_;
  }
  return taker;
}

}  // namespace windpitch::plant
