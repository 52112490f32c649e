#include "windpitch/study/run_files.hpp"

#include "windpitch/units.hpp"

namespace windpitch::study {
namespace {

constexpr const char* kColumns =
    "time_s,wind_m_s,rotor_speed_rad_s,generator_speed_rad_s,pitch0_rad,pitch1_rad,pitch2_rad,"
    "pitch_reference_rad,generator_torque_nm,power_w,pm_percent,e1_rad_s,e1_upper_rad_s,e1_lower_rad_s,"
    "e2_rad_s2,e2_upper_rad_s2,e2_lower_rad_s2,alpha1_rad_s2,alpha2_rad_s3,nussbaum_argument,nussbaum_gain,"
    "theta_f_estimate,rotor_acceleration_rad_s2,rotor_acceleration_estimate_rad_s2,actuator_offset_estimate_rad,"
    "active_faults,mode,alpha1_at_true_e1_rad_s2\n";

}  // namespace

void write_timeseries_header(std::FILE* f) { std::fputs(kColumns, f); }

bool write_timeseries_row(std::FILE* f, const study::SampleRecord& r) {
  const plant::TurbineTruth& t = *r.truth;
  const control::ControllerSignals& s = r.output->signals;
  return std::fprintf(f,
                      "%.2f,%.6g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,"
                      "%.9g,%.9g,%.6g,%.6g,%.6g,%.6g,%u,%s,%.6g\n",
                      r.time_s, t.hub_wind_m_s, t.drivetrain.rotor_speed_rad_s, t.drivetrain.generator_speed_rad_s,
                      t.blades[0].pitch_rad, t.blades[1].pitch_rad, t.blades[2].pitch_rad,
                      r.output->pitch_reference_rad[0], t.generator_torque_nm, t.electrical_power_w, r.pm_percent,
                      s.e1_rad_s, s.e1_upper_rad_s, s.e1_lower_rad_s, s.e2_rad_s2, s.e2_upper_rad_s2, s.e2_lower_rad_s2,
                      s.alpha1_rad_s2, s.alpha2_rad_s3, s.nussbaum_argument, s.nussbaum_gain, s.theta_f_estimate,
                      t.rotor_acceleration_rad_s2, s.rotor_acceleration_estimate_rad_s2, s.actuator_offset_estimate_rad,
                      t.faults.active_mask, plant::to_string(r.mode), r.alpha1_at_true_e1_rad_s2) > 0;
}

nlohmann::json run_summary_json(const study::RunSummary& s, const study::RunLimits& limits,
                                const plant::TurbineSetup& turbine) {
  const auto& t = turbine.turbine;
  return {{"duration_s", static_cast<double>(s.samples) * t.sample_time_s}, {"samples", s.samples},
          {"pm_max_percent", s.pm_max_percent}, {"pm_min_percent", s.pm_min_percent},
          {"pm_mean_percent", s.pm_mean_percent}, {"pm_std_percent", s.pm_std_percent},
          {"constraint_violation_samples", s.constraint_violation_samples},
          {"estimated_constraint_violation_samples", s.estimated_constraint_violation_samples},
          {"violation_samples_with_laws_alpha1", s.violation_samples_with_laws_alpha1},
          {"rotor_speed_limit_rad_s", limits.rotor_speed_limit_rad_s},
          {"pm_statistics_from_s", limits.pm_statistics_from_s},
          {"rotor_speed_over_limit_samples", s.rotor_speed_over_limit_samples},
          {"peak_rotor_speed_rad_s", s.peak_rotor_speed_rad_s}, {"min_rotor_speed_rad_s", s.min_rotor_speed_rad_s},
          {"pitch_travel_deg", rad_to_deg(s.pitch_travel_rad)}, {"reference_travel_deg", rad_to_deg(s.reference_travel_rad)},
          {"reference_step_median_deg", rad_to_deg(s.reference_step_median_rad)},
          {"reference_step_p99_deg", rad_to_deg(s.reference_step_p99_rad)},
          {"reference_step_max_deg", rad_to_deg(s.reference_step_max_rad)}, {"saturated_samples", s.saturated_samples},
          {"finite", s.finite},
          {"rotor_speed_reference_rad_s", turbine::nominal_rotor_speed_rad_s(t.drivetrain, t.generator)},
          {"gear_ratio", t.drivetrain.gear_ratio}, {"rated_power_w", t.generator.rated_power_w}};
}

}  // namespace windpitch::study
