# Transient: the bottom camera sending garbage (NaN, inf, absurd values, noise images) for 2 s in the descent over the H.
include: base.yaml
faults:
  sensor_faults:
    - {sensor: bottom_camera, mode: garbage, start_s: 14.0, duration_s: 2.0}
