#pragma once
// Which controller's answer the plant applies, when several answer (hot
// standby: every controller computes every sample, so a backup is warm).
//
// The controller in command (the owner) is followed while it answers. An
// answer is timely (it came in the sample's period) or late (it answers the
// sample before, and came during this one). For a sample the owner gives no
// timely answer:
// - its late answer, if it came, is applied: the owner is alive, only slow,
//   and a weaker controller's answer is never applied while the owner answers;
// - otherwise the strongest timely answer of a controller that was tracking
//   the owner (its last tracking_after_samples answers agreed with the
//   owner's) stands in for that sample, the owner keeping command, until the
//   owner has been silent (no answer of its own to any sample has come) for
//   takeover_after_samples in a row: then that controller takes command. A
//   round trip longer than a period, even than several, costs no change of
//   command while the owner's answers keep coming; a stopped owner costs no
//   sample (the stand-in is applied at once) and its command passes after
//   takeover_after_samples periods. A controller that was not tracking (a law
//   just restarted, still flying apart) takes command only once the owner has
//   been silent untracked_takeover_after_samples; until then the plant holds.
// A stronger controller that has answered in time failback_after_samples in a
// row takes command back (a primary that came back; 0: never), each of those
// answers within failback_agreement_rad of the owner's for the same sample
// (0: any answer): a law restarted after a pause needs up to a few seconds
// before its command is the one the turbine is flying (docs/reliability.md),
// and the plant sees both commands, so it hands command back only once the
// returning controller's would move the blades no more than that.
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

struct ArbiterRules {
  // Samples in a row the owner gives no answer at all before another
  // controller takes command (1: at its first miss). docs/reliability.md
  // derives 3 from the loop's round-trip tail on each vendor pair.
  int takeover_after_samples = 3;
  int failback_after_samples = 100;   // 0: never
  double failback_agreement_rad = 0;  // a returning controller's answers this close to the owner's; 0: any
  int tracking_after_samples = 10;    // agreeing answers in a row that make a controller a ready stand-in
  int untracked_takeover_after_samples = 30;  // the owner's silence before one that was not tracking is taken
};

class CommandArbiter {
 public:
  static constexpr int kMaxControllers = 8;
  explicit CommandArbiter(const ArbiterRules& rules = {}) : rules_(rules) {}

  // A new sample: the answers to the last one are forgotten.
  void begin_sample() {
    offer_count_ = 0;
    has_late_ = false;
    owner_heard_ = false;
  }
  // An answer to the present sample (a second one from the same writer replaces its first).
  void offer(const CommandOffer& offer);
  // An answer to the sample before, come during this one: kept if it is the owner's.
  void offer_late(const CommandOffer& offer);
  // An answer to an older sample came from this writer: not applied, but the
  // owner's says it is alive.
  void heard(std::uint64_t writer) { owner_heard_ = owner_heard_ || (writer != 0 && writer == owner_); }
  int offers() const { return offer_count_; }
  // Whether the owner has answered the present sample (a lockstep plant waits for it).
  bool owner_answered() const;
  // The answer to apply for the present sample, or nullptr if none came;
  // updates the owner and every controller's run of answers. Once a sample.
  const CommandOffer* choose();
  std::uint64_t owner() const { return owner_; }  // 0: none yet
  std::uint64_t changes() const { return changes_; }  // owner changes after the first
  std::uint64_t late_applied() const { return late_applied_; }  // samples given the owner's late answer
  std::uint64_t stood_in() const { return stood_in_; }  // samples given another's answer, the owner keeping command

 private:
  struct Known {
    std::uint64_t writer = 0;
    int agreed_in_row = 0;  // timely answers in a row that agree with the owner's (failback, stand-ins)
  };
  Known& known(std::uint64_t writer);
  // Counts each known controller's run of timely, agreeing answers, this sample included.
  void count_runs(const CommandOffer* owner);
  bool agrees(const CommandOffer& o, const CommandOffer* owner) const;
  void take_command(const CommandOffer& o);

  ArbiterRules rules_;
  std::array<CommandOffer, kMaxControllers> offers_{};
  int offer_count_ = 0;
  std::array<Known, kMaxControllers> known_{};
  int known_count_ = 0;
  std::uint64_t owner_ = 0;
  std::int32_t owner_strength_ = 0;
  int owner_silent_ = 0;  // samples in a row without any answer of the owner's
  bool owner_heard_ = false;  // an older answer of the owner's came during this sample
  std::uint64_t changes_ = 0;
  CommandOffer late_{};
  bool has_late_ = false;
  std::uint64_t late_applied_ = 0;
  std::uint64_t stood_in_ = 0;
};

}  // namespace windpitch::plant
