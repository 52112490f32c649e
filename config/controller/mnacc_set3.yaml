# MNACC for Table 4's noise Set 3 (rotor speed sigma 0.008 rad/s, pitch 2
# deg): the best estimators found, which do not regulate every run
# (docs/results.md). `windpitch sim` and `windpitch montecarlo` take it for
# --noise-set 3.
inherits: mnacc.yaml
actuator_observer_pole_rad_s: 30.0
rotor_speed_gp:
  window: 100               # 1 s
  length_scale_s: 0.6
  noise_std: 0.008          # Table 4, Set 3
pitch_gp:
  noise_std: 0.035          # 2 deg
