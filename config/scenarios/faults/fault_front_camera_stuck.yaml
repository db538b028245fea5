# Transient: the front camera stuck (repeats its last reading) for 2 s in the approach.
include: base.yaml
faults:
  sensor_faults:
    - {sensor: front_camera, mode: stuck, start_s: 6.0, duration_s: 2.0}
