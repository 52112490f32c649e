# NREL's 5 MW reference turbine, onshore (Jonkman, Butterfield, Musial and
# Scott, NREL/TP-500-38060, 2009): the turbine OpenFAST's and ROSCO's NREL-5MW
# cases model. Its published definition, in the benchmark file's keys; where
# the definition has nothing for a key of this plant, the key says what was
# taken instead. SI units unless a key says otherwise.
name: nrel_5mw

rotor:
  radius_m: 63.0                  # TipRad (126 m rotor)
  air_density_kg_m3: 1.225
  hub_height_m: 90.0

drivetrain:
  rotor_inertia_kg_m2: 38759227.5 # blades and hub about the shaft
  generator_inertia_kg_m2: 534.116        # GenIner, about the high-speed shaft
  torsion_stiffness_nm_per_rad: 8.67637e8 # DTTorSpr
  torsion_damping_nm_s_per_rad: 6.215e6   # DTTorDmp
  rotor_friction_nm_s_per_rad: 0.0        # none in the definition
  generator_friction_nm_s_per_rad: 0.0
  gear_ratio: 97.0                # GBRatio
  efficiency: 1.0                 # GBoxEff 100 %

generator:
  bandwidth_rad_s: 50.0           # the converter's lag: none in the definition; the benchmark's 20 ms
  efficiency: 0.944               # 94.4 %
  rated_power_w: 5.0e6
  nominal_speed_rad_s: 122.909667 # 1173.7 rpm; rated rotor speed 12.1 rpm. Rated torque 43,093.55 N m follows
  torque_mode: constant_nominal   # as the benchmark file (ROSCO's NREL-5MW DISCON.IN holds constant power instead)
  region_switch: true
  region_switch_hysteresis_rad_s: 11.4    # the benchmark's 15 rad/s scaled to this nominal speed
  partial_load_gain_nm_s2: 2.31055        # ROSCO's VS_Rgn2K for this turbine (N m / (rad/s)^2, HSS)

# The definition prescribes no actuator dynamics (OpenFAST applies the demanded
# pitch): the benchmark's healthy second-order actuator is kept, and its
# fault conditions with it.
pitch_actuator:
  normal:           {natural_frequency_rad_s: 11.11, damping_ratio: 0.6}
  hydraulic_leak:   {natural_frequency_rad_s: 3.42,  damping_ratio: 0.9}
  high_air_content: {natural_frequency_rad_s: 5.73,  damping_ratio: 0.45}
  min_pitch_deg: 0.0
  max_pitch_deg: 90.0
  max_rate_deg_s: 8.0
  fault_model: paper

pitch_reference:                  # as the benchmark file (docs/plant.md)
  min_deg: -45.0
  max_deg: 90.0

wind_field:
  shear: true
  shear_exponent: 0.2             # IEC 61400-1 normal wind profile
  tower_shadow: true
  tower_radius_m: 1.935           # tower top diameter 3.87 m
  tower_distance_m: 5.0191        # OverHang
  blade_root_radius_m: 1.5        # HubRad

sensors:
  anemometer_offset_m_s: 0.0
  anemometer_noise_m_s: 0.0

simulation:
  sample_time_s: 0.01
  substeps: 2
  substeps_at_limits: 5

supervision:
  hold_after_s: 0.02
  feather_after_s: 1.0
  feather_rate_deg_s: 5.0
  feather_pitch_deg: 90.0
  resume_after_s: 0.1

# C_q(lambda, beta) as ROSCO's toolbox computed it for this rotor (CCBlade),
# in ROSCO's own file format: config/turbine/README.md gives its provenance.
aero_table: Cp_Ct_Cq.NREL5MW.txt
aero_table_format: rosco
