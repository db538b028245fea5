# Transient: the front camera off (publishes nothing) for 2 s in the approach.
include: base.yaml
faults:
  sensor_faults:
    - {sensor: front_camera, mode: off, start_s: 6.0, duration_s: 2.0}
