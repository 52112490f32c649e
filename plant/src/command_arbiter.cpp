#include "windpitch/plant/command_arbiter.hpp"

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

const CommandOffer* CommandArbiter::choose() {
  // Every controller's run of answers, this sample included.
  for (int i = 0; i < known_count_; ++i) {
    bool answered = false;
    for (int j = 0; j < offer_count_; ++j) answered = answered || offers_[j].writer == known_[i].writer;
    if (!answered) known_[i].answered_in_row = 0;
  }
  const CommandOffer* owner = nullptr;
  const CommandOffer* strongest = nullptr;
  const CommandOffer* returning = nullptr;  // a stronger controller, answering long enough to take back command
  for (int i = 0; i < offer_count_; ++i) {
    const CommandOffer& o = offers_[i];
    Known& k = known(o.writer);
    ++k.answered_in_row;
    if (o.writer == owner_) owner = &o;
    if (strongest == nullptr || o.strength > strongest->strength) strongest = &o;
    if (o.writer != owner_ && o.strength > owner_strength_ && failback_after_ > 0 &&
        k.answered_in_row >= failback_after_ && (returning == nullptr || o.strength > returning->strength)) {
      returning = &o;
    }
  }
  const CommandOffer* chosen = returning != nullptr ? returning : owner != nullptr ? owner : strongest;
  if (chosen == nullptr && has_late_) {
    ++late_applied_;
    return &late_;  // the owner's, so command does not change
  }
  if (chosen != nullptr && chosen->writer != owner_) {
    if (owner_ != 0) ++changes_;
    owner_ = chosen->writer;
    owner_strength_ = chosen->strength;
  }
  return chosen;
}

}  // namespace windpitch::plant
