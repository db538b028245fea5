# Transient: the front camera sending garbage (NaN, inf, absurd values, noise images) for 2 s in the approach.
include: base.yaml
faults:
  sensor_faults:
    - {sensor: front_camera, mode: garbage, start_s: 6.0, duration_s: 2.0}
