# Flight controller plugins (deck_landing::FlightController), loaded by the mission under its
# private namespace: ~approach/ holds the approach controller's parameters, ~landing/ the landing
# controller's. All live-tunable with dynamic_reconfigure (rosrun rqt_reconfigure rqt_reconfigure).
# A PID "<p>" has six keys: <p>_kp, <p>_ki [per s], <p>_kd [s] (gains: output unit per error unit),
# <p>_output_limit (|output| saturation), <p>_integral_limit (bound on |ki * integral|, in the
# output's unit; 0 disables the integral), <p>_derivative_filter_s (derivative low-pass [s]).
# Every gain and limit must be >= 0 (output limits > 0): a bad value stops the start-up.

approach:  # deck_landing/PidApproachController (paper Sec. 4.4.2)
  heading_kp: 1.0                  # heading error psi [rad] -> yaw rate [rad/s] per rad
  heading_ki: 0.05                 # [rad/s per rad s]
  heading_kd: 0.1                  # [rad/s per rad/s]
  heading_output_limit: 0.8        # |yaw rate| [rad/s]
  heading_integral_limit: 0.2      # |integral term| [rad/s]
  heading_derivative_filter_s: 0.1 # [s]
  distance_kp: 0.05                # distance l [m] -> forward pitch [rad] per m
  distance_ki: 0.0                 # [rad per m s]
  distance_kd: 0.08                # [rad per m/s]: damps the approach speed
  distance_output_limit: 0.08      # |pitch| [rad] (about 4.6 degrees)
  distance_integral_limit: 0.0     # [rad]
  distance_derivative_filter_s: 0.2  # [s]
  altitude_kp: 1.0                 # altitude error [m] -> vertical speed [m/s] per m
  altitude_ki: 0.1                 # [m/s per m s]
  altitude_kd: 0.1                 # [m/s per m/s]
  altitude_output_limit: 0.7       # |vertical speed| [m/s]
  altitude_integral_limit: 0.2     # [m/s]
  altitude_derivative_filter_s: 0.1  # [s]
  align_threshold_rad: 0.0872664626  # pitch forward only while |psi| < this [rad] (5 degrees)
  align_hysteresis_rad: 0.0174532925 # start again below threshold - this [rad] (1 degree)
  align_lateral_m: 0.15            # aligned too while the platform ahead is < this across the track [m]
  min_forward_pitch_rad: 0.02      # at least this forward pitch while aligned, to pass over [rad]
  descend_u_px: 400.0              # descend while the LED centroid's column u > this [px] (Fig. 24)
  descent_rate_mps: 0.3            # ramp of the altitude set-point while descending [m/s]
  min_altitude_m: 1.0              # never below [m] (Sec. 4.4.2)

landing:  # deck_landing/PidLandingController (paper Sec. 5.3)
  x_kp: 0.12                       # x_b [m] -> pitch [rad] per m
  x_ki: 0.05                       # [rad per m s]
  x_kd: 0.15                       # [rad per m/s]
  x_output_limit: 0.2              # |pitch| [rad]
  x_integral_limit: 0.03           # [rad]
  x_derivative_filter_s: 0.1       # [s]
  y_kp: 0.12                       # y_b [m] -> roll [rad] per m
  y_ki: 0.05                       # [rad per m s]
  y_kd: 0.15                       # [rad per m/s]
  y_output_limit: 0.2              # |roll| [rad]
  y_integral_limit: 0.03           # [rad]
  y_derivative_filter_s: 0.1       # [s]
  yaw_kp: 1.0                      # gamma [rad] -> yaw rate [rad/s] per rad
  yaw_ki: 0.0                      # [rad/s per rad s]
  yaw_kd: 0.05                     # [rad/s per rad/s]
  yaw_output_limit: 0.8            # |yaw rate| [rad/s]
  yaw_integral_limit: 0.0          # [rad/s]
  yaw_derivative_filter_s: 0.1     # [s]
  altitude_kp: 1.0                 # z_d - z_l [m] -> vertical speed [m/s] per m
  altitude_ki: 0.1                 # [m/s per m s]
  altitude_kd: 0.1                 # [m/s per m/s]
  altitude_output_limit: 0.7       # |vertical speed| [m/s]
  altitude_integral_limit: 0.2     # [m/s]
  altitude_derivative_filter_s: 0.1  # [s]
  descent_rate_mps: 0.15           # q of the planner z_d = c - q t [m/s] (c: mission's hover_altitude_m)
  deck_heading_rad: 0.0            # delta of Eq. 24, the H's axis from north [rad]; as the estimator's
  view_fraction: 0.4               # hovering, no lower than where the H centre is this fraction of
                                   # the bottom camera's half field of view (0: off, the paper's)
  view_half_tan_forward: 0.2628    # tan of the bottom camera's half view along x_B (180 px x k/f)
  view_half_tan_right: 0.4672      # the same along y_B (320 px x k/f)
