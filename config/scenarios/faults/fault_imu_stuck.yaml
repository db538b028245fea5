# Transient: the IMU stuck (repeats its last reading) for 2 s in the descent over the H.
include: base.yaml
faults:
  sensor_faults:
    - {sensor: imu, mode: stuck, start_s: 14.0, duration_s: 2.0}
