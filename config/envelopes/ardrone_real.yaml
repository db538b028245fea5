# A real AR.Drone 2.0 in the paper's setup, as far as published numbers go: the paper's own sensor
# envelope (paper_lab.yaml) plus what a real drone does and the simulator's defaults leave out.
# Every number names its source; "assumed" marks a number no source gives (a judgement, to be
# replaced by a measurement). Sources:
#   [paper]   Wang & Bai (2017), J Intell Robot Syst: the system this project reproduces.
#   [sdk]     Parrot, AR.Drone SDK 2.0 Developer Guide, and the ardrone_autonomy driver's
#             documented parameter defaults (euler_angle_max, control_vz_max, control_yaw).
#   [tum]     Engel, Sturm, Cremers (2012/2014), "Camera-based navigation of a low-cost
#             quadrocopter" / "Scale-aware navigation ...": the identified AR.Drone motion model of
#             tum_ardrone's EKF (constants c1..c8) and its measured delays.
#   [parrot]  Parrot's AR.Drone 2.0 specification: mass, cameras.
# Use it as a scenario's include, after the experiment's own file:
#   include: [landing_stationary.yaml, ../envelopes/ardrone_real.yaml]
include: paper_lab.yaml

drone:
  mass_kg: 0.42                        # [parrot] 420 g with the indoor hull
  max_tilt_rad: 0.21                   # [sdk] euler_angle_max default 0.21 rad (12 deg; range 0-0.52)
  max_yaw_rate_radps: 1.75             # [sdk] control_yaw default 1.75 rad/s (100 deg/s)
  max_vertical_speed_mps: 0.7          # [sdk] control_vz_max default 700 mm/s
  attitude_time_constant_s: 0.1        # [tum] roll/pitch: d(phi)/dt = c3 (u - phi), c3 = 10 1/s
  yaw_rate_time_constant_s: 0.1        # [tum] yaw rate: c5 = 10 1/s
  vertical_speed_time_constant_s: 0.71 # [tum] vertical speed: c7 = 1.4 1/s
  horizontal_drag_n_s_per_m: 0.244     # [tum] dv/dt = c1 (c2 F - v), c1 = 0.58 1/s: c1 x mass 0.42 kg
  # The firmware's hover: ardrone_autonomy documents that a cmd_vel of all zeros puts the drone in
  # its hover mode, which holds the ground speed the bottom camera's optical flow estimates at zero
  # [sdk]; the loop's time constants are assumed (the firmware's are not published).
  hover_mode: true                     # [sdk]
  hover_velocity_time_constant_s: 0.3  # assumed
  hover_integral_time_s: 1.0           # assumed
  optical_flow:
    rate_hz: 60.0                      # [parrot] the bottom camera's 60 frames per second
    noise_std_mps: 0.05                # assumed: a few cm/s of flow noise per frame
    bias_walk_mps_per_sqrt_s: 0.001    # assumed: a hover drifts about 0.27 m (1 std) a minute
  command_link:
    latency_s: 0.1                     # [tum] the control delay tum_ardrone assumes: 50 ms + the
                                       # navdata ping (about 50 ms over Wi-Fi)
    latency_jitter_s: 0.02             # assumed: Wi-Fi's jitter
    rate_hz: 33.3                      # [sdk] AT*PCMD commands are sent every 30 ms
    loss_hover_s: 2.0                  # assumed from the SDK's communication watchdog: without
                                       # commands the drone falls back to its hover


imu:
  # [parrot] AR.Drone 2.0: 3-axis gyroscope (2000 deg/s), 3-axis accelerometer (+-50 mg precision);
  # the firmware's flat trim before takeoff removes most of the turn-on bias: what is left is assumed.
  gyro_bias_std_radps: 0.005               # assumed: 0.3 deg/s left after calibration
  gyro_bias_walk_radps_per_sqrt_s: 0.0005  # assumed: MEMS-class bias instability
  accel_bias_std_mps2: 0.05                # assumed: 5 mg after flat trim (the raw spec is 50 mg)
  accel_bias_walk_mps2_per_sqrt_s: 0.002   # assumed
  misalignment_std_rad: 0.0087             # assumed: 0.5 deg between the IMU board and the hull
sonar:
  beam_cone: true                          # [parrot] an ultrasound altimeter (40 kHz) hears the
                                           # nearest echo in its beam, not along a line
  field_of_view_rad: 0.35                  # assumed: a 20 deg beam (the simulator's default)
faults:
  sonar_dropout_probability: 0.01          # assumed: 1 reading in 100 without echo


cameras:
  # Neither camera is calibrated in the paper: the estimator uses the nominal model (Sec. 4.1,
  # Eqs. 7-12). How far a real AR.Drone 2.0 camera is from it is assumed, at magnitudes typical
  # of calibrating these cameras: a few % of focal length, a few pixels of principal point, the
  # front camera's wide lens visibly barrel-distorted, the bottom one less.
  front:
    focal_error: 0.03                      # assumed
    principal_point_offset_px: [4.0, -3.0] # assumed
    distortion_k1: -0.25                   # assumed: the 92 deg wide-angle lens [parrot]
    distortion_k2: 0.05                    # assumed
    misalignment_rad: [0.0087, -0.0087, 0.0] # assumed: 0.5 deg
    exposure_s: 0.008                      # assumed: indoor exposure of a small sensor
    jpeg_quality: 60                       # JPEG fallback for the 720p H.264 stream [parrot]; assumed quality
  bottom:
    focal_error: -0.02                     # assumed
    principal_point_offset_px: [-3.0, 2.0] # assumed
    distortion_k1: -0.08                   # assumed: the 64 deg bottom lens [parrot]
    distortion_k2: 0.0
    misalignment_rad: [0.0087, 0.0087, 0.0052] # assumed: 0.5, 0.5, 0.3 deg
    exposure_s: 0.008                      # assumed
    jpeg_quality: 60                       # JPEG fallback, as the front
    sensor_scale: 0.5                      # [parrot] the bottom camera is QVGA (320x240, 60 fps),
                                           # carried scaled up in the 640x360 stream
faults:
  # faults.latency_jitter_s stays 0 here: with it, a control period may release no frame or two,
  # which the ROS simulator's lockstep cannot wait on, and a trial would no longer repeat row for row.
  frame_time_jitter_s: 0.002               # assumed: 2 ms of capture-clock jitter

# Wind: none. The paper flew indoors [paper, Sec. 6] and so does this envelope; over a real deck,
# add e.g. wind: {steady_mps: [0.9, 0, 0], turbulence: {model: dryden}} (MIL-F-8785C, deck_sim/wind.h)
# and faults.gusts.
