# Every scenario key with its default and unit (test_scenario checks that this file equals the
# built-in defaults). A scenario file sets only what it changes; an unknown key, a wrong type or an
# out-of-range value stops the simulator with a message naming the key.
# Frames: N is east-north-up with its origin at the H centre of the deck at rest; yaw angles are
# the paper's Eq. 6 heading (from north, clockwise seen from above).
include: []                   # scenario files read first, in order (a path or a list; relative to this
                              # file): e.g. ../envelopes/paper_lab.yaml; this file's keys override theirs
seed: 1                       # seeds every random draw (initial draw, noise, faults, gusts)
physics_rate_hz: 400.0        # Bullet steps per second [Hz]; the sensor rates must divide it
camera_rate_hz: 20.0          # both cameras; also the lockstep control period [Hz]

initial:
  position_m: [0.9, -2.0, 0.0]        # B's origin (bottom lens) in N [m]; z only used when flying
  position_spread_m: [0.0, 0.0, 0.0]  # uniform draw in +- these half-widths [m]
  yaw_rad: 0.0                        # heading of x_B, clockwise from north [rad]
  yaw_spread_rad: 0.0                 # uniform draw in +- this [rad], at most pi
  flying: false                       # true: hovering at position_m; false: resting below it

deck:
  model: stationary           # stationary | emulator (paper Sec. 3) | ship
  position_m: [0.0, 0.0, 0.0] # H centre at rest (emulator: all servos at h = 0) in N [m]
  pad_angle_rad: 0.0          # delta (Eq. 24): the H's bars from north, clockwise [rad]
  floor_height_m: -0.15       # the floor (or sea surface) in N [m]
  emulator:                   # the 3-servo plate (Sec. 3.1, Eq. 13: h = l sin(alpha) - d)
    plate_size_m: 0.60        # side of the square plate [m]
    triangle_side_m: 0.40     # side of the servos' equilateral triangle [m]
    arm_length_m: 0.07        # l [m]
    joint_offset_m: 0.01      # d [m]
    mean_height_m: 0.03       # centre of each servo's height set-point [m]
    servos:                   # each servo point's height set-point: mean + amplitude sin(2 pi t / period + phase)
      - {amplitude_m: 0.03, period_s: 4.0, phase_rad: 0.0}
      - {amplitude_m: 0.03, period_s: 5.0, phase_rad: 2.1}
      - {amplitude_m: 0.03, period_s: 6.0, phase_rad: 4.2}
  ship:                       # a full-scale deck: sums of sinusoids and a forward speed
    heave: []                 # [{amplitude_m, period_s, phase_rad}] along z_N
    roll: []                  # [{amplitude_rad, period_s, phase_rad}] about the forward axis (the pad's +x)
    pitch: []                 # [{amplitude_rad, period_s, phase_rad}] about the starboard axis (the pad's +y)
    forward_speed_mps: 0.0    # along the pad's +x [m/s]
    deck_length_m: 20.0       # along the pad's +x [m]
    deck_width_m: 10.0        # along the pad's +y [m]
    sea:                      # a sea state's motion added to the lists above (deck_sim/sea_state.h)
      sea_state: 0            # WMO sea state 2-6 (Hs 0.3, 0.875, 1.875, 3.25, 5 m); 0: no sea
      spectrum: pierson_moskowitz  # pierson_moskowitz | jonswap
      jonswap_gamma: 3.3      # JONSWAP's peak enhancement [-]
      wave_heading_rad: 0.0   # the waves' direction from the bow: 0 head seas, pi/2 beam seas [rad]
      components: 40          # sinusoids, phases seeded [-]
      ship_length_m: 30.0     # sets the heave and pitch transfer functions [m]
      roll_period_s: 8.0      # natural roll period [s]
      roll_damping: 0.1       # damping ratio of the roll resonance [-]

pad:                          # the landing pad (deck_landing/pad/landing_pad.h)
  plate_size_m: 0.60          # [m]
  h_length_m: 0.12            # the H along its bars [m]
  h_width_m: 0.08             # the H across its bars [m]
  h_bar_width_m: 0.02         # [m]
  h_crossbar_height_m: 0.02   # [m]
  led_offset_m: 0.015         # each LED this far outside the H's corner in x and y [m]
  led_radius_m: 0.008         # [m]

