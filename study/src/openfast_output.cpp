#include "windpitch/study/openfast_output.hpp"

#include <ctime>

#include "windpitch/units.hpp"

namespace windpitch::study {
namespace {

// OpenFAST's names and units (ElastoDyn, InflowWind, ServoDyn output lists).
constexpr const char* kNames = "Time\tWind1VelX\tRotSpeed\tGenSpeed\tBldPitch1\tBldPitch2\tBldPitch3\tGenPwr\tGenTq\n";
constexpr const char* kUnits = "(s)\t(m/s)\t(rpm)\t(rpm)\t(deg)\t(deg)\t(deg)\t(kW)\t(kN-m)\n";
constexpr double kRpmPerRadS = 60.0 / (2.0 * 3.14159265358979323846);

}  // namespace

void write_openfast_header(std::FILE* f, const std::string& description) {
  const std::time_t now = std::time(nullptr);
  char when[64];
  std::strftime(when, sizeof when, "%d-%b-%Y at %H:%M:%S", std::localtime(&now));
  std::fprintf(f, "\nPredictions were generated on %s using windpitch sim (OpenFAST's text output layout)\n\n", when);
  std::fprintf(f, "Description: %s\n\n", description.c_str());
  std::fputs(kNames, f);
  std::fputs(kUnits, f);
}

bool write_openfast_row(std::FILE* f, const study::SampleRecord& r) {
  const plant::TurbineTruth& t = *r.truth;
  return std::fprintf(f, "%10.4f\t%10.4E\t%10.4E\t%10.4E\t%10.4E\t%10.4E\t%10.4E\t%10.4E\t%10.4E\n", r.time_s,
                      t.hub_wind_m_s, t.drivetrain.rotor_speed_rad_s * kRpmPerRadS,
                      t.drivetrain.generator_speed_rad_s * kRpmPerRadS, rad_to_deg(t.blades[0].pitch_rad),
                      rad_to_deg(t.blades[1].pitch_rad), rad_to_deg(t.blades[2].pitch_rad),
                      t.electrical_power_w / 1e3, t.generator_torque_nm / 1e3) > 0;
}

}  // namespace windpitch::study
