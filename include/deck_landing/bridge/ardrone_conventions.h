// The conventions of the ardrone_autonomy driver's standard-message interface, and their
// conversion to and from this package's (paper Sec. 2.1.1, Eqs. 1-6):
//
//   cmd_vel (geometry_msgs/Twist), each channel in [-1, 1]:
//     linear.x   +1 tilts the nose down by euler_angle_max: moves forward (+x_B)
//     linear.y   +1 rolls left by euler_angle_max: moves left (-y_B)
//     linear.z   +1 climbs at control_vz_max
//     angular.z  +1 turns left (counter-clockwise seen from above) at control_yaw
//     all six components zero: the firmware's hover (it holds its place on its optical flow); any
//     non-zero angular.x or angular.y keeps it out of hover even when the four channels are zero.
//   ardrone/imu (sensor_msgs/Imu): REP-103 body axes (x forward, y left, z up, the driver's
//     ardrone_base_link), its orientation relative to a world frame whose z is up and whose x lies
//     where the drone's yaw reads zero (counter-clockwise positive); accelerations are specific
//     force (+9.8 m/s^2 along z at rest).
//   ardrone/odometry (nav_msgs/Odometry): pose.position.z is the firmware's altitude, vertical,
//     from the ultrasound [m].
//
// This package's side: AttitudeCommand (roll right, pitch nose up, yaw rate right, climb rate
// positive), the body frame B (x forward, y right, z down) and the inertial frame N
// (east-north-up), and a sonar range measured along z_B.
//
// ROS-free: Eigen and std only.
#pragma once

#include <string>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "deck_landing/control/attitude_setpoint.h"

namespace deck_landing {
namespace bridge {

/// The driver's scaling of cmd_vel: what a channel of 1.0 means.
struct DriverLimits {
  double euler_angle_max_rad = 0.21;  ///< tilt at |linear.x| or |linear.y| = 1 [rad]
  double control_vz_max_mps =
      0.7;  ///< climb rate at |linear.z| = 1 [m/s] (the driver's mm/s / 1000)
  double control_yaw_radps = 1.75;  ///< yaw rate at |angular.z| = 1 [rad/s]

  /// The AR.Drone SDK's bounds: euler_angle_max in (0, 0.52], control_vz_max in [0.2, 2.0] m/s,
  /// control_yaw in [0.7, 6.11] rad/s. False (and `why` names the field) otherwise.
  bool isValid(std::string* why = nullptr) const;
};

/// geometry_msgs/Twist as plain numbers.
struct DriverTwist {
  double linear_x = 0.0, linear_y = 0.0, linear_z = 0.0;
  double angular_x = 0.0, angular_y = 0.0, angular_z = 0.0;
};

/// What toDriverTwist() made of a command.
enum class CommandOutcome {
  kScaled,    ///< every channel within [-1, 1] once scaled
  kClamped,   ///< a channel was beyond +-1 and was clamped
  kHover,     ///< the all-zero command: the firmware's hover (six zeros)
  kRejected,  ///< a channel was NaN or inf: the hover twist instead
};

/// The driver's cmd_vel for `command`. A non-zero command sets angular.x = angular.y = 1 so that
/// the firmware follows it even where its four channels round to zero; the all-zero command is
/// the hover twist. Never returns a NaN.
DriverTwist toDriverTwist(const control::AttitudeSetpoint& command, const DriverLimits& limits,
                          CommandOutcome* outcome = nullptr);

/// The twist all of whose six components are zero: the firmware's hover.
DriverTwist hoverTwist();

/// What the firmware does with a cmd_vel (the simulated driver's side of toDriverTwist): each
/// channel clamped to [-1, 1] and scaled, or `*hover` true for the all-zero twist. A NaN or inf
/// component gives the hover too (and false).
bool fromDriverTwist(const DriverTwist& twist, const DriverLimits& limits,
                     control::AttitudeSetpoint* command, bool* hover);

/// An IMU reading: orientation of the body axes in a world frame, body rates, specific force.
struct ImuReading {
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();   ///< body -> world
  Eigen::Vector3d angular_velocity_radps = Eigen::Vector3d::Zero();  ///< in the body axes
  Eigen::Vector3d linear_acceleration_mps2 =
      Eigen::Vector3d::Zero();  ///< specific force, body axes
};

/// The driver's world axes in N, as columns: x at the heading `yaw_zero_heading_rad` (clockwise
/// from north), y 90 degrees to its left, z up.
Eigen::Matrix3d driverWorldToInertial(double yaw_zero_heading_rad);

/// The driver's IMU (REP-103 body axes in its yaw-zero world) as B in N. `yaw_zero_heading_rad`
/// is the heading (clockwise from north, as psi of Eq. 6) at which the driver's yaw reads zero.
ImuReading driverImuToBody(const ImuReading& driver, double yaw_zero_heading_rad);
/// The inverse of driverImuToBody (the simulated driver's side).
ImuReading bodyImuToDriver(const ImuReading& body, double yaw_zero_heading_rad);

/// The range along z_B that a level-compensated altitude corresponds to at this roll and pitch
/// (the estimator takes the sonar along z_B and levels it itself) [m].
double rangeFromAltitude(double altitude_m, double roll_rad, double pitch_rad);
/// The firmware's vertical altitude from a range along z_B [m].
double altitudeFromRange(double range_m, double roll_rad, double pitch_rad);
/// The firmware's flow velocity (navdata vx, vy: the driver's odometry twist, REP-103 body axes,
/// y to the left) as the mission takes it: (forward, right) [m/s].
Eigen::Vector2d flowFromDriverTwist(double twist_x_mps, double twist_y_mps);
/// REP 117: -inf below `min_range_m`, +inf above `max_range_m`, else `range_m`.
double rep117Range(double range_m, double min_range_m, double max_range_m);

}  // namespace bridge
}  // namespace deck_landing
