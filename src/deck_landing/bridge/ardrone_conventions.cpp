#include "deck_landing/bridge/ardrone_conventions.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "deck_landing/params/field_list.h"
#include "deck_landing/params/validation.h"

namespace deck_landing {
namespace bridge {

namespace {

using params::fail;

// Finite and in [low, high] (false for NaN): the field lists' bounds.
bool within(double value, double low, double high) {
  return params::Bounds::within(low, high).contains(value);
}

// Takes B (x forward, y right, z down) vectors to REP-103 body axes (x forward, y left, z up);
// its own inverse.
const Eigen::Matrix3d& bodyToRep103() {
  static const Eigen::Matrix3d m = Eigen::Vector3d(1.0, -1.0, -1.0).asDiagonal();
  return m;
}

ImuReading convert(const ImuReading& in, const Eigen::Matrix3d& world,
                   const Eigen::Matrix3d& body) {
  ImuReading out;
  // R_out = W R_in B: B takes the output body axes to the input's, W the input world to the
  // output's. Vectors in the body axes change by B's inverse, which is B itself (a diagonal
  // of signs).
  out.orientation = Eigen::Quaterniond(world * in.orientation.toRotationMatrix() * body);
  out.angular_velocity_radps = body * in.angular_velocity_radps;
  out.linear_acceleration_mps2 = body * in.linear_acceleration_mps2;
  return out;
}

}  // namespace

Eigen::Matrix3d driverWorldToInertial(double yaw_zero_heading_rad) {
  // x at heading h is (sin h, cos h, 0) in east-north-up; y, 90 degrees to its left, (-cos h, sin
  // h, 0).
  const double s = std::sin(yaw_zero_heading_rad), c = std::cos(yaw_zero_heading_rad);
  Eigen::Matrix3d m;
  m << s, -c, 0.0,  //
      c, s, 0.0,    //
      0.0, 0.0, 1.0;
  return m;
}

bool DriverLimits::isValid(std::string* why) const {
  if (!within(euler_angle_max_rad, 1e-6, 0.52))
    return fail(why, "euler_angle_max must lie in (0, 0.52] rad");
  if (!within(control_vz_max_mps, 0.2, 2.0))
    return fail(why, "control_vz_max must lie in [200, 2000] mm/s");
  if (!within(control_yaw_radps, 0.7, 6.11))
    return fail(why, "control_yaw must lie in [0.7, 6.11] rad/s");
  return true;
}

DriverTwist hoverTwist() {
  return DriverTwist();
}

DriverTwist toDriverTwist(const control::AttitudeSetpoint& command, const DriverLimits& limits,
                          CommandOutcome* outcome) {
  CommandOutcome result = CommandOutcome::kScaled;
  if (!command.isFinite()) {
    result = CommandOutcome::kRejected;
  } else if (command.roll_rad == 0.0 && command.pitch_rad == 0.0 && command.yaw_rate_radps == 0.0 &&
             command.vertical_speed_mps == 0.0) {
    result = CommandOutcome::kHover;
  }
  if (outcome)
    *outcome = result;
  if (result != CommandOutcome::kScaled)
    return hoverTwist();
  bool clamped = false;
  const auto channel = [&clamped](double value) {
    if (std::fabs(value) > 1.0) {
      clamped = true;
      return std::copysign(1.0, value);
    }
    return value;
  };
  DriverTwist twist;
  // Nose up (positive pitch) moves backward: -linear.x. Rolling right moves right: -linear.y.
  // Turning right (clockwise seen from above) is -angular.z.
  twist.linear_x = channel(-command.pitch_rad / limits.euler_angle_max_rad);
  twist.linear_y = channel(-command.roll_rad / limits.euler_angle_max_rad);
  twist.linear_z = channel(command.vertical_speed_mps / limits.control_vz_max_mps);
  twist.angular_z = channel(-command.yaw_rate_radps / limits.control_yaw_radps);
  // A non-zero command is never the hover, however small its channels.
  twist.angular_x = twist.angular_y = 1.0;
  if (clamped && outcome)
    *outcome = CommandOutcome::kClamped;
  return twist;
}

bool fromDriverTwist(const DriverTwist& twist, const DriverLimits& limits,
                     control::AttitudeSetpoint* command, bool* hover) {
  const double values[] = {twist.linear_x,  twist.linear_y,  twist.linear_z,
                           twist.angular_x, twist.angular_y, twist.angular_z};
  *command = control::AttitudeSetpoint();
  if (!std::all_of(std::begin(values), std::end(values),
                   [](double v) { return std::isfinite(v); })) {
    *hover = true;
    return false;
  }
  *hover = std::all_of(std::begin(values), std::end(values), [](double v) { return v == 0.0; });
  if (*hover)
    return true;
  const auto unit = [](double value) { return std::clamp(value, -1.0, 1.0); };
  command->pitch_rad = -unit(twist.linear_x) * limits.euler_angle_max_rad;
  command->roll_rad = -unit(twist.linear_y) * limits.euler_angle_max_rad;
  command->vertical_speed_mps = unit(twist.linear_z) * limits.control_vz_max_mps;
  command->yaw_rate_radps = -unit(twist.angular_z) * limits.control_yaw_radps;
  return true;
}

ImuReading driverImuToBody(const ImuReading& driver, double yaw_zero_heading_rad) {
  return convert(driver, driverWorldToInertial(yaw_zero_heading_rad), bodyToRep103());
}

ImuReading bodyImuToDriver(const ImuReading& body, double yaw_zero_heading_rad) {
  return convert(body, driverWorldToInertial(yaw_zero_heading_rad).transpose(), bodyToRep103());
}

Eigen::Vector2d flowFromDriverTwist(double twist_x_mps, double twist_y_mps) {
  return Eigen::Vector2d(twist_x_mps, -twist_y_mps);
}

double rangeFromAltitude(double altitude_m, double roll_rad, double pitch_rad) {
  const double level = std::cos(roll_rad) * std::cos(pitch_rad);
  // Beyond 80 degrees of tilt the sonar sees no floor: nothing to convert.
  if (!(level > 0.17))
    return std::numeric_limits<double>::infinity();
  return altitude_m / level;
}

double altitudeFromRange(double range_m, double roll_rad, double pitch_rad) {
  return range_m * std::cos(roll_rad) * std::cos(pitch_rad);
}

double rep117Range(double range_m, double min_range_m, double max_range_m) {
  if (range_m < min_range_m)
    return -std::numeric_limits<double>::infinity();
  if (range_m > max_range_m)
    return std::numeric_limits<double>::infinity();
  return range_m;
}

}  // namespace bridge
}  // namespace deck_landing
