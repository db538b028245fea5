// The approach law of the paper (Sec. 4.4.2, Fig. 14): fly toward the red LEDs seen by the front
// camera until the platform passes under the drone.
//
// - Heading: a PID (Eqs. 20-23) drives the approach heading psi to 0 through the yaw rate. psi is
//   positive when the platform is left of x_B, so the error -psi gives a negative (left) yaw rate.
// - Forward: only while the heading is small (|psi| < align_threshold_rad, 5 degrees), a PID on
//   the horizontal distance l (desired 0) pitches the nose down (negative pitch, toward +x_B), at
//   least min_forward_pitch_rad so that the drone does not stall short of the platform but passes
//   over it (l < 0 is the goal, not l = 0); it never pitches backward. Otherwise the pitch is 0
//   (hold) while the heading is corrected. To start pitching again |psi| must fall below
//   align_threshold_rad - align_hysteresis_rad. Close to the platform the angle says little: the
//   same few centimetres across the track are 26 degrees at 6 cm ahead, and a drone that stopped
//   there to turn would never pass over (it hovered at l = 6 cm until the trial's end). So the
//   drone also counts as aligned while the platform lies less than align_lateral_m across its
//   track (|l tan psi|, the platform ahead). 15 cm, a quarter of the plate: behind a deck under
//   way the drone follows closely, where the LEDs' heading is noisy and 5 cm across the track
//   held it turning (and falling behind) most of the time.
// - Altitude: a PID tracks an altitude set-point that starts at the altitude of the first step
//   and ramps down at descent_rate_mps while the LED centroid's column u is beyond descend_u_px
//   (the platform nears the image border that it leaves through as it passes below), never below
//   min_altitude_m (1 m: the bottom camera's view is then wide enough, Sec. 4.4.2).
// - Switch: when l < 0 the platform is behind the front camera's axis and in the bottom camera's
//   view; the output says so (switch_to_bottom_camera) and the mission hands over.
//
// Without a valid approach estimate the law holds: zero roll, pitch and yaw rate, altitude kept.
//
// ROS-free: std only.
#pragma once

#include <string>

#include "deck_landing/control/attitude_setpoint.h"
#include "deck_landing/control/pid.h"
#include "deck_landing/params/field_list.h"

namespace deck_landing {
namespace control {

struct ApproachParams {
  PidGains heading{1.0, 0.05, 0.1, 0.8, 0.2, 0.1};     ///< error -psi [rad] -> yaw rate [rad/s]
  PidGains distance{0.05, 0.0, 0.08, 0.08, 0.0, 0.2};  ///< error -l [m] -> pitch [rad]
  PidGains altitude{1.0, 0.1, 0.1, 0.7, 0.2, 0.1};  ///< error z_d - z [m] -> vertical speed [m/s]
  double align_threshold_rad =
      0.0872664626;  ///< pitch forward only while |psi| below [rad] (5 deg)
  double align_hysteresis_rad = 0.0174532925;  ///< re-align below threshold - this [rad] (1 deg)
  /// Aligned too while the platform, ahead, is less than this across the track (|l tan psi|) [m],
  /// >= 0 (0: the angle alone decides). The plate is 0.6 m wide.
  double align_lateral_m = 0.15;
  double min_forward_pitch_rad = 0.02;  ///< |pitch| at least this while aligned [rad], below
                                        ///< distance_output_limit
  double descend_u_px = 400.0;  ///< descend while the LED centroid's u is above this [px] (Fig. 24)
  double descent_rate_mps = 0.3;  ///< ramp rate of the altitude set-point while descending [m/s]
  double min_altitude_m = 1.0;    ///< the set-point never goes below this [m]

  /// True when every field is within its bounds (fieldList()) and the hysteresis is below the
  /// threshold, the least forward pitch at most the distance PID's limit; otherwise false and `why`
  /// names the field as the ROS parameter is named, e.g. "heading_kp", "align_threshold_rad".
  bool isValid(std::string* why = nullptr) const;
};

/// Every field of `params` with its bounds, by its ROS parameter name (config/controllers.yaml,
/// approach): the loading, the dynamic_reconfigure mapping, isValid() and the YAML test read it.
params::FieldList fieldList(ApproachParams& params);

struct ApproachInput {
  double dt_s = 0.0;            ///< since the last step [s] (<= 0: first step, no I or D)
  bool approach_valid = false;  ///< heading and distance below are estimated
  double heading_rad = 0.0;     ///< psi: platform left of x_B is positive [rad] (Eq. 14)
  double distance_m = 0.0;      ///< l: along x_B, negative when behind (Eqs. 15-19) [m]
  bool altitude_valid = false;  ///< altitude below is estimated
  double altitude_m = 0.0;      ///< height above the ground [m]
  bool leds_found = false;      ///< the latest LED detection found the platform
  double led_u_px = 0.0;        ///< its centroid's column [px]
};

struct ApproachOutput {
  AttitudeSetpoint command;
  bool aligned = false;              ///< |psi| small enough to pitch forward
  bool descending = false;           ///< the altitude set-point is ramping down
  double altitude_setpoint_m = 0.0;  ///< z_d of this step [m] (0 before the first valid altitude)
  bool switch_to_bottom_camera = false;  ///< l < 0: hand over to the landing stage
};

class ApproachLaw {
 public:
  using Params = ApproachParams;

  /// Throws std::invalid_argument naming the field when `params` is not valid.
  explicit ApproachLaw(const ApproachParams& params = ApproachParams());

  /// Changes the parameters, keeping the state (live tuning). Throws like the constructor.
  void setParams(const ApproachParams& params);
  const ApproachParams& params() const { return params_; }

  ApproachOutput update(const ApproachInput& input);

  /// Forgets the PIDs' state, the alignment and the altitude set-point.
  void reset();

 private:
  /// The platform, ahead, lies less than align_lateral_m across the track.
  bool closeAcrossTrack(double heading_rad, double distance_m) const;

  ApproachParams params_;
  Pid heading_pid_;
  Pid distance_pid_;
  Pid altitude_pid_;
  bool aligned_ = false;
  bool has_altitude_setpoint_ = false;
  double altitude_setpoint_m_ = 0.0;
};

}  // namespace control
}  // namespace deck_landing
