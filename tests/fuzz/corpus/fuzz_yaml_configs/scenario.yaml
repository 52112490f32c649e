# No fault: the paper's wind and initial condition, noise Set 1.
name: fault_free
duration_s: 1000
initial_condition:                # the paper's x(0), Section 8.1
  rotor_speed_rad_s: 1.7355
  generator_speed_rad_s: 164.87
  pitch_deg: 3.0
  generator_torque_nm: 32107.0
wind:                             # the default full-load wind (README.md)
  kind: turbulent
  mean_m_s: 17.84
  turbulence_intensity_percent: 12.0
  length_scale_m: 600.0
  seed: 13
  rescale: {mean_m_s: 17.84, std_m_s: 1.94}
noise: {set: 1, seed: 1}          # Table 4, Set 1
faults: []
