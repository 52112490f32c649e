# A PI on generator speed with gains scheduled on pitch, ROSCO style, from a
# linearisation of this turbine's C_q table at above-rated operating points.
law: gspi
closed_loop_frequency_rad_s: 1.0   # omega_pc: see docs/mnacc.md for the sweep
closed_loop_damping: 0.7           # zeta_pc
schedule_from_wind_m_s: 13.0
schedule_to_wind_m_s: 25.0
# The output's range is the turbine file's pitch_actuator min_pitch_deg and
# max_pitch_deg (keys of the same names here would override it).
