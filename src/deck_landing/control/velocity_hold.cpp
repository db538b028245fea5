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

bool VelocityHoldParams::isValid(std::string* why) const {
  auto non_negative = [](double v) { return std::isfinite(v) && v >= 0.0; };
  if (!non_negative(kp_rad_per_mps))
    return params::fail(why, "kp_rad_per_mps must be >= 0");
  if (!non_negative(ki_rad_per_m))
    return params::fail(why, "ki_rad_per_m must be >= 0");
  if (!std::isfinite(max_tilt_rad) || max_tilt_rad <= 0.0 || max_tilt_rad >= M_PI_2)
    return params::fail(why, "max_tilt_rad must lie in (0, pi/2)");
  if (!std::isfinite(yaw_jump_rad) || yaw_jump_rad <= 0.0)
    return params::fail(why, "yaw_jump_rad must be > 0");
  if (!std::isfinite(wind_time_constant_s) || wind_time_constant_s <= 0.0)
    return params::fail(why, "wind_time_constant_s must be > 0");
  if (!std::isfinite(wind_learning_max_speed_mps) || wind_learning_max_speed_mps <= 0.0)
    return params::fail(why, "wind_learning_max_speed_mps must be > 0");
  return true;
}

void visitFields(VelocityHoldParams& p, const std::string& prefix,
                 const params::RealFieldVisitor& visit) {
  visit(prefix + "_kp_rad_per_mps", p.kp_rad_per_mps);
  visit(prefix + "_ki_rad_per_m", p.ki_rad_per_m);
  visit(prefix + "_max_tilt_rad", p.max_tilt_rad);
  visit(prefix + "_yaw_jump_rad", p.yaw_jump_rad);
  visit(prefix + "_wind_time_constant_s", p.wind_time_constant_s);
  visit(prefix + "_wind_learning_max_speed_mps", p.wind_learning_max_speed_mps);
}

AttitudeSetpoint leanInLocalToSetpoint(const Eigen::Vector2d& lean_local, double yaw_rad) {
  const Eigen::Vector2d lean_body = bodyToLocal(yaw_rad).transpose() * lean_local;
  AttitudeSetpoint setpoint;
  setpoint.roll_rad = lean_body.y();
  setpoint.pitch_rad = -lean_body.x();
  return setpoint;
}

VelocityHold::VelocityHold(const VelocityHoldParams& params) : params_(params) {
  std::string why;
  if (!params.isValid(&why))
    throw std::invalid_argument("velocity hold: " + why);
}

void VelocityHold::reset() {
  integral_lean_local_.setZero();
  wind_lean_local_.setZero();
  last_ = AttitudeSetpoint();
  have_yaw_ = false;
  learning_wind_ = true;
}

void VelocityHold::startHold(const Eigen::Vector2d& velocity_level_mps) {
  learning_wind_ = velocity_level_mps.allFinite() &&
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
