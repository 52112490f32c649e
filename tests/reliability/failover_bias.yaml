# The failover tests' fault scenario: the paper's single-fault scenario
# (Table 2, noise Set 1) with its first fault, the 10 deg pitch-sensor bias,
# moved to 5-15 s, so that a primary killed or stopped at 7-12 s leaves its
# standby to take over during the fault, with the bias learnt while it stood by.
inherits: ../../config/scenarios/single_fault.yaml
name: failover_bias
duration_s: 30
faults:
  - {kind: pitch_bias, start_s: 5, end_s: 15, bias_deg: 10}
turbine: ../../config/turbine/benchmark_4p8mw.yaml  # relative paths are the inheriting file's
