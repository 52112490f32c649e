# The benchmark's own full-load pitch controller (benchmark.md), in degrees
# as the benchmark has it.
law: pi
kp_deg_per_rad_s: 4.0      # on the generator speed error [deg per rad/s]
ki_deg_per_rad: 1.0
min_pitch_deg: -2.0
max_pitch_deg: 90.0
