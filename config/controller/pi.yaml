# The benchmark's own full-load pitch controller (benchmark.md), in degrees
# as the benchmark has it.
law: pi
kp_deg_per_rad_s: 4.0      # on the generator speed error [deg per rad/s]
ki_deg_per_rad: 1.0
# The output's range is the turbine file's pitch_actuator min_pitch_deg and
# max_pitch_deg (keys of the same names here would override it).
