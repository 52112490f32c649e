# The 4.8 MW wind turbine benchmark (Odgaard, Stoustrup and Kinnaert, IFAC
# Safeprocess 2009; IEEE TCST 21(4), 2013). Values from the benchmark's
# published parameter script FDIBenchMarkData.m (a public copy:
# github.com/alexandru-cohal/Thesis-WindTurbineFaultDetectionAndIsolation,
# code/) and docs/plant.md; SI units
# unless a key says otherwise (degrees where the benchmark and the paper use
# them).
name: benchmark_4p8mw

rotor:
  radius_m: 57.5                  # R
  air_density_kg_m3: 1.225        # rho
  hub_height_m: 87.0              # H

drivetrain:
  rotor_inertia_kg_m2: 55.0e6     # J_r
  generator_inertia_kg_m2: 390.0  # J_g
  torsion_stiffness_nm_per_rad: 2.7e9     # K_dt
  torsion_damping_nm_s_per_rad: 775.49    # B_dt
  rotor_friction_nm_s_per_rad: 7.11       # B_r
  generator_friction_nm_s_per_rad: 45.6   # B_g
  gear_ratio: 95.0                # N_g
  efficiency: 0.97                # eta_dt

generator:
  bandwidth_rad_s: 50.0           # alpha_gc: time constant 20 ms
  efficiency: 0.98                # eta_g
  rated_power_w: 4.8e6            # P_r
  nominal_speed_rad_s: 162.0      # omega_g,N
  # constant_nominal: T_g,ref = T_g,N, the paper's full-load operation;
  # constant_power: T_g,ref = P_r / (eta_g omega_g), the benchmark controller's.
  torque_mode: constant_nominal
  # The benchmark's region switch: partial load (T_g,ref = K_opt omega_g^2)
  # below omega_g,N - 15 rad/s, full load again at omega_g,N or rated power.
  region_switch: true
  region_switch_hysteresis_rad_s: 15.0   # Omega_delta
  partial_load_gain_nm_s2: 1.2171         # K_opt = 0.5 rho pi R^5 C_p,max eta_dt / N_g^3 / lambda_opt^3

pitch_actuator:                   # second order (paper eq. 4); faults: eqs. 5, 6, 49
  normal:           {natural_frequency_rad_s: 11.11, damping_ratio: 0.6}
  hydraulic_leak:   {natural_frequency_rad_s: 3.42,  damping_ratio: 0.9}   # D(w_n^2) of eq. 49
  high_air_content: {natural_frequency_rad_s: 5.73,  damping_ratio: 0.45}  # D(w_n zeta) of eq. 49
  min_pitch_deg: -2.0
  max_pitch_deg: 90.0
  max_rate_deg_s: 8.0             # the benchmark has none; NREL 5 MW's 8 deg/s; 0: no limit
  # paper: eqs. 6 and 49 as printed (a dynamic change scales the bias and can
  # reverse the sign of an effectiveness-lost actuator); benchmark: the
  # benchmark's blend, steady pitch = beta_u. docs/plant.md shows both.
  fault_model: paper

# The allowed range of the pitch reference, apart from the blade's own range:
# the paper's bias and effectiveness faults act on the reference (eq. 5), and
# compensating them needs a reference below -2 deg (docs/plant.md).
pitch_reference:
  min_deg: -45.0
  max_deg: 90.0

wind_field:                       # what each blade sees at its azimuth (Dolan and Lehn)
  shear: true
  shear_exponent: 0.1             # power law
  tower_shadow: true
  tower_radius_m: 2.2             # a
  tower_distance_m: 4.7           # k: rotor plane to tower axis
  blade_root_radius_m: 1.5        # r0

sensors:                          # noise standard deviations come from the scenario's set (Table 4)
  anemometer_offset_m_s: 1.5      # the benchmark's anemometer reads this much high
  anemometer_noise_m_s: 0.0

simulation:
  sample_time_s: 0.01             # measurements and commands at 100 Hz
  substeps: 2                     # RK4 steps of 5 ms per sample (plant/test/step_convergence_test.cpp says why)
  substeps_at_limits: 5           # of which each is cut into this many (1 ms) where a blade meets a rate or position limit

supervision:                      # when commands stop coming
  hold_after_s: 0.02              # hold the last reference
  feather_after_s: 1.0            # then ramp towards feather
  feather_rate_deg_s: 5.0
  feather_pitch_deg: 90.0
  resume_after_s: 0.1             # fresh commands this long end the safe mode

aero_table: cq_table.csv          # C_q(lambda, beta_deg), relative to this file
