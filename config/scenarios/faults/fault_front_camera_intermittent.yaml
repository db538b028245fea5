# Transient: the front camera intermittent (0.3 s on, 0.2 s off) for 2 s in the approach.
include: base.yaml
faults:
  sensor_faults:
    - {sensor: front_camera, mode: intermittent, start_s: 6.0, duration_s: 2.0, period_s: 0.5, on_fraction: 0.6}
