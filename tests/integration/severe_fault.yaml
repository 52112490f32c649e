# The real-time test's fault scenario: fault-free, but from 20 to 30 s every
# actuator keeps 5 % of its effectiveness, so that the blades cannot pitch far
# enough and the rotor overspeeds: alarms that must be raised, then clear.
inherits: ../../config/scenarios/fault_free.yaml
name: severe_fault
faults:
  - {kind: pitch_effectiveness, start_s: 20, end_s: 30, effectiveness: 0.05}
turbine: ../../config/turbine/benchmark_4p8mw.yaml  # relative paths are the inheriting file's
