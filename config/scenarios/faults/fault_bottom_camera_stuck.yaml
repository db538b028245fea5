# Transient: the bottom camera stuck (repeats its last reading) for 2 s in the descent over the H.
include: base.yaml
faults:
  sensor_faults:
    - {sensor: bottom_camera, mode: stuck, start_s: 14.0, duration_s: 2.0}
