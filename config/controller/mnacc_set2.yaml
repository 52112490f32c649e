# MNACC for Table 4's noise Set 2 (rotor speed sigma 0.004 rad/s, pitch 1
# deg): the law of mnacc.yaml with its estimators matched to the noisier
# sensors (docs/results.md says how they were chosen and what they give).
# `windpitch sim` and `windpitch montecarlo` take it for --noise-set 2.
inherits: mnacc.yaml
actuator_observer_pole_rad_s: 30.0   # slower: the pitch sensors are five times noisier
rotor_speed_gp:
  window: 80                # 0.8 s
  length_scale_s: 0.6
  noise_std: 0.004          # Table 4, Set 2
pitch_gp:
  noise_std: 0.0175         # 1 deg
zeta1_initial: 0.6                # with the dead zone the gain no longer drifts up with the noise: start it higher for the ramp out of the lull (docs/mnacc.md)
