# The gain-scheduled PI for NREL's 5 MW turbine in OpenFAST: ROSCO's tuning
# for this turbine (a 0.2 rad/s, critically damped pitch loop; a first-order
# low-pass on the measured speeds at ROSCO's F_LPFCornerFreq). The
# benchmark's 1 rad/s and unfiltered speeds (../gspi.yaml) excite OpenFAST's
# flexible drive train and blades (docs/discon.md); the schedule itself is
# designed from the turbine file's C_q table, as ever.
inherits: ../gspi.yaml
closed_loop_frequency_rad_s: 0.2
closed_loop_damping: 1.0
speed_filter: {low_pass_corner_rad_s: 1.5708}
