#include "windpitch/sample_check.hpp"

#include <cstdio>

namespace windpitch {

SampleCheck& SampleCheck::within(const char* field, double value, turbine::ValueRange range) {
  if (ok() && !range.contains(value)) {
    field_ = field;
    value_ = value;
    range_ = range;
  }
  return *this;
}

SampleCheck& SampleCheck::each_within(const char* field, const double* values, int n, turbine::ValueRange range) {
  for (int i = 0; i < n && ok(); ++i) {
    within(field, values[i], range);
    if (!ok()) index_ = i;
  }
  return *this;
}

SampleCheck& SampleCheck::require(bool holds, const char* reason) {
  if (ok() && !holds) reason_ = reason;
  return *this;
}

const char* SampleCheck::describe(char* text, std::size_t size) const {
  if (size == 0) return text;
  if (ok()) {
    text[0] = '\0';
  } else if (reason_ != nullptr) {
    std::snprintf(text, size, "%s", reason_);
  } else if (index_ >= 0) {
    std::snprintf(text, size, "%s[%d] = %g, not in [%g, %g]", field_, index_, value_, range_.low, range_.high);
  } else {
    std::snprintf(text, size, "%s = %g, not in [%g, %g]", field_, value_, range_.low, range_.high);
  }
  return text;
}

SequenceVerdict SequenceTracker::observe(std::uint64_t sequence) {
  if (started_) {
    if (sequence < last_) return SequenceVerdict::backwards;
    if (sequence == last_) return SequenceVerdict::repeat;
    const bool confirmed = jump_pending_ && sequence > jumped_to_ && sequence - jumped_to_ <= max_jump_;
    if (sequence - last_ > max_jump_ && !confirmed) {
      jump_pending_ = true;
      jumped_to_ = sequence;
      return SequenceVerdict::unconfirmed_jump;
    }
  }
  started_ = true;
  jump_pending_ = false;
  last_ = sequence;
  return SequenceVerdict::next;
}

bool WriterFollower::follows(std::uint64_t writer, Clock::time_point now) const {
  return writer == writer_ || writer_ == 0 || now - last_heard_ > silence_;
}

FollowVerdict WriterFollower::observe(std::uint64_t writer, Clock::time_point now) {
  if (!follows(writer, now)) return FollowVerdict::other;
  const FollowVerdict verdict = writer == writer_ ? FollowVerdict::followed : FollowVerdict::adopted;
  writer_ = writer;
  last_heard_ = now;
  return verdict;
}

}  // namespace windpitch
