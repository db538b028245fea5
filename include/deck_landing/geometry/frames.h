// Frames of the paper (Sec. 2.2) and the rotations between them (Eqs. 5 and 6).
//
//   N  inertial, east-north-up, origin at the centre of the site (the nominal deck centre)
//   L  local reference: origin at the drone (bottom-camera lens), x north, y east, z down
//   B  body: x toward the front camera's axis, y right, z down along the bottom camera's axis
//
// ROS-free: Eigen and std only.
#pragma once

#include <cmath>

#include <Eigen/Core>

namespace deck_landing {
namespace geometry {

/// Plausible cameras: a camera_info outside these is a wrong or hostile message, not a lens.
constexpr int kMaxImageSidePx = 16384;             ///< width or height [px]
constexpr double kMinFieldOfViewRad = M_PI / 180.0;  ///< 1 degree
constexpr double kMaxFieldOfViewRad = 170.0 * M_PI / 180.0;

/// Euler angles of B relative to L, in the order of Eq. 6 (yaw, then pitch, then roll).
struct EulerAngles {
  double roll_rad = 0.0;   ///< phi, about x_B [rad]
  double pitch_rad = 0.0;  ///< theta, about y_B [rad]
  double yaw_rad = 0.0;    ///< psi, about z_L (down): heading of x_B from north, clockwise [rad]
};

/// C_L^N of Eq. 5: takes a vector in L (north, east, down) to N (east, north, up).
Eigen::Matrix3d rotationLocalToInertial();

/// C_B^L of Eq. 6: takes a vector in B to L.
Eigen::Matrix3d rotationBodyToLocal(const EulerAngles& angles);

/// The Euler angles whose Eq. 6 matrix is `rotation_body_to_local` (pitch in [-pi/2, pi/2]).
/// `rotation_body_to_local` must be a rotation matrix.
EulerAngles eulerAnglesFromRotation(const Eigen::Matrix3d& rotation_body_to_local);

/// `angle_rad` wrapped to (-pi, pi].
double wrapAngle(double angle_rad);

/// `angle_rad` wrapped to (-pi/2, pi/2]: for quantities with a 180-degree ambiguity (the H's axis).
double wrapHalfTurn(double angle_rad);

/// The drone's (bottom-camera lens's) position in N, given the H centre relative to the drone in L
/// (`h_centre_in_local_m`, what the estimator publishes) and the H centre's position in N.
Eigen::Vector3d dronePositionInInertial(const Eigen::Vector3d& h_centre_in_local_m,
                                        const Eigen::Vector3d& h_centre_in_inertial_m);

}  // namespace geometry
}  // namespace deck_landing
