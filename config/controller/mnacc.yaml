# MNACC (the paper's Sections 3 to 8.1). Rad and rad/s unless a key says
# otherwise. docs/mnacc.md explains every choice that is not the paper's.
law: mnacc
kappa1: 0.1                # Section 8.1 (from OP, eq. 47)
kappa2: 4.0
sigma_f1: 10.0             # eq. 21
sigma_f2: 10.0
e1_constraint:             # eq. 40, on e1 [rad/s]
  phi: 0.02                # decay rate [1/s]
  b_upper: 0.02
  b_lower: 0.02
  epsilon: 0.001           # Remark 2
  start_margin: 0.04       # added to e1(0) in a_up/a_low: the rise the plant cannot avoid (docs/mnacc.md)
e2_constraint:             # eq. 40, on e2 [rad/s^2]
  phi: 0.02
  b_upper: 0.05
  b_lower: 0.05
  epsilon: 0.001
  start_margin: 0.1        # likewise for e2(0)
rotor_speed_limit_rad_s: 1.736         # delta_omega_r (Algorithm 1; the monitor's limit)
rotor_acceleration_limit_rad_s2: 0.07  # delta_domega_r
zeta1_initial: 0.4         # not in the paper (docs/mnacc.md, pitfall 1): N(0.4) = 0.147 (docs/mnacc.md)
warm_up_samples: 0         # samples of holding the pitch before the law starts (0: from the first sample)
theta_initial: 0.0         # not in the paper
zeta1_leak_per_s: 0.0      # 0: eq. 34 as printed
zeta1_dead_zone_rad_s2: 0.04  # zeta_1 adapts only while |e2| is above this: the noise alone would drive it, and the loop gain, up until N(zeta_1) turns (docs/mnacc.md)
zeta1_rate_limit_per_s: 0.1  # with the guard: |d zeta_1/dt| at most this (docs/mnacc.md)
# model_incremental: beta_ref = beta_hat + N alpha_2, beta_hat the pitch of a
# healthy actuator model; incremental: beta_s + N alpha_2; as_printed: N alpha_2;
# integrating: d beta_ref/dt = (w_n / 2 zeta) N alpha_2 (docs/mnacc.md)
output: model_incremental
# The model_incremental reading's actuator observer (docs/mnacc.md): off, or
# input_offset, an observer that estimates the actuator's input offset from
# the measured pitch; its triple pole [rad/s], and the estimate's limit.
actuator_observer: input_offset
actuator_observer_pole_rad_s: 40.0
actuator_offset_limit_deg: 40.0   # the 15 deg bias of Table 3 acts as 36 deg under eq. 49 as printed (docs/mnacc.md)
guard: true                # hold |e_i / delta_i| below chi_max; no adaptation while saturated
chi_max: 0.99
min_reference_deg: -45.0
max_reference_deg: 90.0
torque_pitch_bound_nm_per_rad: 5.0e7   # L of eq. 10: |dT_a/dbeta| <= L in full load
max_generator_torque_nm: 3.3e4         # T_g,max of eq. 10
regressed_rotor_speed: true  # e1 from the regression's omega_r (its posterior mean), not the raw sample
rotor_observer: off  # speed, speed_and_torque_rate: omega_r and its acceleration from a drive-train observer instead (mnacc_set3.yaml)
rotor_speed_gp:            # the Gaussian-process regression of omega_r,s
  window: 60              # 0.6 s: noise gain 0.0084 rad/s^2 for sigma 0.002, lag about 0.07 s
  length_scale_s: 0.4
  signal_std: 0.01
  noise_std: 0.002         # Table 4, Set 1
  mean_degree: 1
pitch_gp:                  # the second derivative of beta_s, for f_1
  window: 20
  length_scale_s: 0.2
  signal_std: 0.02
  noise_std: 0.0035        # 0.2 deg
  mean_degree: 2
