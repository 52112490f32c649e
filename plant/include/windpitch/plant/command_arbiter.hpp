#pragma once
// Which controller's answer the plant applies, when several answer (hot
// standby: every controller computes every sample, so a backup is warm).
// The controller in command (the owner) is followed while it answers; for a
// sample it does not answer, the strongest controller that did takes over at
// once, and becomes the owner. A stronger controller that has answered
// failback_after_samples in a row takes command back (a primary that came
// back; 0: never). A weaker controller's answer is never applied while the
// owner answers: the two never interleave. When nobody answers a sample in
// time, the owner's answer to the sample before (a round trip longer than
// the period) is applied: the freshest reference there is, where holding the
// last applied one would leave the loop open while every answer is late.
//
// This is DDS exclusive ownership done by the plant: the vendors' own hand
// the instance over only after the owner's deadline or liveliness lease has
// passed (docs/reliability.md measures it), too late for a 100 Hz loop. A
// controller is known by its writer (bus::SampleInfo::writer), not by the
// name it gives. Fixed tables, nothing allocates.

#include <array>
#include <cstdint>

namespace windpitch::plant {

struct CommandOffer {
  std::uint64_t writer = 0;           // who answered (non-zero)
  std::int32_t strength = 0;          // its ownership strength: the higher, the more trusted
  std::array<double, 3> pitch_reference_rad{};
  double latency_s = 0;               // from the measurement to this answer, for the record [s]
  std::array<char, 16> name{};        // the controller's name, for the record (not trusted)
};

class CommandArbiter {
 public:
  static constexpr int kMaxControllers = 8;
  explicit CommandArbiter(int failback_after_samples = 100) : failback_after_(failback_after_samples) {}

  // A new sample: the answers to the last one are forgotten.
  void begin_sample() {
    offer_count_ = 0;
    has_late_ = false;
  }
  // An answer to the present sample (a second one from the same writer replaces its first).
  void offer(const CommandOffer& offer);
  // An answer to the sample before, come during this one: kept if it is the owner's.
  void offer_late(const CommandOffer& offer);
  int offers() const { return offer_count_; }
  // Whether the owner has answered the present sample (a lockstep plant waits for it).
  bool owner_answered() const;
  // The answer to apply for the present sample (else the owner's late one),
  // or nullptr if none came; updates the owner and every controller's run of
  // answers. Once a sample.
  const CommandOffer* choose();
  std::uint64_t owner() const { return owner_; }  // 0: none yet
  std::uint64_t changes() const { return changes_; }  // owner changes after the first
  std::uint64_t late_applied() const { return late_applied_; }  // samples given the owner's late answer

 private:
  struct Known {
    std::uint64_t writer = 0;
    int answered_in_row = 0;
  };
  Known& known(std::uint64_t writer);

  int failback_after_;
  std::array<CommandOffer, kMaxControllers> offers_{};
  int offer_count_ = 0;
  std::array<Known, kMaxControllers> known_{};
  int known_count_ = 0;
  std::uint64_t owner_ = 0;
  std::int32_t owner_strength_ = 0;
  std::uint64_t changes_ = 0;
  CommandOffer late_{};
  bool has_late_ = false;
  std::uint64_t late_applied_ = 0;
};

}  // namespace windpitch::plant
