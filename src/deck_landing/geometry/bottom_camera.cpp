#include "deck_landing/geometry/bottom_camera.h"

#include <algorithm>
#include <cmath>

#include "deck_landing/params/validation.h"

namespace deck_landing {
namespace geometry {

namespace {
// A ray closer to the horizontal than this (cosine of its angle from down) meets the plane too far
// away to be of use, and the division of Eq. 27 loses all precision.
constexpr double kMinDownComponent = 1e-6;

using params::fail;
}  // namespace

bool BottomCameraModel::isValid(std::string* why) const {
  if (width_px <= 0 || width_px > kMaxImageSidePx)
    return fail(why, "width_px must lie in [1, " + std::to_string(kMaxImageSidePx) + "]");
  if (height_px <= 0 || height_px > kMaxImageSidePx)
    return fail(why, "height_px must lie in [1, " + std::to_string(kMaxImageSidePx) + "]");
  if (!std::isfinite(k_over_f) || k_over_f <= 0.0)
    return fail(why, "k_over_f must be finite and positive");
  // The field of view across the longer side; a focal length of 1e300 px is no camera.
  const double fov_rad = 2.0 * std::atan(0.5 * std::max(width_px, height_px) * k_over_f);
  if (!(fov_rad >= kMinFieldOfViewRad && fov_rad <= kMaxFieldOfViewRad))
    return fail(why, "k_over_f must give a field of view in [1, 170] degrees");
  if (!std::isfinite(u0_px) || u0_px < 0.0 || u0_px > width_px)
    return fail(why, "u0_px must lie in [0, width_px]");
  if (!std::isfinite(v0_px) || v0_px < 0.0 || v0_px > height_px)
    return fail(why, "v0_px must lie in [0, height_px]");
  return true;
}

Eigen::Vector3d BottomCameraModel::rayInBody(double u_px, double v_px) const {
  // Eqs. 11-12 divided by z_b.
  return Eigen::Vector3d(-k_over_f * (v_px - v0_px), k_over_f * (u_px - u0_px), 1.0);
}

bool BottomCameraModel::project(const Eigen::Vector3d& p, Eigen::Vector2d* uv_px) const {
  if (!(p.z() > 0.0))
    return false;
  // Eqs. 7-10: u = y_0 / k + u_0 and v = -x_0 / k + v_0 with x_0 = f x_b / z_b, y_0 = f y_b / z_b.
  const double focal_px = focalLengthPx();
  *uv_px = Eigen::Vector2d(u0_px + focal_px * p.y() / p.z(), v0_px - focal_px * p.x() / p.z());
  return true;
}

bool BottomCameraModel::contains(const Eigen::Vector2d& uv) const {
  return uv.x() >= 0.0 && uv.x() < width_px && uv.y() >= 0.0 && uv.y() < height_px;
}

Eigen::Matrix3d BottomCameraModel::intrinsicMatrix() const {
  Eigen::Matrix3d k;
  k << focalLengthPx(), 0, u0_px,  //
      0, focalLengthPx(), v0_px,   //
      0, 0, 1;
  return k;
}

Eigen::Matrix3d BottomCameraModel::rotationOpticalToBody() {
  Eigen::Matrix3d r;
  // Columns: x_opt = y_B, y_opt = -x_B, z_opt = z_B.
  r << 0, -1, 0,  //
      1, 0, 0,    //
      0, 0, 1;
  return r;
}

bool locatePixel(const BottomCameraModel& camera, double u_px, double v_px,
                 const EulerAngles& attitude, double z_l_m, PixelOnPlane* result) {
  if (!std::isfinite(u_px) || !std::isfinite(v_px) || !std::isfinite(z_l_m) || !(z_l_m > 0.0) ||
      !std::isfinite(attitude.roll_rad) || !std::isfinite(attitude.pitch_rad) ||
      !std::isfinite(attitude.yaw_rad)) {
    return false;
  }
  const Eigen::Matrix3d c = rotationBodyToLocal(attitude);
  const Eigen::Vector3d ray = camera.rayInBody(u_px, v_px);
  // Eq. 27: z_l = (C_20 r_x + C_21 r_y + C_22) z_b.
  const double down_per_unit_z_b = c.row(2).dot(ray);
  if (!(down_per_unit_z_b > kMinDownComponent * ray.norm()))
    return false;
  const double z_b = z_l_m / down_per_unit_z_b;
  result->in_body_m = ray * z_b;               // Eqs. 11-12
  result->in_local_m = c * result->in_body_m;  // Eq. 25
  return true;
}

}  // namespace geometry
}  // namespace deck_landing
