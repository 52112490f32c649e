#include "windpitch/plant/wind.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numeric>
#include <sstream>
#include <stdexcept>

#include "windpitch/random.hpp"
#include "windpitch/plant/rk4.hpp"
#include "windpitch/units.hpp"

namespace windpitch::plant {
namespace {

// y = (b1 s + b0) / (a2 s^2 + a1 s + 1) u, or with a direct term d when the
// numerator is second order too: y = d u + (...). Observable canonical form,
// normalised by a2.
struct SecondOrderFilter {
  double direct = 0, b1 = 0, b0 = 0, a1 = 0, a0 = 0;  // y = direct u + x1; x1' = b1 u + x2 - a1 x1; x2' = b0 u - a0 x1
  State<2> x{0, 0};

  // numerator n2 s^2 + n1 s + n0, denominator d2 s^2 + d1 s + 1.
  static SecondOrderFilter make(double n2, double n1, double n0, double d2, double d1) {
    SecondOrderFilter f;
    f.direct = n2 / d2;
    f.b1 = (n1 - f.direct * d1) / d2;
    f.b0 = (n0 - f.direct) / d2;
    f.a1 = d1 / d2;
    f.a0 = 1.0 / d2;
    return f;
  }
  double output(double u) const { return direct * u + x[0]; }
  void advance(double u, double h) {
    x = rk4_step(x, h, [&](const State<2>& s) { return State<2>{b1 * u + s[1] - a1 * s[0], b0 * u - a0 * s[0]}; });
  }
};

}  // namespace

WindSeries::WindSeries(double sample_time_s, std::vector<double> speeds_m_s)
    : dt_(sample_time_s), speeds_(std::move(speeds_m_s)) {
  if (!(dt_ > 0) || speeds_.empty()) throw std::runtime_error("a wind series needs samples and a positive time step");
  for (double v : speeds_) {
    if (!std::isfinite(v) || v < 0) throw std::runtime_error("a wind series needs finite, non-negative speeds");
  }
}

WindSeries WindSeries::constant(double speed_m_s) { return WindSeries(1.0, {speed_m_s}); }

WindSeries WindSeries::turbulent(const TurbulenceSettings& s, double rotor_radius_m, double duration_s,
                                 double sample_time_s) {
  if (!(s.mean_m_s > 0) || !(s.length_scale_m > 0) || s.turbulence_intensity_percent < 0 || !(s.noise_hold_s > 0)) {
    throw std::runtime_error("turbulence needs a positive mean, length scale and hold time, and TI >= 0");
  }
  const double v = s.mean_m_s, t = s.length_scale_m / (2 * kPi * v), a = rotor_radius_m / v;
  const double gain = s.turbulence_intensity_percent * std::sqrt(s.length_scale_m * v) / 100.0 / std::sqrt(2.0);
  SecondOrderFilter kaimal[2], harmonic[2];
  for (auto& k : kaimal) k = SecondOrderFilter::make(0.0182 * t * t, 1.3653 * t, 0.9846, 1.3463 * t * t, 3.7593 * t);
  harmonic[0] = SecondOrderFilter::make(0, 4.7869 * a, 0.9904, 7.6823 * a * a, 7.3518 * a);
  harmonic[1] = SecondOrderFilter::make(0, 0.2766 * a, 0.0307, 0.3691 * a * a, 1.7722 * a);

  GaussianSource noise(s.seed);
  const double white_gain = 1.0 / std::sqrt(s.noise_hold_s);  // band-limited white noise of unit intensity
  const auto samples = static_cast<std::size_t>(std::ceil(duration_s / sample_time_s)) + 1;
  std::vector<double> speeds(samples);
  double held[2] = {0, 0};
  double next_draw_s = 0;
  for (std::size_t i = 0; i < samples; ++i) {
    const double time = static_cast<double>(i) * sample_time_s;
    if (time + 1e-9 >= next_draw_s) {
      for (double& n : held) n = white_gain * noise.next();
      next_draw_s += s.noise_hold_s;
    }
    double speed = v;
    for (int k = 0; k < 2; ++k) {
      const double turbulence = gain * kaimal[k].output(held[k]);
      speed += harmonic[k].output(turbulence);
      kaimal[k].advance(held[k], sample_time_s);
      harmonic[k].advance(turbulence, sample_time_s);
    }
    speeds[i] = std::max(speed, 0.0);
  }
  return WindSeries(sample_time_s, std::move(speeds));
}

WindSeries WindSeries::load_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open the wind series");
  std::string line;
  int number = 0;
  std::vector<double> times, speeds;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty() || line[0] == '#' || number == 1) continue;  // comments and the header
    std::stringstream cells(line);
    double time = 0, speed = 0;
    char comma = 0;
    if (!(cells >> time >> comma >> speed) || comma != ',') {
      throw std::runtime_error(path + ":" + std::to_string(number) + ": expected 'time_s,wind_m_s'");
    }
    if (!std::isfinite(speed) || speed < 0) {
      throw std::runtime_error(path + ":" + std::to_string(number) + ": wind speed must be finite and >= 0");
    }
    times.push_back(time);
    speeds.push_back(speed);
  }
  if (times.size() < 2) throw std::runtime_error(path + ": a wind series needs at least two rows");
  const double dt = times[1] - times[0];
  for (std::size_t i = 0; i < times.size(); ++i) {
    if (std::abs(times[i] - static_cast<double>(i) * dt - times[0]) > 1e-6 * std::max(1.0, times[i]) ||
        std::abs(times[0]) > 1e-9 || !(dt > 0)) {
      throw std::runtime_error(path + ": times must start at 0 and step uniformly (row " + std::to_string(i + 1) +
                               " does not)");
    }
  }
  return WindSeries(dt, std::move(speeds));
}

