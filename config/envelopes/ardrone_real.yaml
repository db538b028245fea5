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

# Wind: none. The paper flew indoors [paper, Sec. 6] and so does this envelope; over a real deck,
# add e.g. wind: {steady_mps: [0.9, 0, 0], turbulence: {model: dryden}} (MIL-F-8785C, deck_sim/wind.h)
# and faults.gusts.
