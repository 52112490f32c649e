# A short run with every kind of fault early, for the lockstep test.
name: lockstep_test
duration_s: 4
initial_condition: {rotor_speed_rad_s: 1.7355, generator_speed_rad_s: 164.87, pitch_deg: 3.0, generator_torque_nm: 32107.0}
wind: {kind: turbulent, mean_m_s: 17.84, turbulence_intensity_percent: 12.0, seed: 13}
noise: {set: 2, seed: 5}
turbine: ../../config/turbine/benchmark_4p8mw.yaml
faults:
  - {kind: pitch_bias, start_s: 0.5, end_s: 1.5, bias_deg: 10, blade_mask: 1}
  - {kind: pitch_effectiveness, start_s: 1.0, end_s: 2.0, effectiveness: 0.7}
  - {kind: pitch_dynamics, start_s: 1.5, end_s: 3.0, alpha_f1: 1.0, alpha_f2: 0.88}
  - {kind: blade_aero_profile, start_s: 2.0, aero_torque_scale: 0.9}
  - {kind: drivetrain_efficiency, start_s: 2.5, efficiency: 0.9215}