drone:                        # AR.Drone 2.0-like, indoor hull
  mass_kg: 0.42
  body_size_m: [0.45, 0.52, 0.12]      # collision box along x_B, y_B, z_B [m]
  lens_above_bottom_m: 0.01            # bottom lens above the box's bottom face [m]
  attitude_time_constant_s: 0.15       # first-order roll/pitch response [s]
  yaw_rate_time_constant_s: 0.10       # [s]
  vertical_speed_time_constant_s: 0.25 # [s]
  max_tilt_rad: 0.21                   # saturation of u1, u2 [rad]
  max_yaw_rate_radps: 1.75             # saturation of u3 [rad/s]
  max_vertical_speed_mps: 1.0          # saturation of u4 [m/s]
  max_vertical_accel_mps2: 4.0         # [m/s^2]
  max_thrust_to_weight: 2.0            # [-]
  horizontal_drag_n_s_per_m: 0.36      # linear drag [N s/m]
  vertical_drag_n_s_per_m: 0.5         # [N s/m]
  takeoff_height_m: 0.8                # takeoff climbs to this height above the surface [m]
  takeoff_speed_mps: 0.6               # [m/s]
  land_speed_mps: 0.4                  # [m/s]
  command_timeout_s: 0.5               # no command for this long -> hover [s]
  friction: 0.9                        # [-]
  restitution: 0.1                     # [-]
  hover_mode: false                    # firmware hover: an all-zero command (or none: watchdog,
                                       # takeoff, landing) holds the optical-flow velocity at zero;
                                       # false: zero attitude, the drone drifts with the wind
  hover_velocity_time_constant_s: 0.3  # the hover loop's velocity response [s]
  hover_integral_time_s: 1.0           # its integral time [s]: in a steady wind w the drone settles
                                       # downwind of where the hover began by
                                       # horizontal_drag * w * (these two time constants) / mass_kg
  optical_flow:                        # the hover mode's velocity estimate, its error per level-body axis
    rate_hz: 60.0                      # estimates per second [Hz]
    noise_std_mps: 0.0                 # white noise of each estimate [m/s]
    bias_walk_mps_per_sqrt_s: 0.0      # random walk of its bias [m/s/sqrt(s)]: position drift
                                       # std = walk * t^1.5 / sqrt(3) after t seconds of hover
  command_link:                        # commands over Wi-Fi to the firmware
    latency_s: 0.0                     # mean delay [s]
    latency_jitter_s: 0.0              # std of the delay (normal, cut at 0, order kept) [s]
    rate_hz: 0.0                       # the firmware takes the newest command this often; 0: at once [Hz]
    loss_hover_s: 0.0                  # the firmware's watchdog: no command for this long (a link
                                       # cut, a dead ground node) -> the all-zero command, held as
                                       # hover; 0: the drone keeps its last command [s]

cameras:
  front:                      # Sec. 4.1: axis 75 deg below x_B, rolled 90 deg
    noise_std: 2.0            # additive Gaussian noise [grey levels]
    blur_sigma_px: 0.0        # [px], 0 for none
    exposure_gain: 1.0        # [-]
    axis_depression_rad: 1.308996938995747  # [rad] (75 deg)
    fov_u_rad: 1.0471975511965976           # across the 640-pixel side [rad] (60 deg)
    fov_v_rad: 0.5235987755982988           # across the 360-pixel side [rad] (30 deg)
    lens_in_body_m: [0.0, 0.0, 0.0]         # [m]; the estimator's geometry assumes B's origin
    focal_error: 0.0          # the true focal length is the model's (camera_info's) x (1 + this) [-]
    principal_point_offset_px: [0.0, 0.0]  # the true principal point minus the model's [px]
    distortion_k1: 0.0        # radial distortion of the true lens, x_d = x (1 + k1 r^2 + k2 r^4) [-]
    distortion_k2: 0.0        # [-]
    misalignment_rad: [0.0, 0.0, 0.0]  # the true optical frame turned about its x, y, z [rad]
    exposure_s: 0.0           # motion blur: the scene's image motion over this exposure [s]
    jpeg_quality: 0           # JPEG at this quality (1-100), the fallback for H.264 video; 0: none
    sensor_scale: 1.0         # the sensor's resolution over the frame's: averaged down, compressed
                              # there, scaled back up (a QVGA sensor in a 640x360 stream: 0.5) [-]
  bottom:                     # Eqs. 7-12
    noise_std: 2.0            # [grey levels]
    blur_sigma_px: 0.0        # [px]
    exposure_gain: 1.0        # [-]
    k_over_f: 0.00146         # pixel size over focal length [1/px]
    focal_error: 0.0          # the true focal length is the model's (camera_info's) x (1 + this) [-]
    principal_point_offset_px: [0.0, 0.0]  # the true principal point minus the model's [px]
    distortion_k1: 0.0        # radial distortion of the true lens, x_d = x (1 + k1 r^2 + k2 r^4) [-]
    distortion_k2: 0.0        # [-]
    misalignment_rad: [0.0, 0.0, 0.0]  # the true optical frame turned about its x, y, z [rad]
    exposure_s: 0.0           # motion blur: the scene's image motion over this exposure [s]
    jpeg_quality: 0           # JPEG at this quality (1-100), the fallback for H.264 video; 0: none
    sensor_scale: 1.0         # the sensor's resolution over the frame's: averaged down, compressed
                              # there, scaled back up (a QVGA sensor in a 640x360 stream: 0.5) [-]

