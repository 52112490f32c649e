# windpitch's DISCON library in bridge mode: the host (OpenFAST) is the plant
# of the distributed system. Each call's measurements go on the bus as this
# turbine's Measurement; the `windpitch controller` service's PitchCommand for
# that sample is the demand (docs/discon.md). No law here: the controller's
# is. DDS stays on loopback, as every shipped configuration (config/dds).
turbine: ../turbine/benchmark_4p8mw.yaml   # its sample time, pitch reference range and converter torque
bridge:
  dds: fastdds                # or cyclonedds; the controller may run on either
  domain_id: 0
  turbine_id: 1
  timeout_s: 0.05             # a sample's command; past it the last demand is held, and the call warns
  connect_timeout_s: 10       # the controller's first appearance; past it the first call fails
  truth_readers: 0            # monitors to wait for before the first sample (1: one judges every sample)
  # secure: ../security/...   # DDS Security: a directory as scripts/make-security writes (docs/security.md)
