// Holding the drone still over the ground from the firmware's optical-flow velocity, while one of
// the mission's own commands flies (the climb, the search's turn, the go-around's climb).
//
// An AR.Drone holds still by itself only under the all-zero command (its hover mode); a climb or a
// turn is flown relative to level, and any wind then carries the drone away at up to the wind's
// speed (a 0.9 m/s breeze took it 140 m during a search). The firmware's navdata reports the flow's
// velocity over the surface below (vx, vy, level body axes): VelocityHold closes a PI loop on it,
// the lean (roll, pitch) that brings the velocity and its integral (the drift since the hold began)
// to zero. The integral is kept in L, so that it holds the lean against the wind while the drone
// turns under it, and it is kept from one hold to the next: it is what the holds learnt of the
// wind, and the next hold starts from it (the first from level: the estimated attitude is 1-2 deg
// off the one flown, and starting from it would leave that error in the lean for the seconds it
// takes the integral to find it out).
//
// Small-angle geometry (B: x forward, y right, z down; positive roll accelerates toward +y_B,
// positive pitch toward -x_B, attitude_setpoint.h): a lean in B is (-pitch, roll), and a yaw psi
// (clockwise from north, about z down) takes it to L by the plane rotation R(psi).
//
// ROS-free: std and Eigen only.
#pragma once

#include <Eigen/Core>

#include <string>

#include "deck_landing/control/attitude_setpoint.h"
#include "deck_landing/control/pid.h"
#include "deck_landing/params/field_list.h"

namespace deck_landing {
namespace control {

struct VelocityHoldParams {
  double kp_rad_per_mps = 0.1;  ///< lean per m/s of velocity [rad s/m]
  double ki_rad_per_m = 0.15;   ///< lean per m of drift since the hold began [rad/m]
  double max_tilt_rad = 0.2;    ///< bound on the lean asked for, and on its integral part [rad]
  /// Low-pass of the lean the hold flies, the wind's estimate (windLeanInLocal) [s].
  double wind_time_constant_s = 0.7;
  /// A hold that begins faster than this over the ground [m/s] learns nothing of the wind: its
  /// lean brakes a flight (an interrupted approach) and swings the drone back to where the hold
  /// began, and is not the wind's.
  double wind_learning_max_speed_mps = 0.3;
  /// A heading step larger than this between two updates is the estimate's yaw being re-fixed
  /// (from the H, Eq. 24), not a turn: the integral turns with it so that it stays put in B [rad].
  double yaw_jump_rad = 0.3;

  /// True when every field is within its bounds (fieldList()); otherwise false and `why` names
  /// the field.
  bool isValid(std::string* why = nullptr) const;
};

/// The parameters' one field list with their bounds, each name after `prefix` and an underscore
/// (params::prefixed()).
params::FieldList fieldList(VelocityHoldParams& params, const std::string& prefix);

/// A lean in L (north, east) [rad] as the roll and pitch that fly it at heading yaw_rad [rad].
AttitudeSetpoint leanInLocalToSetpoint(const Eigen::Vector2d& lean_local, double yaw_rad);

class VelocityHold {
 public:
  /// Throws std::invalid_argument naming the field when `params` is not valid.
  explicit VelocityHold(const VelocityHoldParams& params = VelocityHoldParams());

  /// A hold begins at this flow velocity [m/s] (level body frame): whether it learns the wind.
  /// `over_ground` false: the flow is over a surface that may move (the deck below the drone), so
  /// the hold's lean is the wind's and the deck's together, and it learns nothing of the wind.
  void startHold(const Eigen::Vector2d& velocity_level_mps, bool over_ground = true);

  /// Follows the estimate's heading between updates too [rad]: a step larger than yaw_jump_rad is
  /// the yaw being re-fixed, and the integral turns with it so that it stays put in B.
  void followHeading(double yaw_rad);

  /// One flow velocity [m/s] (x along the heading, y to the right, level body frame) at heading
  /// yaw_rad [rad], dt_s [s] after the last: the roll and pitch to fly (yaw rate and vertical speed
  /// zero) toward the velocity over the ground `target_local_mps` (L: north, east) [m/s], zero
  /// for a hold. Only a hold learns the wind: a flight's lean holds against its own drag too.
  /// Non-finite input leaves the integral alone and returns the last lean.
  AttitudeSetpoint update(double dt_s, const Eigen::Vector2d& velocity_level_mps, double yaw_rad,
                          const Eigen::Vector2d& target_local_mps = Eigen::Vector2d::Zero());

  /// The integral part of the lean, in L (north, east) [rad]: the lean that holds the drone
  /// against the wind, as far as the holds have found it.
  const Eigen::Vector2d& integralLeanInLocal() const { return integral_lean_local_; }
  /// The lean the holds have been flying, low-passed (wind_time_constant_s), in L [rad]: the lean
  /// that holds the drone against the wind. Only holds that began slowly learn it
  /// (wind_learning_max_speed_mps), and unlike the integral it carries no memory of where the hold
  /// began: in still air, where the drone drifts a few centimetres and comes back, it is about
  /// zero.
  const Eigen::Vector2d& windLeanInLocal() const { return wind_lean_local_; }
  /// Forgets what was learnt (a new flight).
  void reset();

 private:
  VelocityHoldParams params_;
  Eigen::Vector2d integral_lean_local_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d wind_lean_local_ = Eigen::Vector2d::Zero();
  AttitudeSetpoint last_;
  bool have_yaw_ = false;
  double last_yaw_rad_ = 0.0;
  bool learning_wind_ = true;  ///< this hold began slowly enough to learn the wind
};

}  // namespace control
}  // namespace deck_landing
