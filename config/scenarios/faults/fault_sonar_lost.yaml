# Permanent: the sonar off from the descent over the H on (14 s) for good: no landing is
# expected, only a safe end.
include: base.yaml
faults:
  sensor_faults:
    - {sensor: sonar, mode: off, start_s: 14.0, duration_s: 1000.0}
