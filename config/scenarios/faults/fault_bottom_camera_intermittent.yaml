# Transient: the bottom camera intermittent (0.3 s on, 0.2 s off) for 2 s in the descent over the H.
include: base.yaml
faults:
  sensor_faults:
    - {sensor: bottom_camera, mode: intermittent, start_s: 14.0, duration_s: 2.0, period_s: 0.5, on_fraction: 0.6}
