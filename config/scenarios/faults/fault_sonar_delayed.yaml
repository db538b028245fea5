# Transient: the sonar 0.5 s late for 2 s in the descent over the H.
include: base.yaml
faults:
  sensor_faults:
    - {sensor: sonar, mode: delayed, start_s: 14.0, duration_s: 2.0}