imu:
  rate_hz: 100.0                         # [Hz]
  roll_pitch_noise_std_rad: 0.002        # [rad]
  yaw_noise_std_rad: 0.002               # [rad]
  yaw_drift_flying_radps: 0.0034906585039886587  # [rad/s] (12 deg/min, Sec. 2.1.1)
  yaw_drift_ground_radps: 0.0011635528346628863  # [rad/s] (4 deg/min)
  gyro_noise_std_radps: 0.005            # [rad/s]
  accel_noise_std_mps2: 0.05             # [m/s^2]
  gyro_bias_std_radps: 0.0               # turn-on bias, drawn per axis [rad/s]
  gyro_bias_walk_radps_per_sqrt_s: 0.0   # its random walk: var(b(t) - b(0)) = walk^2 t [rad/s/sqrt(s)]
  accel_bias_std_mps2: 0.0               # turn-on bias, drawn per axis [m/s^2]
  accel_bias_walk_mps2_per_sqrt_s: 0.0   # [m/s^2/sqrt(s)]
  misalignment_std_rad: 0.0              # the IMU frame turned from B, each axis drawn once [rad];
                                         # attitude, rates and force are reported in that frame

sonar:
  rate_hz: 25.0               # [Hz]
  noise_std_m: 0.005          # [m]
  min_range_m: 0.05           # shorter readings are reported as -inf (REP 117) [m]
  max_range_m: 6.0            # no echo beyond: +inf [m]
  field_of_view_rad: 0.35     # the beam's full opening (also sensor_msgs/Range's) [rad]
  beam_cone: false            # true: the nearest surface anywhere in the beam (a deck's edge
                              # included); false: the surface straight along z_B

wind:
  steady_mps: [0.0, 0.0, 0.0] # in N [m/s]; the drag acts on the velocity relative to the air
  turbulence:                 # continuous turbulence (deck_sim/wind.h)
    model: none               # none | dryden (MIL-F-8785C low altitude, carried at the mean wind
                              # speed, at least 0.5 m/s; u along the mean wind, v across, w up)
    wind_speed_20ft_mps: 0.0  # W20: sigma_w = 0.1 W20 [m/s]; 0: the speed of steady_mps

faults:
  frame_drop_probability: 0.0     # a tick's frames (both cameras together) lost with this probability [-]
  latency_s: 0.0                  # frames delivered this long after capture (Wi-Fi) [s]
  latency_jitter_s: 0.0           # plus an exponential delay of this mean per frame, order kept [s];
                                  # some control periods then release no frame or two: a lockstep
                                  # ROS run no longer repeats row for row (the core still does)
  frame_time_jitter_s: 0.0        # a frame shows the scene this far (std) off its stamp [s]
  sonar_outlier_probability: 0.0  # a sonar reading replaced by a uniform draw in range [-]
  sonar_dropout_probability: 0.0  # a sonar reading without echo: +inf, as beyond max_range_m [-]
  gusts:                          # discrete gusts, MIL-F-8785C's 1-cosine shape
    rate_per_s: 0.0               # mean gusts per second [1/s]; 0 for none
    speed_mps: 1.0                # peak horizontal speed, random direction [m/s]
    duration_s: 2.0               # rises and falls as sin^2 = (1 - cos) / 2 over this [s]
  distractor_lights: []           # [{position_m: [x, y, z], radius_m: r}] red lights in N
  occlusions: []                  # [{camera: front|bottom, start_s: t, duration_s: d}]: that camera's
                                  # frames captured in [t, t + d) of simulated time [s] show no pad
                                  # (plate, H and LEDs covered), still published at the camera's rate
  sensor_faults: []               # [{sensor: S, mode: M, start_s: t, duration_s: d, ...}]: in
                                  # [t, t + d) of simulated time the sensor S (imu | sonar |
                                  # front_camera | bottom_camera) is M: off (publishes nothing),
                                  # stuck (repeats its last reading, new stamps), garbage (NaN, inf,
                                  # absurd values, noise images), delayed (each reading delay_s late,
                                  # default 0.5 s), intermittent (on for on_fraction, default 0.5,
                                  # of each period_s, default 1 s) (deck_sim/faults.h)
  link_cuts: []                   # [{start_s: t, duration_s: d}]: the drone-ground link down both
                                  # ways: no reading reaches the ground, no command the drone
  clock_jumps: []                 # [{at_s: t, jump_s: j}]: /clock and every stamp step by j [s]
                                  # (either sign) at simulated time t
  node_restarts: []               # [{node: N, at_s: t, down_s: d}]: the ground nodelet N (estimator
                                  # | h_sign_detector | led_detector | mission | frame_broadcaster)
                                  # unloaded at t and loaded again at t + d (container:=true)

render:
  background: floor               # floor | sea
  pad_texture_pixels_per_m: 1200.0
  floor_texture_pixels_per_m: 100.0
  floor_extent_m: 16.0            # textured floor square around N's origin [m]
  led_core_min_radius_px: 2.0     # an LED's saturated core is never smaller [px]
  led_glow_sigma_px: 2.5          # [px]
  led_glow_strength: 0.85         # [0, 1]
  texture_seed: 1                 # the floor's and plate's grain
