#include "windpitch/turbine/aero_table.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "windpitch/units.hpp"

namespace windpitch::turbine {
namespace {

std::vector<double> parse_numbers(const std::string& line, const std::string& where) {
  std::vector<double> numbers;
  std::stringstream cells(line);
  std::string cell;
  while (std::getline(cells, cell, ',')) {
    try {
      std::size_t used = 0;
      numbers.push_back(std::stod(cell, &used));
      if (cell.find_first_not_of(" \t\r", used) != std::string::npos) throw std::invalid_argument(cell);
    } catch (const std::exception&) {
      throw std::runtime_error(where + ": '" + cell + "' is not a number");
    }
  }
  return numbers;
}

void require_increasing(const std::vector<double>& v, const std::string& what) {
  for (std::size_t i = 1; i < v.size(); ++i) {
    if (!(v[i] > v[i - 1])) throw std::runtime_error(what + " must increase strictly");
  }
  if (v.size() < 2) throw std::runtime_error(what + " needs at least two values");
}

// The segment [i, i+1] to interpolate in (the end segments extrapolate), and
// the weight of point i+1 (below 0 or above 1 when extrapolating).
std::pair<std::size_t, double> segment(const std::vector<double>& grid, double x) {
  const auto upper = std::upper_bound(grid.begin() + 1, grid.end() - 1, x);
  const std::size_t i = static_cast<std::size_t>(upper - grid.begin()) - 1;
  return {i, (x - grid[i]) / (grid[i + 1] - grid[i])};
}

}  // namespace

AeroTable::AeroTable(std::vector<double> tip_speed_ratios, std::vector<double> pitches_rad, std::vector<double> values)
    : lambda_(std::move(tip_speed_ratios)), pitch_rad_(std::move(pitches_rad)), values_(std::move(values)) {
  require_increasing(lambda_, "the tip-speed ratios");
  require_increasing(pitch_rad_, "the pitch angles");
  if (values_.size() != lambda_.size() * pitch_rad_.size()) {
    throw std::runtime_error("the table needs one value per (tip-speed ratio, pitch) pair");
  }
  for (double v : values_) {
    if (!std::isfinite(v)) throw std::runtime_error("the table has a value that is not finite");
  }
}

AeroTable AeroTable::load_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open the aerodynamic table");
  std::string line;
  int number = 0;
  std::vector<double> pitch_rad, lambda, values;
  bool header = true;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty() || line[0] == '#') continue;
    const std::string where = path + ":" + std::to_string(number);
    const auto comma = line.find(',');
    if (comma == std::string::npos) throw std::runtime_error(where + ": expected comma-separated values");
    if (header) {
      for (double deg : parse_numbers(line.substr(comma + 1), where)) pitch_rad.push_back(deg * kRadPerDeg);
      header = false;
      continue;
    }
    const auto row = parse_numbers(line, where);
    if (row.size() != pitch_rad.size() + 1) {
      throw std::runtime_error(where + ": " + std::to_string(row.size() - 1) + " values for " +
                               std::to_string(pitch_rad.size()) + " pitch angles");
    }
    lambda.push_back(row[0]);
    values.insert(values.end(), row.begin() + 1, row.end());
  }
  try {
    return AeroTable(std::move(lambda), std::move(pitch_rad), std::move(values));
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
}

double AeroTable::coefficient(double tip_speed_ratio, double pitch_rad) const {
  const auto [i, u] = segment(lambda_, tip_speed_ratio);
  const auto [j, w] = segment(pitch_rad_, pitch_rad);
  const std::size_t n = pitch_rad_.size();
  const double c00 = values_[i * n + j], c01 = values_[i * n + j + 1];
  const double c10 = values_[(i + 1) * n + j], c11 = values_[(i + 1) * n + j + 1];
  return (1 - u) * ((1 - w) * c00 + w * c01) + u * ((1 - w) * c10 + w * c11);
}

double blade_torque_nm(const AeroTable& table, double air_density_kg_m3, double radius_m, int blade_count,
                       double rotor_speed_rad_s, double wind_m_s, double pitch_rad) {
  if (!(wind_m_s > 0.0)) return 0.0;  // no wind, no lift; avoids lambda = w R / 0
  const double lambda = rotor_speed_rad_s * radius_m / wind_m_s;
  return air_density_kg_m3 * kPi * radius_m * radius_m * radius_m * table.coefficient(lambda, pitch_rad) * wind_m_s *
         wind_m_s / (2.0 * blade_count);
}

}  // namespace windpitch::turbine
