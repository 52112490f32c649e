#pragma once
// The aerodynamic torque coefficient C_q(lambda, beta) from the benchmark's
// table: bilinear inside the grid, linearly extrapolated outside it.

#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace windpitch::turbine {

// A strictly increasing grid with a uniform index over it, so that finding
// the segment of a value is one division and at most a step or two, not a
// binary search: the plant looks up C_q 120 times a sample.
class IndexedGrid {
 public:
  explicit IndexedGrid(std::vector<double> points);  // throws unless increasing, at least two points
  // The segment [i, i+1] to interpolate in (the end segments extrapolate) and
  // the weight of point i+1 (below 0 or above 1 when extrapolating).
  std::pair<std::size_t, double> segment(double x) const {
    const std::size_t last_segment = points_.size() - 2;
    std::size_t i = 0;
    if (x >= first_) {  // below the grid (or NaN): the first segment
      const double cell = (x - first_) * per_cell_;
      i = cell >= cells_ ? last_segment : segment_of_cell_[static_cast<std::size_t>(cell)];
      while (i < last_segment && points_[i + 1] <= x) ++i;
      while (i > 0 && points_[i] > x) --i;  // a cell's index rounded up, right below a point
    }
    return {i, (x - points_[i]) * per_width_[i]};
  }
  const std::vector<double>& points() const { return points_; }

 private:
  std::vector<double> points_;
  std::vector<double> per_width_;  // 1 / (points[i+1] - points[i])
  double first_ = 0, per_cell_ = 1, cells_ = 0;  // the index's cells: [first + c / per_cell, first + (c+1) / per_cell)
  std::vector<std::uint32_t> segment_of_cell_;   // the segment holding each cell's start
};

class AeroTable {
 public:
  // Reads a CSV: '#' comment lines, a header "lambda\beta_deg,b1,b2,..." with
  // pitch in degrees, then one row per tip-speed ratio. Throws
  // std::runtime_error naming the file, the line and what is wrong.
  static AeroTable load_csv(const std::string& path);
  // Reads ROSCO's rotor performance file (Cp_Ct_Cq.*.txt, as the ROSCO
  // toolbox writes it): its C_q matrix. Throws as load_csv.
  static AeroTable load_rosco(const std::string& path);
  AeroTable(std::vector<double> tip_speed_ratios, std::vector<double> pitches_rad, std::vector<double> values);

  // C_q [-] at tip-speed ratio lambda [-] and pitch [rad]. Allocates nothing.
  double coefficient(double tip_speed_ratio, double pitch_rad) const {
    const auto [i, u] = lambda_.segment(tip_speed_ratio);
    const auto [j, w] = pitch_rad_.segment(pitch_rad);
    const std::size_t n = pitch_rad_.points().size();
    const double* row = values_.data() + i * n + j;
    const double c00 = row[0], c01 = row[1], c10 = row[n], c11 = row[n + 1];
    return (1 - u) * ((1 - w) * c00 + w * c01) + u * ((1 - w) * c10 + w * c11);
  }

  const std::vector<double>& tip_speed_ratios() const { return lambda_.points(); }
  const std::vector<double>& pitches_rad() const { return pitch_rad_.points(); }

 private:
  IndexedGrid lambda_;
  IndexedGrid pitch_rad_;
  std::vector<double> values_;     // row-major: values_[i * pitch count + j] = C_q(lambda_i, pitch_j)
};

// Aerodynamic torque of one of `blade_count` blades [N m] (benchmark.md):
// T_a,i = rho pi R^3 C_q(lambda_i, beta_i) v_i^2 / (2 blade_count).
inline double blade_torque_nm(const AeroTable& table, double air_density_kg_m3, double radius_m, int blade_count,
                              double rotor_speed_rad_s, double wind_m_s, double pitch_rad) {
  if (!(wind_m_s > 0.0)) return 0.0;  // no wind, no lift; avoids lambda = w R / 0
  const double lambda = rotor_speed_rad_s * radius_m / wind_m_s;
  constexpr double kPi = 3.14159265358979323846;
  return air_density_kg_m3 * kPi * radius_m * radius_m * radius_m * table.coefficient(lambda, pitch_rad) * wind_m_s *
         wind_m_s / (2.0 * blade_count);
}

}  // namespace windpitch::turbine
