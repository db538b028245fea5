// The hovering and landing law of the paper (Sec. 5.3, Fig. 20).
//
// - Position: the H centre's position relative to the drone, (x_l, y_l) in L (north, east), is
//   turned into the body frame with the yaw psi alone (the horizontal plane; roll and pitch are
//   what the law commands): x_b = cos(psi) x_l + sin(psi) y_l, y_b = -sin(psi) x_l + cos(psi) y_l.
//   The desired (x_b, y_b) is (0, 0), so the errors are -x_b and -y_b. An H ahead (x_b > 0) needs
//   a forward (negative) pitch: pitch = PID_x(-x_b). An H to the right (y_b > 0) needs a positive
//   roll: roll = -PID_y(-y_b).
// - Heading: gamma, the angle of the H's vertical axis from x_B, is psi - delta (Eq. 24, delta the
//   deck's setting angle) wrapped to a half turn (the H is symmetric). Desired 0, error -gamma:
//   yaw rate = PID_gamma(-gamma).
// - Altitude planner: z_d = c while hovering and z_d = c - q t while landing, t from the first
//   descending step (c from the target, q = descent_rate_mps), z_d >= 0; vertical speed =
//   PID_z(z_d - z_l), z_l the height above the deck.
// - Commit: while descending, once z_l is at or below the commit height (about 26 cm, where the H
//   no longer fits the image) the output requests the platform's land function.
// - Keeping the H in view (not the paper's; view_fraction 0 turns it off): while hovering, the
//   planner takes the drone no lower than the height at which the H centre's offset is
//   view_fraction of the bottom camera's half field of view, z_view = max(|x_b| / (f t_x),
//   |y_b| / (f t_y)), t_x and t_y the tangents of the half field of view along x_B and y_B; and
//   never higher than the drone already is (it stops descending, it does not climb for it):
//   z_d = max(c, min(z_view, z_l)). A drone coming down from its search altitude behind a deck
//   under way lags it (less thrust while descending, less lean for the same thrust); at 1 m/s the
//   lag put the H out of the frame's short side at about 1.1 m, and the mission went around.
//
// Without a valid position or yaw the law holds zero roll, pitch and yaw rate (the inner loops'
// hover); without a valid altitude it commands zero vertical speed.
//
// ROS-free: Eigen and std only.
#pragma once

#include <string>

#include "deck_landing/control/attitude_setpoint.h"
#include "deck_landing/control/pid.h"
#include "deck_landing/params/field_list.h"

namespace deck_landing {
namespace control {

struct LandingParams {
  PidGains x{0.12, 0.05, 0.15, 0.2, 0.03, 0.1};     ///< error -x_b [m] -> pitch [rad]
  PidGains y{0.12, 0.05, 0.15, 0.2, 0.03, 0.1};     ///< error -y_b [m] -> -roll [rad]
  PidGains yaw{1.0, 0.0, 0.05, 0.8, 0.0, 0.1};      ///< error -gamma [rad] -> yaw rate [rad/s]
  PidGains altitude{1.0, 0.1, 0.1, 0.7, 0.2, 0.1};  ///< error z_d - z_l [m] -> vertical speed [m/s]
  double descent_rate_mps = 0.15;                   ///< q of the planner z_d = c - q t [m/s], > 0
  double deck_heading_rad = 0.0;  ///< delta of Eq. 24: the H's axis from north [rad]
  /// f of the view floor: while hovering, the H centre is kept within this fraction of the
  /// bottom camera's half field of view by descending no lower [-], in [0, 1] (0: off, the
  /// paper's planner).
  double view_fraction = 0.4;
  /// t_x: tangent of the bottom camera's half field of view along x_B, the image's rows
  /// (v0 k/f of geometry::BottomCameraModel: 180 px x 0.00146) [-], > 0.
  double view_half_tan_forward = 0.2628;
  /// t_y: the same along y_B, the image's columns (320 px x 0.00146) [-], > 0.
  double view_half_tan_right = 0.4672;

  /// True when every field is within its bounds (fieldList()); otherwise false and `why` names the
  /// field as the ROS parameter is named, e.g. "x_kp", "descent_rate_mps".
  bool isValid(std::string* why = nullptr) const;
};

/// Every field of `params` with its bounds, by its ROS parameter name (config/controllers.yaml,
/// landing): the loading, the dynamic_reconfigure mapping, isValid() and the YAML test read it.
params::FieldList fieldList(LandingParams& params);

struct LandingInput {
  double time_s = 0.0;            ///< time of this step [s] (the planner's clock)
  double dt_s = 0.0;              ///< since the last step [s] (<= 0: first step, no I or D)
  bool position_valid = false;    ///< x_l, y_l are estimated (the H has been seen)
  double x_l_m = 0.0;             ///< H centre relative to the drone, north [m] (frame L)
  double y_l_m = 0.0;             ///< H centre relative to the drone, east [m] (frame L)
  bool yaw_valid = false;         ///< yaw below is estimated
  double yaw_rad = 0.0;           ///< psi: heading of x_B from north, clockwise [rad]
  bool altitude_valid = false;    ///< altitude below is estimated
  double altitude_m = 0.0;        ///< z_l: height above the deck [m]
  bool descend = false;           ///< false: hover, z_d = c; true: land, z_d = c - q t
  double hover_altitude_m = 1.0;  ///< c [m], > 0
  double commit_height_m = 0.26;  ///< request land at or below this while descending [m]
};

struct LandingOutput {
  AttitudeSetpoint command;
  double x_b_m = 0.0;                ///< the H ahead of the drone [m] (frame B, level)
  double y_b_m = 0.0;                ///< the H right of the drone [m] (frame B, level)
  double gamma_rad = 0.0;            ///< the H's axis from x_B [rad]
  double altitude_setpoint_m = 0.0;  ///< z_d of this step [m]
  bool view_floor = false;           ///< z_d was raised to keep the H in view (hovering)
  bool land_requested = false;       ///< descending and at or below the commit height
};

class LandingLaw {
 public:
  using Params = LandingParams;

  /// Throws std::invalid_argument naming the field when `params` is not valid.
  explicit LandingLaw(const LandingParams& params = LandingParams());

  /// Changes the parameters, keeping the state (live tuning). Throws like the constructor.
  void setParams(const LandingParams& params);
  const LandingParams& params() const { return params_; }

  LandingOutput update(const LandingInput& input);

  /// Forgets the PIDs' state and the planner's start time.
  void reset();

 private:
  LandingParams params_;
  Pid x_pid_;
  Pid y_pid_;
  Pid yaw_pid_;
  Pid altitude_pid_;
  bool descending_ = false;
  double descend_start_s_ = 0.0;
};

}  // namespace control
}  // namespace deck_landing
