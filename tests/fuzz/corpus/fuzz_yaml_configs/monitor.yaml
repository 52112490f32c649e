# windpitch monitor: the limits it checks and how each kind of alarm behaves
# (docs/monitor.md). Units: rad, rad/s, rad/s^2, W, s.
turbine: ../turbine/benchmark_4p8mw.yaml  # omega_r,d, P_g,N, the pitch range, the sample time
rotor_speed_limit_rad_s: 1.736            # delta_omega_r (the paper's Section 8.1)
rotor_acceleration_limit_rad_s2: 0.07     # delta_domega_r
window_s: 10.0                            # the sliding window of the PM statistics
pm_statistics_from_s: 10.0                # the whole-run PM statistics from this simulation time on: the
                                          # paper's x(0) gives PM(0) = 8.07 %, every run's maximum otherwise
# Per kind: severity (info, warning, major, critical); on_delay_s, how long a
# breach must last before the alarm is raised; deadband, how far back inside
# (in the check's unit) the value must be before it returns to normal.
alarms:
  e1_constraint:            {severity: major,    on_delay_s: 0.0,  deadband: 0.001}   # rad/s
  e2_constraint:            {severity: major,    on_delay_s: 0.0,  deadband: 0.005}   # rad/s^2
  rotor_speed_limit:        {severity: critical, on_delay_s: 0.0,  deadband: 0.002}   # rad/s
  rotor_acceleration_limit: {severity: major,    on_delay_s: 0.05, deadband: 0.005}   # rad/s^2
  power_band:               {severity: warning,  on_delay_s: 0.5,  deadband: 4800}    # W (0.1 % of rated)
  measurement_stale:        {severity: major,    on_delay_s: 0.0,  deadband: 0}
  command_stale:            {severity: major,    on_delay_s: 0.0,  deadband: 0}
  plant_lost:               {severity: critical, on_delay_s: 0.0,  deadband: 0}
  controller_lost:          {severity: critical, on_delay_s: 0.0,  deadband: 0}
  controller_changed:       {severity: info,     on_delay_s: 0.0,  deadband: 0}
  value_invalid:            {severity: critical, on_delay_s: 0.0,  deadband: 0}
  pitch_at_limit:           {severity: warning,  on_delay_s: 1.0,  deadband: 0}
  plant_safe_mode:          {severity: critical, on_delay_s: 0.0,  deadband: 0}
  # A sample judged without the controller's state of it (after 200 ms), so
  # without its e1, e2 checks; the on-delay lets a starting loop find its
  # controller.
  controller_state_missing: {severity: major,    on_delay_s: 1.0,  deadband: 0}
