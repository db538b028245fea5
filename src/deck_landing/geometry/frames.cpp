#include "deck_landing/geometry/frames.h"

#include <cmath>

#include <Eigen/Geometry>

namespace deck_landing {
namespace geometry {

Eigen::Matrix3d rotationLocalToInertial() {
  // Eq. 5: north -> y_N, east -> x_N, down -> -z_N.
  Eigen::Matrix3d c;
  c << 0, 1, 0,  //
      1, 0, 0,   //
      0, 0, -1;
  return c;
}

Eigen::Matrix3d rotationBodyToLocal(const EulerAngles& angles) {
  // Eq. 6, written out term by term as the paper does.
  const double sf = std::sin(angles.roll_rad), cf = std::cos(angles.roll_rad);
  const double st = std::sin(angles.pitch_rad), ct = std::cos(angles.pitch_rad);
  const double sp = std::sin(angles.yaw_rad), cp = std::cos(angles.yaw_rad);
  Eigen::Matrix3d c;
  c << ct * cp, -cf * sp + sf * st * cp, sf * sp + cf * st * cp,  //
      ct * sp, cf * cp + sf * st * sp, -sf * cp + cf * st * sp,   //
      -st, sf * ct, cf * ct;
  return c;
}

EulerAngles eulerAnglesFromRotation(const Eigen::Matrix3d& c) {
  EulerAngles angles;
  // Clamp: a rounding error must not turn asin's argument into NaN.
  const double minus_sin_pitch = std::max(-1.0, std::min(1.0, c(2, 0)));
  angles.pitch_rad = -std::asin(minus_sin_pitch);
  angles.roll_rad = std::atan2(c(2, 1), c(2, 2));
  angles.yaw_rad = std::atan2(c(1, 0), c(0, 0));
  return angles;
}

double wrapAngle(double angle_rad) {
  double wrapped = std::remainder(angle_rad, 2.0 * M_PI);  // in [-pi, pi]
  if (wrapped <= -M_PI)
    wrapped += 2.0 * M_PI;
  return wrapped;
}

double wrapHalfTurn(double angle_rad) {
  double wrapped = std::remainder(angle_rad, M_PI);  // in [-pi/2, pi/2]
  if (wrapped <= -M_PI_2)
    wrapped += M_PI;
  return wrapped;
}

Eigen::Vector3d dronePositionInInertial(const Eigen::Vector3d& h_centre_in_local_m,
                                        const Eigen::Vector3d& h_centre_in_inertial_m) {
  // p_H^N = p_drone^N + C_L^N p_H^L.
  return h_centre_in_inertial_m - rotationLocalToInertial() * h_centre_in_local_m;
}

}  // namespace geometry
}  // namespace deck_landing
