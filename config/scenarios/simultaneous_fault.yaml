# The paper's simultaneous-fault scenario (Table 3), noise Set 1.
name: simultaneous_fault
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
faults:
  - {kind: pitch_bias, start_s: 100, end_s: 400, bias_deg: 15}
  - {kind: pitch_dynamics, start_s: 100, end_s: 400, alpha_f1: 0.63, alpha_f2: 0.30, note: pump wear}
  - {kind: pitch_effectiveness, start_s: 500, end_s: 800, effectiveness: 0.5}
  - {kind: pitch_dynamics, start_s: 500, end_s: 800, alpha_f1: 0.81, alpha_f2: 1.0, note: high air content in oil}
  - {kind: pitch_dynamics, start_s: 900, end_s: 1000, alpha_f1: 1.0, alpha_f2: 0.88, note: hydraulic oil leak}
