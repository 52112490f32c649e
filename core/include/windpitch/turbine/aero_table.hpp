#pragma once
// The aerodynamic torque coefficient C_q(lambda, beta) from the benchmark's
// table: bilinear inside the grid, linearly extrapolated outside it.

#include <string>
#include <vector>

namespace windpitch::turbine {

class AeroTable {
 public:
  // Reads a CSV: '#' comment lines, a header "lambda\beta_deg,b1,b2,..." with
  // pitch in degrees, then one row per tip-speed ratio. Throws
  // std::runtime_error naming the file, the line and what is wrong.
  static AeroTable load_csv(const std::string& path);
  AeroTable(std::vector<double> tip_speed_ratios, std::vector<double> pitches_rad, std::vector<double> values);

  // C_q [-] at tip-speed ratio lambda [-] and pitch [rad]. Allocates nothing.
  double coefficient(double tip_speed_ratio, double pitch_rad) const;

  const std::vector<double>& tip_speed_ratios() const { return lambda_; }
  const std::vector<double>& pitches_rad() const { return pitch_rad_; }

 private:
  std::vector<double> lambda_;     // strictly increasing
  std::vector<double> pitch_rad_;  // strictly increasing
  std::vector<double> values_;     // row-major: values_[i * pitch count + j] = C_q(lambda_i, pitch_j)
};

// Aerodynamic torque of one of `blade_count` blades [N m] (benchmark.md):
// T_a,i = rho pi R^3 C_q(lambda_i, beta_i) v_i^2 / (2 blade_count).
double blade_torque_nm(const AeroTable& table, double air_density_kg_m3, double radius_m, int blade_count,
                       double rotor_speed_rad_s, double wind_m_s, double pitch_rad);

}  // namespace windpitch::turbine
