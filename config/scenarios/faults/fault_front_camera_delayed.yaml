# Transient: the front camera 0.5 s late for 2 s in the approach.
include: base.yaml
faults:
  sensor_faults:
    - {sensor: front_camera, mode: delayed, start_s: 6.0, duration_s: 2.0}
