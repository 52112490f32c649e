# MNACC for NREL's 5 MW turbine (config/turbine/nrel_5mw.yaml): the
# benchmark's file, with each constant that is a property of the turbine
# derived from the turbine file instead of written as the benchmark's number
# (a null drops the inherited number). docs/discon.md runs it.
inherits: ../mnacc.yaml
rotor_speed_limit_rad_s: null
rotor_speed_limit_per_nominal: 1.018   # delta_omega_r: the paper's 1.736 rad/s is 1.018 times the benchmark's nominal speed
torque_pitch_bound_nm_per_rad: null
torque_pitch_bound_to_wind_m_s: 25.0   # L of eq. 10: max |dT_a/dbeta| at full load up to cut-out, from the C_q table (the benchmark's: 5.0e7 N m/rad, the paper's L)
max_generator_torque_nm: null
max_generator_torque_per_nominal: 1.1  # T_g,max of eq. 10: ROSCO's VS_MaxTq for this turbine (the paper's 3.3e4 N m is 1.09 times the benchmark's)
# The reference in the blade's own range: OpenFAST applies any demand (it has
# no pitch stops), and no reference-side fault (eq. 5) is modelled on this
# turbine that the benchmark's -45 deg would be there to compensate.
min_reference_deg: 0.0
