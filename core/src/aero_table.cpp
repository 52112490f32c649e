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

// Whitespace-separated numbers (ROSCO's tables).
std::vector<double> parse_spaced_numbers(const std::string& line, const std::string& where) {
  std::vector<double> numbers;
  std::istringstream cells(line);
  std::string cell;
  while (cells >> cell) {
    try {
      std::size_t used = 0;
      numbers.push_back(std::stod(cell, &used));
      if (used != cell.size()) throw std::invalid_argument(cell);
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

}  // namespace

IndexedGrid::IndexedGrid(std::vector<double> points) : points_(std::move(points)) {
  require_increasing(points_, "a grid's points");
  // Cells no wider than the narrowest segment: a cell then meets at most two
  // segments, and the one of its start is the one of a value in it or the
  // one just before.
  double narrowest = points_[1] - points_[0];
  for (std::size_t i = 2; i < points_.size(); ++i) narrowest = std::min(narrowest, points_[i] - points_[i - 1]);
  first_ = points_.front();
  per_cell_ = 1 / narrowest;
  const auto cells = static_cast<std::size_t>(std::ceil((points_.back() - first_) * per_cell_)) + 1;
  cells_ = static_cast<double>(cells);
  segment_of_cell_.resize(cells);
  for (std::size_t i = 0; i + 1 < points_.size(); ++i) per_width_.push_back(1 / (points_[i + 1] - points_[i]));
  std::size_t i = 0;
  for (std::size_t c = 0; c < cells; ++c) {
    const double start = first_ + static_cast<double>(c) / per_cell_;
    while (i + 2 < points_.size() && points_[i + 1] <= start) ++i;
    segment_of_cell_[c] = static_cast<std::uint32_t>(i);
  }
}

AeroTable::AeroTable(std::vector<double> tip_speed_ratios, std::vector<double> pitches_rad, std::vector<double> values)
    : lambda_((require_increasing(tip_speed_ratios, "the tip-speed ratios"), std::move(tip_speed_ratios))),
      pitch_rad_((require_increasing(pitches_rad, "the pitch angles"), std::move(pitches_rad))),
      values_(std::move(values)) {
  if (values_.size() != lambda_.points().size() * pitch_rad_.points().size()) {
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

AeroTable AeroTable::load_rosco(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open the rotor performance table");
  // Sections, each a '#' title and its numbers: the pitch vector [deg], the
  // TSR vector, the wind speeds, then the C_p, C_t and C_q matrices (a row
  // per TSR, a column per pitch).
  enum class Section { none, pitch, tsr, other, torque } section = Section::none;
  std::vector<double> pitch_rad, lambda, values;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos) continue;
    if (line[first] == '#') {
      const auto has = [&line](const char* words) { return line.find(words) != std::string::npos; };
      section = has("Pitch angle vector") ? Section::pitch
                : has("TSR vector")        ? Section::tsr
                : has("Torque coef")       ? Section::torque
                                           : Section::other;
      continue;
    }
    const std::string where = path + ":" + std::to_string(number);
    const std::vector<double> row = parse_spaced_numbers(line, where);
    switch (section) {
      case Section::pitch:
        for (double deg : row) pitch_rad.push_back(deg * kRadPerDeg);
        break;
      case Section::tsr: lambda.insert(lambda.end(), row.begin(), row.end()); break;
      case Section::torque:
        if (row.size() != pitch_rad.size()) {
          throw std::runtime_error(where + ": " + std::to_string(row.size()) + " torque coefficients for " +
                                   std::to_string(pitch_rad.size()) + " pitch angles");
        }
        values.insert(values.end(), row.begin(), row.end());
        break;
      case Section::none: throw std::runtime_error(where + ": numbers before the first '#' section title");
      case Section::other: break;
    }
  }
  if (values.empty()) throw std::runtime_error(path + ": no '# Torque coefficient' section");
  if (values.size() != lambda.size() * pitch_rad.size()) {
    throw std::runtime_error(path + ": the torque coefficient matrix has " + std::to_string(values.size() / std::max<std::size_t>(pitch_rad.size(), 1)) +
                             " rows for " + std::to_string(lambda.size()) + " tip-speed ratios");
  }
  try {
    return AeroTable(std::move(lambda), std::move(pitch_rad), std::move(values));
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
}

}  // namespace windpitch::turbine
