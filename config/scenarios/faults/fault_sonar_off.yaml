# Transient: the sonar off (publishes nothing) for 2 s in the descent over the H.
include: base.yaml
faults:
  sensor_faults:
    - {sensor: sonar, mode: off, start_s: 14.0, duration_s: 2.0}
