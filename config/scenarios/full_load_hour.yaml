# An hour without faults, for what the paper's 1000 s cannot show: the
# default wind's turbulence made for 3600 s, its mean raised from 17.84 to
# 19 m/s so that no lull falls below the 12.97 m/s at which the turbine can
# still hold its speed (at 17.84 m/s the hour dips to 12.1 m/s).
name: full_load_hour
duration_s: 3600
initial_condition:                # the paper's x(0), Section 8.1
  rotor_speed_rad_s: 1.7355
  generator_speed_rad_s: 164.87
  pitch_deg: 3.0
  generator_torque_nm: 32107.0
wind:
  kind: turbulent
  mean_m_s: 17.84
  turbulence_intensity_percent: 12.0
  length_scale_m: 600.0
  seed: 13
  rescale: {mean_m_s: 19.0, std_m_s: 1.94}
noise: {set: 1, seed: 1}          # Table 4, Set 1
faults: []
