// The bottom camera's pinhole model (paper Sec. 2.2, Eqs. 7-12) and the H centre's position from
// its pixel (Eqs. 25-27).
//
// The bottom camera's lens is the origin of B and its axis is z_B. In the image frame I (origin
// top-left), u grows with y_B and v grows with -x_B (Eqs. 7-8). k/f is the pixel size over the
// focal length (Eqs. 9-12), so 1/(k/f) is the focal length in pixels.
//
// ROS-free: Eigen and std only.
#pragma once

#include <string>

#include <Eigen/Core>

#include "deck_landing/geometry/frames.h"

namespace deck_landing {
namespace geometry {

struct BottomCameraModel {
  int width_px = 640;   ///< image width, along u [px]
  int height_px = 360;  ///< image height, along v [px]
  double k_over_f =
      0.00146;           ///< pixel size over focal length [1/px] (paper: least squares, 0.00146)
  double u0_px = 320.0;  ///< principal point, column [px]
  double v0_px = 180.0;  ///< principal point, row [px]

  /// True when every field is finite and in range; otherwise false and `why` names the field.
  bool isValid(std::string* why = nullptr) const;

  /// Focal length [px].
  double focalLengthPx() const { return 1.0 / k_over_f; }

  /// The ray through pixel (u, v) in B, scaled so that its z_B component is 1: (x_b/z_b, y_b/z_b,
  /// 1) of Eqs. 11-12.
  Eigen::Vector3d rayInBody(double u_px, double v_px) const;

  /// Pixel of the point `point_in_body_m` (Eqs. 7-10). False when the point is not in front of the
  /// lens (z_b <= 0); `uv_px` is then left unchanged. Does not check the image bounds.
  bool project(const Eigen::Vector3d& point_in_body_m, Eigen::Vector2d* uv_px) const;

  /// True when pixel (u, v) lies inside the image.
  bool contains(const Eigen::Vector2d& uv_px) const;

  /// Intrinsic matrix K for the REP-103 optical frame (x right = u, y down = v, z forward = z_B).
  Eigen::Matrix3d intrinsicMatrix() const;

  /// Rotation from the REP-103 optical frame to B: x_opt = y_B, y_opt = -x_B, z_opt = z_B.
  static Eigen::Matrix3d rotationOpticalToBody();
};

/// Where the point seen at pixel (u, v) is, given the drone's attitude and its height z_l above the
/// point (Eqs. 25-27). Eq. 27 gives z_b from z_l; Eqs. 11-12 then give x_b and y_b; Eq. 25 gives
/// p_L = C_B^L p_B.
struct PixelOnPlane {
  Eigen::Vector3d in_body_m = Eigen::Vector3d::Zero();   ///< p_B = (x_b, y_b, z_b) [m]
  Eigen::Vector3d in_local_m = Eigen::Vector3d::Zero();  ///< p_L = (x_l, y_l, z_l) [m]
};

/// False (and `result` unchanged) when the ray through (u, v) does not point down in L, or when an
/// input is not finite or z_l is not positive.
bool locatePixel(const BottomCameraModel& camera, double u_px, double v_px,
                 const EulerAngles& attitude, double z_l_m, PixelOnPlane* result);

}  // namespace geometry
}  // namespace deck_landing
