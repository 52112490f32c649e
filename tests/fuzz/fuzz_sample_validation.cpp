// libFuzzer: any bytes as a stream of controller inputs (each field either a
// plausible value or raw bytes: NaN, inf, 1e300, time going back or jumping)
// and of sequence numbers, through GuardedLaw around MNACC and a
// SequenceTracker. The law's state and every output must stay finite, and
// the tracker must never accept a number below the last it accepted.

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <memory>

#include "windpitch/config_path.hpp"
#include "windpitch/control/guarded_law.hpp"
#include "windpitch/control/law_config.hpp"
#include "windpitch/plant/setup.hpp"
#include "windpitch/sample_check.hpp"
#include "windpitch/turbine/physical_ranges.hpp"

namespace {

struct Reader {
  const std::uint8_t* data;
  std::size_t size;
  bool more() const { return size > 0; }
  std::uint8_t byte() {
    if (size == 0) return 0;
    --size;
    return *data++;
  }
  template <class T = double>
  T number() {
    T v = 0;
    const std::size_t n = size < sizeof v ? size : sizeof v;
    std::memcpy(&v, data, n);
    data += n;
    size -= n;
    return v;
  }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace windpitch;
  static const plant::TurbineSetup setup = plant::load_turbine(config_file("turbine/benchmark_4p8mw.yaml"));
  static const turbine::TurbineConstants constants = plant::turbine_constants(setup);
  const std::unique_ptr<control::PitchLaw> law =
      control::make_law("mnacc", config_file("controller/mnacc.yaml"), constants);
  control::GuardedLaw guarded(*law, turbine::physical_ranges(constants), constants.sample_time_s);
  SequenceTracker sequences;
  std::uint64_t accepted = 0;
  bool any_accepted = false;
  Reader in{data, size};
  for (int k = 0; in.more() && k < 400; ++k) {
    const std::uint8_t which = in.byte();  // bit i: field i from the bytes, else plausible
    const double w = 1.712;
    control::ControllerInput x{k * 0.01, w, 95 * w, {0.15, 0.15, 0.15}, 30234, 4.8e6};
    if (which & 1) x.time_s = in.number();
    if (which & 2) x.rotor_speed_rad_s = in.number();
    if (which & 4) x.generator_speed_rad_s = in.number();
    if (which & 8) x.pitch_rad[in.byte() % 3] = in.number();
    if (which & 16) x.generator_torque_nm = in.number();
    if (which & 32) x.electrical_power_w = in.number();
    const control::ControllerOutput& out = guarded.step(x);
    if (!law->state_finite()) std::abort();
    for (double p : out.pitch_reference_rad) {
      if (!std::isfinite(p)) std::abort();
    }
    const std::uint64_t sequence = (which & 64) ? in.number<std::uint64_t>() : static_cast<std::uint64_t>(k);
    const SequenceVerdict v = sequences.observe(sequence);
    if (v == SequenceVerdict::next) {
      if (any_accepted && sequence <= accepted) std::abort();
      accepted = sequence;
      any_accepted = true;
    }
  }
  return 0;
}
