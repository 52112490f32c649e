# MNACC exactly as the paper prints it, for comparison with the law the
# project runs (mnacc.yaml; docs/mnacc.md says what differs and why): eq. 18's
# output beta_ref = N(zeta_1) alpha_2, eqs. 40 to 42 with a = e(0), eqs. 21,
# 33 and 34, Section 8.1's constants, zeta_1(0) = theta_F(0) = 0, e1 from the
# raw measured rotor speed. No guard, no start margins, no observers; the
# reference is held to the blade's own range only. Where the paper is silent,
# the plainest choice: the acceleration by a Gaussian-process regression with a
# zero prior mean (eq. 11), and L and T_g,max of eq. 10 as in mnacc.yaml.
# windpitch sim --law mnacc_as_printed runs it; it loses the rotor.
law: mnacc_as_printed
kappa1: 0.1                # Section 8.1
kappa2: 4.0
sigma_f1: 10.0             # eq. 21
sigma_f2: 10.0
e1_constraint:             # eq. 40, on e1 [rad/s]
  phi: 0.02
  b_upper: 0.02
  b_lower: 0.02
  epsilon: 0.001           # Remark 2
  start_margin: 0.0        # a = e(0)
e2_constraint:             # eq. 40, on e2 [rad/s^2]
  phi: 0.02
  b_upper: 0.05
  b_lower: 0.05
  epsilon: 0.001
  start_margin: 0.0
rotor_speed_limit_rad_s: 1.736         # delta_omega_r (for Algorithm 1 and the monitor; not in the law)
rotor_acceleration_limit_rad_s2: 0.07  # delta_domega_r (used by the guard only, which is off)
zeta1_initial: 0.0         # not given by the paper; 0 is the plainest reading
warm_up_samples: 0
theta_initial: 0.0
zeta1_leak_per_s: 0.0      # eq. 34 as printed
output: as_printed         # eq. 18: beta_ref = N(zeta_1) alpha_2
actuator_observer: off
guard: false
chi_max: 0.99              # unused without the guard
min_reference_deg: -2.0    # the blade's range (benchmark.md)
max_reference_deg: 90.0
torque_pitch_bound_nm_per_rad: 5.0e7   # L of eq. 10 (not given by the paper; docs/mnacc.md)
max_generator_torque_nm: 3.3e4         # T_g,max of eq. 10 (likewise)
regressed_rotor_speed: false  # e1 = omega_r,s - omega_r,d (eq. 11)
rotor_observer: off
rotor_speed_gp:            # "a Gaussian regression of omega_r,s" (eq. 11)
  window: 60
  length_scale_s: 0.4
  signal_std: 0.01
  noise_std: 0.002         # Table 4, Set 1
  mean_degree: 0           # a zero prior mean
pitch_gp:
  window: 20
  length_scale_s: 0.2
  signal_std: 0.02
  noise_std: 0.0035
  mean_degree: 0
