# deck_landing/Estimator: the shared estimator (paper Secs. 4.3 and 5.2). Every noise is a standard
# deviation; "/sqrt(Hz)" marks a noise density (continuous white noise). Defaults match the
# simulator's sensor envelope (AR.Drone-like); see docs/estimator.md for the models.
# Each key is a field of the estimator's one list (estimation::fieldList and the wrapper's):
# a key that is none stops the nodelet, naming it; test_estimator_config checks that this file
# holds every field with the structs' default.

publish_rate_hz: 30.0          # state_estimate rate, ROS time (sim time under /clock) [Hz], >= 20
publish_on_detections: false   # instead: one estimate per camera tick, once both detections of the
                               # tick are in (sim_landing.launch sets it for lockstep runs)
one_camera_per_tick: false     # with publish_on_detections: one camera streams at a time (the
                               # mission's camera switching), so a tick's first detection completes it
clock_from_stamps: false       # the clock the filters see: the newest input stamp within
                               # future_tolerance_s (on the timer: or ROS time, if later); ground.launch
                               # sets it: under /clock a loaded machine's clock lags the sensors' stamps
frame_id: L                    # header.frame_id of state_estimate
imu_world_frame: enu           # the IMU's orientation is relative to: enu (REP-103) or ned (frame L)
imu_body_frame: flu            # ... of its body frame: flu (REP-103 base_link) or frd (frame B)
use_camera_info: true          # take the camera models from front_/bottom_camera/camera_info
max_clock_lead_s: 5.0          # an input stamped more than this ahead of this node's clock is rejected
                               # (from_future) and never advances the stamp clock [s]. Under load this
                               # process's /clock lags the stamps by seconds; stamps creeping ahead can
                               # silence valid input for at most this long

# Approach stage (front camera, LEDs)
approach_model: exact          # exact: tilted, rolled pinhole with roll and pitch; paper: Eqs. 14-18
led_pixel_sigma_px: 2.0        # noise of the LED centroid (u, v) [px]
approach:
  acceleration_sigma_mps2: 0.8   # white acceleration of the platform's ground point in the level
                                 # frame [m/s^2/sqrt(Hz)]
  initial_velocity_sigma_mps: 0.5  # velocity std at the first sighting [m/s]
  lost_timeout_s: 1.0            # no accepted LED detection for this long: approach not valid [s]
  gate_nis: 9.21                 # innovation gate, chi-square 2 dof (99%) [-]
  reinit_after_gated: 10         # gated detections in a row that restart the filter [-]

# Landing stage (bottom camera, H), Eqs. 24-27
h_pixel_sigma_px: 1.0          # noise of the H centre (u, v) [px]
h_angle_sigma_rad: 0.02        # noise of the H's angle gamma [rad]
pad_set_angle_rad: 0.0         # delta of Eq. 24: the H's axis from north [rad]
deck_half_size_m: 0.30         # half the plate's side: the sonar sees the deck within it [m]
imu_yaw_offset_rad: 0.0        # north-referenced yaw minus the IMU's yaw at start; the yaw prior
                               # before the first H (its std: kf2/initial_yaw_sigma_rad) [rad]
max_yaw_sigma_rad: 0.2         # yaw_valid while the yaw's std is below this [rad]

# Bad input
horizon_s: 0.5                 # inputs stamped earlier than now - horizon are rejected [s]
future_tolerance_s: 0.02       # inputs stamped later than now + this are rejected [s]
clock_jump_tolerance_s: 0.05   # the clock going back by more than this resets the filters [s]
imu_timeout_s: 0.5             # attitude_valid only with an IMU sample this recent [s]
sonar_timeout_s: 0.5           # altitude_valid only with a sonar reading this recent [s]
sonar_min_range_m: 0.02        # used when a Range message has no valid min_range/max_range [m]
sonar_max_range_m: 6.0         # [m]

# KF1: roll, pitch, and the vertical channel (drone altitude, climb rate, deck heave and its rate,
# accelerometer bias)
kf1:
  attitude_sigma_rad: 0.005      # IMU roll/pitch noise [rad]
  gyro_sigma_radps: 0.002        # gyro noise, drives the attitude prediction [rad/s/sqrt(Hz)]
  attitude_rate_sigma_radps: 1.0 # attitude random walk when the IMU gives no rates [rad/s/sqrt(Hz)]
  sonar_sigma_m: 0.01            # sonar noise [m]
  sonar_gate_nis: 10.83          # sonar innovation gate, chi-square 1 dof (99.9%) [-]
  sonar_reinit_after_gated: 5    # gated readings in a row that mean a new surface [-]
  acceleration_sigma_mps2: 0.05  # noise of the IMU's vertical acceleration [m/s^2/sqrt(Hz)]
  acceleration_sigma_no_imu_mps2: 1.5  # the drone's vertical acceleration without an accelerometer
                                       # [m/s^2/sqrt(Hz)]
  accel_bias_sigma_mps2: 0.1     # accelerometer bias std at start [m/s^2]
  accel_bias_walk_mps2: 0.001    # its random walk [m/s^2/sqrt(s)]
  heave_sigma_m: 0.03            # steady-state std of the deck heave [m] (0: a deck that never heaves)
  heave_period_s: 4.0            # natural period of the heave model (damped oscillator) [s]
  heave_damping: 0.1             # its damping ratio [-] (small: narrow-band heave)
  floor_offset_m: 0.0            # the floor's depth below the deck's mean surface [m]
  initial_vertical_speed_sigma_mps: 0.3  # climb rate std at the first sonar reading [m/s]

# KF2: the H centre (x_l, y_l) in L, its rate, and the yaw
kf2:
  acceleration_sigma_mps2: 0.3   # relative acceleration beyond the IMU's (deck motion, the
                                 # accelerometer's noise; the roll/pitch noise's share, g times
                                 # kf1/attitude_sigma_rad, KF2 adds itself) [m/s^2/sqrt(Hz)]
  acceleration_sigma_no_imu_mps2: 0.5  # the same without the IMU's acceleration [m/s^2/sqrt(Hz)]
  yaw_walk_rad2_per_s: 1.5e-4    # yaw random walk: the IMU's drift, about 12 deg/min [rad^2/s]
  initial_velocity_sigma_mps: 0.5  # velocity std at a fix without a prior [m/s]
  initial_yaw_sigma_rad: 0.5     # std of the IMU's yaw prior before the first H [rad]
  lost_timeout_s: 3.0            # without an accepted H for this long: position_valid false [s]
  gate_nis: 16.27                # innovation gate, chi-square 3 dof at 99.9% (a 95% gate drops
                                 # 1 in 20 good H, the largest innovations: overconfident) [-]
  reinit_after_gated: 10         # gated H in a row that re-initialise the position [-]

# Camera models used until a valid camera_info arrives.
front_camera:
  width_px: 640
  height_px: 360
  axis_depression_rad: 1.308996938995747  # axis 75 deg below x_B (not in camera_info) [rad]
  fov_u_rad: 1.0471975511965976     # 60 deg across u [rad]
  fov_v_rad: 0.5235987755982988     # 30 deg across v [rad]
  u0_px: 320.0
  v0_px: 180.0
bottom_camera:
  width_px: 640
  height_px: 360
  k_over_f: 0.00146                # pixel size over focal length (Eqs. 9-12) [1/px]
  u0_px: 320.0
  v0_px: 180.0
