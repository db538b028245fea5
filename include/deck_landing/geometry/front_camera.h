// The front camera as the paper modified it (Sec. 4.1, Figs. 10-11) and the approach-stage geometry
// (Sec. 4.3): heading to the platform from v (Eq. 14) and horizontal distance from u and the
// altitude (Eqs. 15-19), with their exact pinhole counterparts.
//
// The camera's axis lies in the x_B-z_B plane, `axis_depression_rad` (75 degrees) below x_B, and
// the camera is rolled 90 degrees: its 640-pixel side (u) spans the vertical plane, u = 0 looking
// farthest forward and u = 640 looking backward past the vertical; its 360-pixel side (v) spans the
// horizontal, v growing toward -y_B (the left). Its REP-103 optical frame in B is
//   x_opt (u) = (-sin a, 0, cos a),  y_opt (v) = (0, -1, 0),  z_opt = (cos a, 0, sin a),  a = 75
//   deg.
//
// ROS-free: Eigen and std only.
#pragma once

#include <string>

#include <Eigen/Core>

#include "deck_landing/geometry/frames.h"

namespace deck_landing {
namespace geometry {

struct FrontCameraModel {
  int width_px = 640;                              ///< along u [px]
  int height_px = 360;                             ///< along v [px]
  double axis_depression_rad = 1.308996938995747;  ///< axis below x_B [rad] (75 degrees)
  double fov_u_rad = 1.0471975511965976;  ///< field of view across u [rad] (60 degrees, Sec. 4.1)
  double fov_v_rad = 0.5235987755982988;  ///< field of view across v [rad] (30 degrees, Sec. 4.1)
  double u0_px = 320.0;                   ///< principal point, column [px]
  double v0_px = 180.0;                   ///< principal point, row [px]

  /// True when every field is finite and in range; otherwise false and `why` names the field.
  bool isValid(std::string* why = nullptr) const;

  /// Focal length along u [px]: half the width over tan(fov_u / 2) (Eq. 16's w).
  double focalLengthUPx() const;
  /// Focal length along v [px]: half the height over tan(fov_v / 2).
  double focalLengthVPx() const;

  /// Intrinsic matrix K for the REP-103 optical frame.
  Eigen::Matrix3d intrinsicMatrix() const;
  /// Rotation from the REP-103 optical frame to B (see the file comment).
  Eigen::Matrix3d rotationOpticalToBody() const;

  /// The ray through pixel (u, v) in B (unit length).
  Eigen::Vector3d rayInBody(double u_px, double v_px) const;
  /// Pixel of `point_in_body_m`; false when it is behind the camera (unchanged `uv_px`).
  bool project(const Eigen::Vector3d& point_in_body_m, Eigen::Vector2d* uv_px) const;
  /// True when pixel (u, v) lies inside the image.
  bool contains(const Eigen::Vector2d& uv_px) const;
};

/// Heading and horizontal distance from the drone to the platform.
struct ApproachGeometry {
  /// Yaw of x_B relative to the line from the drone to the platform, positive clockwise seen from
  /// above: positive when the platform is to the left of x_B [rad]. The controller drives it to 0.
  /// In (-pi, pi]: the exact model gives about +-pi for a platform behind the drone.
  double heading_rad = 0.0;
  /// l: horizontal distance to the platform along x_B; negative when the platform is behind [m].
  double distance_m = 0.0;
};

/// The paper's approximations: Eq. 14 (heading linear in v, (v - 180) / 12 degrees with the default
/// model) and Eqs. 15-18 (distance from u and the altitude `altitude_m` above the platform,
/// assuming the drone is level and heads at the platform). False when an input is not finite,
/// the altitude is not positive, or the ray through u does not reach the ground ahead of or
/// behind the drone.
bool approachFromPixelPaper(const FrontCameraModel& camera, double u_px, double v_px,
                            double altitude_m, ApproachGeometry* result);

/// Exact pinhole geometry: the ray through (u, v), rotated by the drone's roll and pitch,
/// intersected with the level plane `altitude_m` below the lens. False when the ray does not point
/// down, an input is not finite, or the altitude is not positive.
bool approachFromPixelExact(const FrontCameraModel& camera, double u_px, double v_px,
                            double roll_rad, double pitch_rad, double altitude_m,
                            ApproachGeometry* result);

/// Eq. 17: angle between the ray through column u and the optical axis, positive toward the front
/// (u < u0) [rad].
double rayAngleFromAxis(const FrontCameraModel& camera, double u_px);

}  // namespace geometry
}  // namespace deck_landing
