# deck_landing/ArdroneBridge: the mission <-> ardrone_autonomy driver bridge (docs/ardrone.md).
# Any other key in its private namespace is an error at start-up.
driver_node: ardrone_driver    # the driver's node: its euler_angle_max, control_vz_max and
                               # control_yaw are read from there when not set here
# euler_angle_max: 0.21        # [rad] tilt of |linear.x| = 1; unset here: the driver's, else 0.21
# control_vz_max: 700          # [mm/s] climb rate of |linear.z| = 1; unset: the driver's, else 700
# control_yaw: 1.75            # [rad/s] yaw rate of |angular.z| = 1; unset: the driver's, else 1.75
yaw_zero_heading_rad: 0.0      # heading (clockwise from north, as psi) at which the driver's yaw
                               # reads 0 [rad]; the estimator takes the yaw from the H anyway
watchdog_timeout_s: 0.5        # no estimate, no navdata or no command for this long: hover [s]
watchdog_rate_hz: 20.0         # the hover is repeated at this rate while the watchdog holds [Hz]
toggle_camera: true            # call ardrone/togglecam to follow camera_channel (false: a replay)
hold_until_connected: true     # subscribe to the driver's sensors once cmd has a publisher and imu,
                               # sonar and both cameras' image_raw subscribers (nothing is missed)
toggle_timeout_s: 1.0          # the wanted camera's images not there this long after a toggle:
                               # the toggle was lost, call it again [s]
video_latency_s: 0.0           # the images' stamps are their arrival: this much earlier is their
                               # capture (measure it on the drone; the simulator's: its latency) [s]
navdata_latency_s: 0.0         # likewise for the IMU and the altitude [s]
min_range_m: 0.05              # the ultrasound's range, for sensor_msgs/Range (REP 117) [m]
max_range_m: 6.0               # [m]
sonar_field_of_view_rad: 0.44  # the ultrasound's cone, for sensor_msgs/Range [rad]
max_stamp_lead_s: 5.0          # a driver stamp this far ahead of this node's clock is rejected [s]
                               # (in lockstep this process's /clock lags the stamps, by seconds)
body_frame: B                  # frame_id of imu
sonar_frame: sonar             # frame_id of sonar
front_camera_frame: front_camera_optical   # frame_id of front_camera/*
bottom_camera_frame: bottom_camera_optical # frame_id of bottom_camera/*
