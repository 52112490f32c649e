// Google Benchmark micro-benchmarks of the per-sample work: one step of each
// law, one plant sample (all its sub-steps), one C_q lookup, and the whole
// 1000 s single-fault scenario in one process. The inputs are a recorded
// closed-loop run of that scenario (MNACC on the plant), so every branch
// taken is one a real run takes.
//
//   bench/windpitch_micro_benchmarks [--benchmark_format=json] [--benchmark_repetitions=N]

#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "windpitch/control/law_config.hpp"
#include "windpitch/plant/plant_runtime.hpp"
#include "windpitch/plant/setup.hpp"
#include "windpitch/study/closed_loop.hpp"

namespace {

using namespace windpitch;

const std::string kConfig = WINDPITCH_CONFIG_DIR;

const plant::Scenario& scenario() {
  static const plant::Scenario s = plant::load_scenario(kConfig + "/scenarios/single_fault.yaml");
  return s;
}

std::unique_ptr<control::PitchLaw> law(const std::string& name) {
  return control::make_law(name, kConfig + "/" + control::default_law_file(name),
                           plant::turbine_constants(scenario().turbine));
}

// What the controller was given and what it answered, sample by sample, in a
// closed-loop run of the whole scenario with MNACC.
struct Recording {
  std::vector<control::ControllerInput> inputs;
  std::vector<std::array<double, 3>> references;
};

const Recording& recording() {
  static const Recording r = [] {
    Recording out;
    const plant::Scenario& s = scenario();
    const double dt = s.turbine.turbine.sample_time_s;
    plant::PlantRuntime p(s, plant::make_wind(s, dt), s.noise_seed);
    auto mnacc = law("mnacc");
    const auto samples = static_cast<std::size_t>(std::lround(s.duration_s / dt));
    for (std::size_t k = 0; k < samples; ++k) {
      const plant::MeasuredSignals& m = p.measure();
      const control::ControllerInput in{p.time_s(), m.rotor_speed_rad_s, m.generator_speed_rad_s,
                                        m.pitch_rad, m.generator_torque_nm, m.electrical_power_w};
      if (k == 0) mnacc->reset(in);
      const control::ControllerOutput o = mnacc->step(in, dt);
      out.inputs.push_back(in);
      out.references.push_back(o.pitch_reference_rad);
      p.command(o.pitch_reference_rad);
      p.step();
    }
    return out;
  }();
  return r;
}

// One step of a law along the recorded run (restarted at its end).
void law_step(benchmark::State& state, const std::string& name) {
  const Recording& r = recording();
  auto l = law(name);
  const double dt = scenario().turbine.turbine.sample_time_s;
  std::size_t k = 0;
  l->reset(r.inputs[0]);
  for (auto _ : state) {
    benchmark::DoNotOptimize(l->step(r.inputs[k], dt));
    if (++k == r.inputs.size()) {
      state.PauseTiming();
      k = 0;
      l->reset(r.inputs[0]);
      state.ResumeTiming();
    }
  }
}
void BM_MnaccStep(benchmark::State& state) { law_step(state, "mnacc"); }
void BM_PiStep(benchmark::State& state) { law_step(state, "pi"); }
void BM_GspiStep(benchmark::State& state) { law_step(state, "gspi"); }
BENCHMARK(BM_MnaccStep);
BENCHMARK(BM_PiStep);
BENCHMARK(BM_GspiStep);

// One plant sample: measure (sensors and noise), the recorded command, and
// the step with all its sub-steps.
void BM_PlantSample(benchmark::State& state) {
  const Recording& r = recording();
  const plant::Scenario& s = scenario();
  const auto wind = plant::make_wind(s, s.turbine.turbine.sample_time_s);
  auto p = std::make_unique<plant::PlantRuntime>(s, wind, s.noise_seed);
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(p->measure());
    p->command(r.references[k]);
    p->step();
    if (++k == r.references.size()) {
      state.PauseTiming();
      k = 0;
      p = std::make_unique<plant::PlantRuntime>(s, wind, s.noise_seed);
      state.ResumeTiming();
    }
  }
}
BENCHMARK(BM_PlantSample);

// One C_q(lambda, beta) lookup at points spread over the operating range.
void BM_CqLookup(benchmark::State& state) {
  const turbine::AeroTable& table = *scenario().turbine.aero;
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> lambda(4.0, 12.0), pitch(deg_to_rad(-2.0), deg_to_rad(30.0));
  std::vector<std::pair<double, double>> points(4096);
  for (auto& q : points) q = {lambda(rng), pitch(rng)};
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(table.coefficient(points[k].first, points[k].second));
    k = (k + 1) & (points.size() - 1);
  }
}
BENCHMARK(BM_CqLookup);

// The whole 1000 s scenario, plant and MNACC in one thread (what `windpitch
// sim` does without writing files).
void BM_SingleFaultScenario(benchmark::State& state) {
  const plant::Scenario& s = scenario();
  const double dt = s.turbine.turbine.sample_time_s;
  const auto wind = plant::make_wind(s, dt);
  const auto samples = static_cast<std::uint64_t>(std::lround(s.duration_s / dt));
  for (auto _ : state) {
    plant::PlantRuntime p(s, wind, s.noise_seed);
    auto mnacc = law("mnacc");
    benchmark::DoNotOptimize(study::run_closed_loop(p, *mnacc, samples, {}));
  }
  state.counters["realtime_factor"] =
      benchmark::Counter(s.duration_s * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_SingleFaultScenario)->Unit(benchmark::kMillisecond)->MinTime(2.0);

}  // namespace

BENCHMARK_MAIN();
