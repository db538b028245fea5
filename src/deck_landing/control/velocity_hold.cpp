#include "deck_landing/control/velocity_hold.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/Geometry>

#include "deck_landing/geometry/frames.h"
#include "deck_landing/params/validation.h"

namespace deck_landing {
namespace control {
namespace {

// Takes a horizontal vector from B to L at heading yaw (clockwise from north, about z down).
Eigen::Matrix2d bodyToLocal(double yaw_rad) {
  return Eigen::Rotation2Dd(yaw_rad).toRotationMatrix();
}

void boundNorm(Eigen::Vector2d* v, double max_norm) {
  const double norm = v->norm();
  if (norm > max_norm)
    *v *= max_norm / norm;
}

}  // namespace

params::FieldList fieldList(VelocityHoldParams& p, const std::string& prefix) {
  using params::Bounds;
  using params::real;
  const Bounds positive = Bounds::positive();
  return {
      real(params::prefixed(prefix, "kp_rad_per_mps"), p.kp_rad_per_mps, "rad s/m",
           Bounds::nonNegative(), "lean per m/s of velocity"),
      real(params::prefixed(prefix, "ki_rad_per_m"), p.ki_rad_per_m, "rad/m", Bounds::nonNegative(),
           "lean per m of drift since the hold began"),
      real(params::prefixed(prefix, "max_tilt_rad"), p.max_tilt_rad, "rad",
           Bounds::between(0.0, M_PI_2), "bound on the lean and on its integral part"),
      real(params::prefixed(prefix, "yaw_jump_rad"), p.yaw_jump_rad, "rad", positive,
           "a heading step beyond this is the estimate re-fixed"),
      real(params::prefixed(prefix, "wind_time_constant_s"), p.wind_time_constant_s, "s", positive,
           "low-pass of the wind's lean"),
      real(params::prefixed(prefix, "wind_learning_max_speed_mps"), p.wind_learning_max_speed_mps,
           "m/s", positive, "a hold beginning faster learns nothing of the wind"),
  };
}

bool VelocityHoldParams::isValid(std::string* why) const {
  VelocityHoldParams copy = *this;  // the list points into the fields it checks
  return params::checkFields(fieldList(copy, ""), why);
}

AttitudeSetpoint leanInLocalToSetpoint(const Eigen::Vector2d& lean_local, double yaw_rad) {
  const Eigen::Vector2d lean_body = bodyToLocal(yaw_rad).transpose() * lean_local;
  AttitudeSetpoint setpoint;
  setpoint.roll_rad = lean_body.y();
  setpoint.pitch_rad = -lean_body.x();
  return setpoint;
}

VelocityHold::VelocityHold(const VelocityHoldParams& params) : params_(params) {
  params::requireValid(params, "velocity hold");
}

void VelocityHold::reset() {
  integral_lean_local_.setZero();
  wind_lean_local_.setZero();
  last_ = AttitudeSetpoint();
  have_yaw_ = false;
  learning_wind_ = true;
}

void VelocityHold::startHold(const Eigen::Vector2d& velocity_level_mps, bool over_ground) {
  learning_wind_ = over_ground && velocity_level_mps.allFinite() &&
                   velocity_level_mps.norm() < params_.wind_learning_max_speed_mps;
}

void VelocityHold::followHeading(double yaw_rad) {
  if (!std::isfinite(yaw_rad))
    return;
  if (have_yaw_) {
    const double turn = geometry::wrapAngle(yaw_rad - last_yaw_rad_);
    if (std::fabs(turn) > params_.yaw_jump_rad) {  // re-fixed: stay put in B
      integral_lean_local_ = Eigen::Rotation2Dd(turn) * integral_lean_local_;
      wind_lean_local_ = Eigen::Rotation2Dd(turn) * wind_lean_local_;
    }
  }
  have_yaw_ = true;
  last_yaw_rad_ = yaw_rad;
}

AttitudeSetpoint VelocityHold::update(double dt_s, const Eigen::Vector2d& velocity_level_mps,
                                      double yaw_rad, const Eigen::Vector2d& target_local_mps) {
  if (!std::isfinite(dt_s) || dt_s < 0.0 || !velocity_level_mps.allFinite() ||
      !std::isfinite(yaw_rad) || !target_local_mps.allFinite())
    return last_;
  followHeading(yaw_rad);
  const Eigen::Vector2d velocity_error_local =
      bodyToLocal(yaw_rad) * velocity_level_mps - target_local_mps;
  // Leaning against the velocity's error brakes it: the lean points where the drone must
  // accelerate.
  integral_lean_local_ -= params_.ki_rad_per_m * velocity_error_local * dt_s;
  boundNorm(&integral_lean_local_, params_.max_tilt_rad);  // anti-windup
  Eigen::Vector2d lean_local = integral_lean_local_ - params_.kp_rad_per_mps * velocity_error_local;
  boundNorm(&lean_local, params_.max_tilt_rad);
  if (learning_wind_ && target_local_mps.isZero(0.0)) {
    wind_lean_local_ +=
        (1.0 - std::exp(-dt_s / params_.wind_time_constant_s)) * (lean_local - wind_lean_local_);
  }
  last_ = leanInLocalToSetpoint(lean_local, yaw_rad);
  return last_;
}

}  // namespace control
}  // namespace deck_landing
