#pragma once
// Wind: the hub's effective wind speed as a time series, and what each blade
// sees of it at its azimuth (benchmark.md, after Dolan and Lehn 2006).
//
// The turbulent series follows the benchmark's model: two band-limited unit
// white noises (held for 0.05 s), each through the Kaimal-type filter
//   (0.0182 T^2 s^2 + 1.3653 T s + 0.9846) / (1.3463 T^2 s^2 + 3.7593 T s + 1),
//   T = L / (2 pi V), times TI sqrt(L V) / 100 / sqrt(2),
// then through the rotational-sampling filters of the zeroth and third
// harmonics (a = R / V)
//   (4.7869 a s + 0.9904) / (7.6823 a^2 s^2 + 7.3518 a s + 1),
//   (0.2766 a s + 0.0307) / (0.3691 a^2 s^2 + 1.7722 a s + 1),
// whose outputs are added to the mean V. None of it depends on the rotor's
// state, so the whole series is made once, before the run.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace windpitch::plant {

struct TurbulenceSettings {
  double mean_m_s = 17.84;
  double turbulence_intensity_percent = 12.0;  // TI
  double length_scale_m = 600.0;               // L
  double noise_hold_s = 0.05;                  // white-noise sample time
  std::uint64_t seed = 1;
};

// A uniformly sampled wind speed series [m/s]; linear in between samples, held
// at its ends.
class WindSeries {
 public:
  WindSeries(double sample_time_s, std::vector<double> speeds_m_s);
  static WindSeries constant(double speed_m_s);
  // The benchmark's turbulence model over [0, duration], sampled every dt.
  static WindSeries turbulent(const TurbulenceSettings& s, double rotor_radius_m, double duration_s,
                              double sample_time_s);
  // A user's series: CSV with a header, then "time_s,wind_m_s" rows at a uniform
  // time step starting at 0. Throws std::runtime_error naming file and line.
  static WindSeries load_csv(const std::string& path);

  // The same series with its mean and standard deviation set exactly
  // (an affine map of every sample).
  WindSeries rescaled(double mean_m_s, double std_m_s) const;

  double at(double time_s) const;  // allocates nothing
  double sample_time_s() const { return dt_; }
  const std::vector<double>& samples() const { return speeds_; }
  double mean() const;
  double standard_deviation() const;
  double minimum() const;

 private:
  double dt_;
  std::vector<double> speeds_;
};

struct RotorWindParameters {
  double hub_height_m = 87.0;             // H
  double rotor_radius_m = 57.5;           // R
  double shear_exponent = 0.1;            // alpha (power law)
  double tower_radius_m = 2.2;            // a
  double tower_distance_m = 4.7;          // k: rotor plane to tower axis
  double blade_root_radius_m = 1.5;       // r0
  bool shear = true;
  bool tower_shadow = true;
};

// The blade-averaged wind one blade sees at azimuth psi [rad] (0: blade up),
// for hub wind v [m/s]: v + wind shear + tower shadow (benchmark model).
double blade_wind_m_s(const RotorWindParameters& p, double hub_wind_m_s, double azimuth_rad);

// The same for the three blades at once, 120 degrees apart, blade 0 at
// azimuth psi, with the model's constants worked out once and one sine and
// cosine a call: the plant's inner loop calls it 40 times a sample.
class RotorWind {
 public:
  explicit RotorWind(const RotorWindParameters& p);
  std::array<double, 3> blades_m_s(double hub_wind_m_s, double azimuth_rad) const;

 private:
  bool shear_, tower_shadow_;
  double shear_c1_, shear_c2_, shear_c3_;  // shear: v (1 + c1 cos + c2 cos^2 + c3 cos^3)
  double shadow_m_, shadow_a_, shadow_b_;  // tower shadow: v m / (3 R^2) (a / (.) + b / (.)) (see blade_wind_m_s)
  double r2_, r02_, k2_;
};

}  // namespace windpitch::plant