double WindSeries::mean() const {
  return std::accumulate(speeds_.begin(), speeds_.end(), 0.0) / static_cast<double>(speeds_.size());
}

double WindSeries::standard_deviation() const {
  const double m = mean();
  double sum = 0;
  for (double v : speeds_) sum += (v - m) * (v - m);
  return std::sqrt(sum / static_cast<double>(speeds_.size()));
}

double WindSeries::minimum() const { return *std::min_element(speeds_.begin(), speeds_.end()); }

WindSeries WindSeries::rescaled(double mean_m_s, double std_m_s) const {
  const double m = mean(), s = standard_deviation();
  if (!(s > 0)) throw std::runtime_error("a constant wind series cannot be given a standard deviation");
  std::vector<double> out(speeds_.size());
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = mean_m_s + (speeds_[i] - m) * (std_m_s / s);
  return WindSeries(dt_, std::move(out));
}

double WindSeries::at(double time_s) const {
  const double position = time_s / dt_;
  if (!(position > 0)) return speeds_.front();
  const auto i = static_cast<std::size_t>(position);
  if (i + 1 >= speeds_.size()) return speeds_.back();
  const double w = position - static_cast<double>(i);
  return (1 - w) * speeds_[i] + w * speeds_[i + 1];
}

double blade_wind_m_s(const RotorWindParameters& p, double hub_wind_m_s, double azimuth_rad) {
  const double v = hub_wind_m_s, r = p.rotor_radius_m, h = p.hub_height_m, al = p.shear_exponent;
  double wind = v;
  if (p.shear) {
    const double c = std::cos(azimuth_rad);
    // Blade-averaged power-law shear, to third order in R/H.
    wind += 2 * v / (3 * r * r) *
            (r * r * r / 3 * al / h * c + r * r * r * r / 4 * al * (al - 1) / (2 * h * h) * c * c +
             r * r * r * r * r / 5 * al * (al - 1) * (al - 2) / (6 * h * h * h) * c * c * c);
  }
  const double psi = azimuth_rad - 2 * kPi * std::floor(azimuth_rad / (2 * kPi));
  if (p.tower_shadow && psi >= kPi / 2 && psi <= 3 * kPi / 2) {
    const double m = 1 + al * (al - 1) * r * r / (8 * h * h);
    const double a2 = p.tower_radius_m * p.tower_radius_m, k2 = p.tower_distance_m * p.tower_distance_m;
    const double r02 = p.blade_root_radius_m * p.blade_root_radius_m, s2 = std::sin(psi) * std::sin(psi);
    wind += m * v / (3 * r * r) *
            (2 * a2 * (r * r - r02) / ((r * r + r02) * s2 + 2 * k2) +
             2 * a2 * k2 * (r02 - r * r) / ((r * r * s2 + k2) * (r02 * s2 + k2)));
  }
  return std::max(wind, 0.0);
}

RotorWind::RotorWind(const RotorWindParameters& p) : shear_(p.shear), tower_shadow_(p.tower_shadow) {
  const double r = p.rotor_radius_m, h = p.hub_height_m, al = p.shear_exponent;
  // blade_wind_m_s's shear term divided by v, as a polynomial in cos(psi).
  const double f = 2 / (3 * r * r);
  shear_c1_ = f * r * r * r / 3 * al / h;
  shear_c2_ = f * r * r * r * r / 4 * al * (al - 1) / (2 * h * h);
  shear_c3_ = f * r * r * r * r * r / 5 * al * (al - 1) * (al - 2) / (6 * h * h * h);
  r2_ = r * r;
  r02_ = p.blade_root_radius_m * p.blade_root_radius_m;
  k2_ = p.tower_distance_m * p.tower_distance_m;
  const double a2 = p.tower_radius_m * p.tower_radius_m;
  shadow_m_ = (1 + al * (al - 1) * r * r / (8 * h * h)) / (3 * r * r);
  shadow_a_ = 2 * a2 * (r2_ - r02_);
  shadow_b_ = 2 * a2 * k2_ * (r02_ - r2_);
}

std::array<double, 3> RotorWind::blades_m_s(double v, double azimuth_rad) const {
  const double c0 = std::cos(azimuth_rad), s0 = std::sin(azimuth_rad);
  constexpr double kCos120 = -0.5, kSin120 = 0.86602540378443864676;
  const double cosines[3] = {c0, c0 * kCos120 - s0 * kSin120, c0 * kCos120 + s0 * kSin120};
  const double sines[3] = {s0, s0 * kCos120 + c0 * kSin120, s0 * kCos120 - c0 * kSin120};
  std::array<double, 3> out;
  for (int i = 0; i < 3; ++i) {
    const double c = cosines[i];
    double wind = v;
    if (shear_) wind += v * c * (shear_c1_ + c * (shear_c2_ + c * shear_c3_));
    if (tower_shadow_ && c <= 0) {  // the blade's lower half turn, psi in [pi/2, 3 pi/2]
      const double s2 = sines[i] * sines[i];
      wind += shadow_m_ * v * (shadow_a_ / ((r2_ + r02_) * s2 + 2 * k2_) + shadow_b_ / ((r2_ * s2 + k2_) * (r02_ * s2 + k2_)));
    }
    out[static_cast<std::size_t>(i)] = std::max(wind, 0.0);
  }
  return out;
}

}  // namespace windpitch::plant
