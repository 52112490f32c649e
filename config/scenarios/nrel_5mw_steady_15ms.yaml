# NREL's 5 MW turbine in steady 15 m/s wind, no fault, no noise: the check
# of its turbine file against the published rated point (12.1 rpm, 5 MW),
# and the case docs/discon.md runs in OpenFAST (ROSCO's NREL-5MW test case
# with steady wind).
name: nrel_5mw_steady_15ms
turbine: ../turbine/nrel_5mw.yaml
duration_s: 120
initial_condition:                # at the rated point
  rotor_speed_rad_s: 1.2671       # 12.1 rpm
  generator_speed_rad_s: 122.91
  pitch_deg: 10.0
  generator_torque_nm: 43093.55
wind:
  kind: constant
  speed_m_s: 15.0
noise: {set: 0, seed: 1}
faults: []
