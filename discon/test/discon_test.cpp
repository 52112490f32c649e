// The DISCON library called as ServoDyn calls it (status 0, then 1 each
// step, then -1), on the benchmark plant, against the built-in laws.

#include <gtest/gtest.h>

#include <dlfcn.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "windpitch/control/law_config.hpp"
#include "windpitch/discon/discon_law.hpp"
#include "windpitch/discon/swap_array.hpp"
#include "windpitch/study/closed_loop.hpp"
#include "windpitch/units.hpp"

namespace {

using namespace windpitch;

const std::string kConfig = WINDPITCH_CONFIG_DIR;

std::filesystem::path scratch(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("windpitch-discon-test-" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  return dir / name;
}

void write(const std::filesystem::path& path, const std::string& text) { std::ofstream(path) << text; }

// Each sample's demands of a closed-loop run (float: what the swap array carries).
std::vector<std::array<float, 3>> run(control::PitchLaw& law, const std::string& scenario, double duration_s) {
  plant::Scenario s = plant::load_scenario(kConfig + "/scenarios/" + scenario + ".yaml");
  plant::PlantRuntime plant(s, plant::make_wind(s, 0.01), s.noise_seed);
  std::vector<std::array<float, 3>> demands;
  study::run_closed_loop(plant, law, static_cast<std::uint64_t>(duration_s / 0.01), {},
                         [&](const study::SampleRecord& r) {
                           const auto& p = r.output->pitch_reference_rad;
                           demands.push_back({static_cast<float>(p[0]), static_cast<float>(p[1]),
                                              static_cast<float>(p[2])});
                         });
  return demands;
}

turbine::TurbineConstants benchmark() {
  return plant::turbine_constants(plant::load_turbine(kConfig + "/turbine/benchmark_4p8mw.yaml"));
}

discon::DisconLawSettings library_with(const std::string& infile) {
  return {WINDPITCH_DISCON_LIBRARY, infile, scratch("run").string()};
}

void expect_same_run(const std::string& law, const std::string& scenario, double duration_s) {
  discon::DisconLaw through_discon(library_with(kConfig + "/discon/" + law + ".yaml"), benchmark());
  discon::SinglePrecisionLaw built_in(control::make_law(law, kConfig + "/controller/" + law + ".yaml", benchmark()));
  const auto a = run(through_discon, scenario, duration_s);
  const auto b = run(built_in, scenario, duration_s);
  ASSERT_EQ(a.size(), b.size());
  ASSERT_EQ(a.size(), static_cast<std::size_t>(duration_s / 0.01));
  std::size_t differing = 0, first = a.size();
  float lowest = a[0][0], highest = a[0][0];
  for (std::size_t k = 0; k < a.size(); ++k) {
    if (a[k] != b[k]) {
      ++differing;
      first = std::min(first, k);
    }
    lowest = std::min(lowest, a[k][0]);
    highest = std::max(highest, a[k][0]);
  }
  EXPECT_EQ(differing, 0u) << "first at sample " << first << ": " << a[first][0] << " against " << b[first][0];
  // The run moves the blades (Table 2's faults): the comparison is not of constants.
  EXPECT_GT(highest - lowest, 0.05f);
}

// The whole single-fault scenario: the bias (250-300 s), the effectiveness
// loss, the hydraulic leak and the high air content of Table 2.
TEST(DisconLibrary, MnaccDemandsEqualTheBuiltInMnaccBitForBitOnTheSingleFaultScenario) {
  expect_same_run("mnacc", "single_fault", 1000.0);
}

TEST(DisconLibrary, BaselineDemandsEqualTheBuiltInLaws) {
  expect_same_run("pi", "single_fault", 400.0);
  expect_same_run("gspi", "single_fault", 400.0);
}

// A host's call by hand, as ServoDyn makes it.
struct Host {
  std::array<float, 200> swap{};
  std::array<char, 1025> message{};
  int fail = 0;
  void* handle = nullptr;
  discon::DisconFunction discon = nullptr;
  Host() {
    handle = dlopen(WINDPITCH_DISCON_LIBRARY, RTLD_NOW | RTLD_LOCAL);
    discon = reinterpret_cast<discon::DisconFunction>(dlsym(handle, "DISCON"));
    using namespace discon;
    at(swap.data(), record::communication_interval_s) = 0.01f;
    at(swap.data(), record::blade_count) = 3;
    at(swap.data(), record::message_capacity) = message.size();
    at(swap.data(), record::rotor_speed_rad_s) = 1.7f;
    at(swap.data(), record::generator_speed_rad_s) = 162.0f;
    at(swap.data(), record::measured_generator_torque_nm) = 31000.0f;
    at(swap.data(), record::measured_electrical_power_w) = 4.8e6f;
    at(swap.data(), record::blade1_pitch_rad) = 0.05f;
    at(swap.data(), record::blade2_pitch_rad) = 0.05f;
    at(swap.data(), record::blade3_pitch_rad) = 0.05f;
  }
  ~Host() {
    call(discon::kStatusLastCall, "");
    dlclose(handle);
  }
  int call(int status, const std::string& infile, double time_s = 0) {
    discon::at(swap.data(), discon::record::status) = static_cast<float>(status);
    discon::at(swap.data(), discon::record::time_s) = static_cast<float>(time_s);
    discon::at(swap.data(), discon::record::infile_length) = static_cast<float>(infile.size() + 1);
    discon::at(swap.data(), discon::record::outname_length) = 4;
    message[0] = '\0';
    discon(swap.data(), &fail, infile.c_str(), "out", message.data());
    return fail;
  }
  std::string text() const { return message.data(); }
};

TEST(DisconLibrary, AMissingInfileFailsTheCallNamingTheFile) {
  ASSERT_NE(Host().handle, nullptr) << dlerror();
  Host host;
  const std::string missing = scratch("no-such-file.yaml").string();
  EXPECT_LT(host.call(discon::kStatusFirstCall, missing), 0);
  EXPECT_NE(host.text().find(missing), std::string::npos) << host.text();
  // Nothing was set up: a step after it fails too, and says why.
  EXPECT_LT(host.call(discon::kStatusStep, missing, 0.01), 0);
  EXPECT_NE(host.text().find("before a first call"), std::string::npos) << host.text();
  // Nor does a controller set up before: a failed first call leaves none.
  ASSERT_EQ(host.call(discon::kStatusFirstCall, kConfig + "/discon/pi.yaml"), 0) << host.text();
  EXPECT_LT(host.call(discon::kStatusFirstCall, missing), 0);
  EXPECT_LT(host.call(discon::kStatusStep, missing, 0.01), 0);
  EXPECT_NE(host.text().find("before a first call"), std::string::npos) << host.text();
}

TEST(DisconLibrary, ABadKeyFailsTheCallNamingTheFileAndTheKey) {
  Host host;
  const auto bad_law = scratch("bad_law.yaml");
  write(bad_law, "law: mnac\nlaw_file: " + kConfig + "/controller/mnacc.yaml\nturbine: " + kConfig +
                     "/turbine/benchmark_4p8mw.yaml\n");
  EXPECT_LT(host.call(discon::kStatusFirstCall, bad_law.string()), 0);
  EXPECT_NE(host.text().find(bad_law.string()), std::string::npos) << host.text();
  EXPECT_NE(host.text().find("law"), std::string::npos) << host.text();

  // A bad value inside the law's own file: that file and its key.
  const auto law_file = scratch("bad_mnacc.yaml");
  write(law_file, "inherits: " + kConfig + "/controller/mnacc.yaml\nkappa1: -3\n");
  const auto infile = scratch("bad_law_file.yaml");
  write(infile, "law: mnacc\nlaw_file: " + law_file.string() + "\nturbine: " + kConfig +
                    "/turbine/benchmark_4p8mw.yaml\n");
  EXPECT_LT(host.call(discon::kStatusFirstCall, infile.string()), 0);
  EXPECT_NE(host.text().find(law_file.string()), std::string::npos) << host.text();
  EXPECT_NE(host.text().find("kappa1"), std::string::npos) << host.text();

  // An unknown key: a typo must not leave a default in force.
  const auto typo = scratch("typo.yaml");
  write(typo, "law: pi\nlaw_file: " + kConfig + "/controller/pi.yaml\nturbine: " + kConfig +
                  "/turbine/benchmark_4p8mw.yaml\nsignal_csv: true\n");
  EXPECT_LT(host.call(discon::kStatusFirstCall, typo.string()), 0);
  EXPECT_NE(host.text().find("signal_csv"), std::string::npos) << host.text();
}

TEST(DisconLibrary, RefusesASampleTimeTheLawWasNotDesignedFor) {
  Host host;
  discon::at(host.swap.data(), discon::record::communication_interval_s) = 0.00625f;  // NREL 5 MW's DT
  EXPECT_LT(host.call(discon::kStatusFirstCall, kConfig + "/discon/mnacc.yaml"), 0);
  EXPECT_NE(host.text().find("0.00625"), std::string::npos) << host.text();
  EXPECT_NE(host.text().find("DLL_DT"), std::string::npos) << host.text();

  // A file that designs the law for that interval is accepted.
  const auto infile = scratch("pi_160hz.yaml");
  write(infile, "inherits: " + kConfig + "/discon/pi.yaml\nsample_time_s: 0.00625\n");
  EXPECT_EQ(host.call(discon::kStatusFirstCall, infile.string()), 0) << host.text();
  EXPECT_EQ(host.call(discon::kStatusStep, infile.string(), 0.00625), 0) << host.text();
}

TEST(DisconLibrary, WritesTheLawsSignalsBesideOutnameAndStartsAgainAfterTheLastCall) {
  const auto infile = scratch("signals.yaml");
  write(infile, "inherits: " + kConfig + "/discon/mnacc.yaml\nsignals_csv: true\n");
  const auto outname = scratch("signals_run");
  std::filesystem::remove(outname.string() + ".windpitch.csv");
  {
    discon::DisconLaw law({WINDPITCH_DISCON_LIBRARY, infile.string(), outname.string()}, benchmark());
    run(law, "single_fault", 2.0);
  }  // the last call closes the file
  std::ifstream csv(outname.string() + ".windpitch.csv");
  std::string header, line;
  ASSERT_TRUE(std::getline(csv, header));
  EXPECT_NE(header.find("e1_rad_s"), std::string::npos);
  int rows = 0;
  while (std::getline(csv, line)) ++rows;
  EXPECT_EQ(rows, 200);

  // A second first call after a last call sets up afresh.
  Host host;
  EXPECT_EQ(host.call(discon::kStatusFirstCall, kConfig + "/discon/pi.yaml"), 0) << host.text();
  EXPECT_EQ(host.call(discon::kStatusLastCall, ""), 0);
  EXPECT_EQ(host.call(discon::kStatusFirstCall, kConfig + "/discon/pi.yaml"), 0) << host.text();
  EXPECT_EQ(host.call(discon::kStatusStep, kConfig + "/discon/pi.yaml", 0.01), 0) << host.text();
}

TEST(DisconLibrary, AHostileSampleIsHeldAndWarnedOfNotApplied) {
  Host host;
  ASSERT_EQ(host.call(discon::kStatusFirstCall, kConfig + "/discon/pi.yaml"), 0) << host.text();
  const float demand = discon::at(host.swap.data(), discon::record::blade1_pitch_demand_rad);
  discon::at(host.swap.data(), discon::record::rotor_speed_rad_s) = std::numeric_limits<float>::quiet_NaN();
  EXPECT_EQ(host.call(discon::kStatusStep, "", 0.01), discon::kCallWarning);
  EXPECT_NE(host.text().find("rotor_speed"), std::string::npos) << host.text();
  EXPECT_EQ(discon::at(host.swap.data(), discon::record::blade1_pitch_demand_rad), demand);
  // Held too long (GuardedLaw's 10 samples): towards feather at the turbine
  // file's 5 deg/s, as the plant does when commands stop.
  bool said_silent = false;
  for (int k = 2; k <= 30; ++k) {
    host.call(discon::kStatusStep, "", 0.01 * k);
    said_silent = said_silent || host.text().find("silent") != std::string::npos;
  }
  const double feathered_deg = (discon::at(host.swap.data(), discon::record::blade1_pitch_demand_rad) - demand) / kRadPerDeg;
  EXPECT_GT(feathered_deg, 0.5);
  EXPECT_LE(feathered_deg, 29 * 0.05 + 1e-3);  // at most 5 deg/s for the 29 samples
  EXPECT_TRUE(said_silent);
}

TEST(DisconLaw, AFileThatIsNoDisconLibraryIsRefusedClearly) {
  const auto not_a_library = scratch("not_a_library.so");
  write(not_a_library, "text");
  try {
    discon::DisconLaw law({not_a_library.string(), "", ""}, benchmark());
    FAIL() << "loaded";
  } catch (const discon::DisconError& e) {
    EXPECT_NE(std::string(e.what()).find(not_a_library.string()), std::string::npos) << e.what();
  }
}

// A third party's library: its demands are applied as it makes them, a
// message of blanks is no warning, a warning is counted with its text, and
// a failure ends the run with the library's message.
TEST(DisconLaw, AppliesAThirdPartysDemandsAndPassesOnItsWarningsAndFailures) {
  {
    discon::DisconLaw law({WINDPITCH_FAKE_DISCON, "quiet", scratch("fake").string()}, benchmark());
    plant::Scenario s = plant::load_scenario(kConfig + "/scenarios/single_fault.yaml");
    plant::PlantRuntime plant(s, plant::make_wind(s, 0.01), s.noise_seed);
    double worst = 0;
    int samples = 0;
    study::run_closed_loop(plant, law, 200, {}, [&](const study::SampleRecord& r) {
      for (int blade = 0; blade < 3; ++blade) {
        worst = std::max(worst, std::abs(r.output->pitch_reference_rad[blade] - r.measured->pitch_rad[blade] - 0.01));
      }
      ++samples;
    });
    EXPECT_EQ(law.warnings(), 0u) << law.last_message();
    EXPECT_EQ(samples, 200);
    EXPECT_LT(worst, 1e-6);  // each blade's measured pitch plus 0.01 rad, in single precision
  }
  {
    discon::DisconLaw law({WINDPITCH_FAKE_DISCON, "warn", scratch("fake").string()}, benchmark());
    run(law, "single_fault", 2.0);
    EXPECT_EQ(law.warnings(), 99u);  // the samples after 1 s
    EXPECT_STREQ(law.last_message(), "fake warning");
  }
  discon::DisconLaw law({WINDPITCH_FAKE_DISCON, "fail", scratch("fake").string()}, benchmark());
  try {
    run(law, "single_fault", 2.0);
    FAIL() << "a failed call did not end the run";
  } catch (const discon::DisconError& e) {
    EXPECT_NE(std::string(e.what()).find("fake failure"), std::string::npos) << e.what();
  }
}

}  // namespace
