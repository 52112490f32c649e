# MNACC for Table 4's noise Set 3 (rotor speed sigma 0.008 rad/s, pitch 2
# deg). Here no regression of the measured rotor speed is both quiet enough
# for e2's bound and fast enough for the loop (docs/results.md), so omega_r
# and its acceleration come from an observer of the drive train, driven by
# the actuator observer's estimate of the blade's pitch and the measured
# generator torque.
# `windpitch sim` and `windpitch montecarlo` take this file for --noise-set 3.
inherits: mnacc.yaml
kappa2: 12.0                        # the observer's estimate lags less than the regression: more gain on e2
actuator_observer_pole_rad_s: 11.0  # slower: the pitch sensors are ten times noisier than Set 1's
rotor_observer: speed_and_torque_rate  # the wind's torque and its rate: a ramp of it followed without lag (docs/mnacc.md)
rotor_observer_pole_rad_s: 3.0      # triple pole; faster passes more noise into e2, and more travel (docs/mnacc.md)
nominal_torque_pitch_slope_at_wind_m_s: 17.84  # K = dT_a/dbeta at the full-load point of the mean wind, from the C_q table (-5.86e5 N m/deg at 11.2 deg)
pitch_gp:
  noise_std: 0.035                  # 2 deg (not used while the observer runs)
zeta1_initial: 0.6                  # as Set 2: the dead zone holds the gain, so it starts higher (docs/mnacc.md)
# |alpha_1| at most this near e1's bound, below e2's 0.05: with the rotor
# observer's lag under Set 3's speed noise, e1 can near its bound in a gust,
# and at 0.07 e2 then asked a deceleration no blade gives in time
# (docs/mnacc.md, "The guard"; 0.025 to 0.04 measured, the middle taken).
rotor_acceleration_limit_rad_s2: 0.035
# The end of a fault that the actuator observer carries as an offset (Table
# 2's bias at 300 s) is found by a likelihood-ratio test on the measured
# pitch, not waited for at the observer's 11 rad/s (docs/mnacc.md, "The
# offset-return detector").
offset_return: glrt                     # off: the observer alone finds the end
offset_return_threshold: 20             # log-likelihood ratio; 15 to 20 measured (docs/mnacc.md)
offset_return_window_s: 0.4             # onsets tested: the last 0.4 s
offset_return_pitch_noise_deg: 1.155    # the collective of three 2 deg sensors: 2 / sqrt(3)
offset_return_min_offset_deg: 3         # smaller offsets end within the observer's own reach
offset_return_offset_smoothing_s: 1.0   # the kept offset: the estimate over about a second
