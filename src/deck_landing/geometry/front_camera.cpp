#include "deck_landing/geometry/front_camera.h"

#include <cmath>

#include "deck_landing/params/validation.h"

namespace deck_landing {
namespace geometry {

namespace {
constexpr double kMinDownComponent = 1e-6;  // rays flatter than this never reach the deck plane

using params::fail;
}  // namespace

bool FrontCameraModel::isValid(std::string* why) const {
  if (width_px <= 0 || width_px > kMaxImageSidePx)
    return fail(why, "width_px must lie in [1, " + std::to_string(kMaxImageSidePx) + "]");
  if (height_px <= 0 || height_px > kMaxImageSidePx)
    return fail(why, "height_px must lie in [1, " + std::to_string(kMaxImageSidePx) + "]");
  if (!std::isfinite(axis_depression_rad) || axis_depression_rad < 0.0 ||
      axis_depression_rad > M_PI_2)
    return fail(why, "axis_depression_rad must lie in [0, pi/2]");
  if (!(fov_u_rad >= kMinFieldOfViewRad && fov_u_rad <= kMaxFieldOfViewRad))
    return fail(why, "fov_u_rad must lie in [1, 170] degrees");
  if (!(fov_v_rad >= kMinFieldOfViewRad && fov_v_rad <= kMaxFieldOfViewRad))
    return fail(why, "fov_v_rad must lie in [1, 170] degrees");
  if (!std::isfinite(u0_px) || u0_px < 0.0 || u0_px > width_px)
    return fail(why, "u0_px must lie in [0, width_px]");
  if (!std::isfinite(v0_px) || v0_px < 0.0 || v0_px > height_px)
    return fail(why, "v0_px must lie in [0, height_px]");
  return true;
}

double FrontCameraModel::focalLengthUPx() const {
  return 0.5 * width_px / std::tan(0.5 * fov_u_rad);  // Eq. 16: tan(pi/6) = 320 / w
}

double FrontCameraModel::focalLengthVPx() const {
  return 0.5 * height_px / std::tan(0.5 * fov_v_rad);
}

Eigen::Matrix3d FrontCameraModel::intrinsicMatrix() const {
  Eigen::Matrix3d k;
  k << focalLengthUPx(), 0, u0_px,  //
      0, focalLengthVPx(), v0_px,   //
      0, 0, 1;
  return k;
}

Eigen::Matrix3d FrontCameraModel::rotationOpticalToBody() const {
  const double s = std::sin(axis_depression_rad), c = std::cos(axis_depression_rad);
  Eigen::Matrix3d r;
  r.col(0) << -s, 0, c;  // u: toward the back and down
  r.col(1) << 0, -1, 0;  // v: toward the left
  r.col(2) << c, 0, s;   // the axis: forward and down
  return r;
}

Eigen::Vector3d FrontCameraModel::rayInBody(double u_px, double v_px) const {
  const Eigen::Vector3d ray_optical((u_px - u0_px) / focalLengthUPx(),
                                    (v_px - v0_px) / focalLengthVPx(), 1.0);
  return (rotationOpticalToBody() * ray_optical).normalized();
}

bool FrontCameraModel::project(const Eigen::Vector3d& point_in_body_m, Eigen::Vector2d* uv) const {
  const Eigen::Vector3d p = rotationOpticalToBody().transpose() * point_in_body_m;
  if (!(p.z() > 0.0))
    return false;
  *uv = Eigen::Vector2d(u0_px + focalLengthUPx() * p.x() / p.z(),
                        v0_px + focalLengthVPx() * p.y() / p.z());
  return true;
}

bool FrontCameraModel::contains(const Eigen::Vector2d& uv) const {
  return uv.x() >= 0.0 && uv.x() < width_px && uv.y() >= 0.0 && uv.y() < height_px;
}

double rayAngleFromAxis(const FrontCameraModel& camera, double u_px) {
  // Eq. 17, with w of Eq. 16 for the model's field of view.
  return std::atan((camera.u0_px - u_px) / camera.focalLengthUPx());
}

bool approachFromPixelPaper(const FrontCameraModel& camera, double u_px, double v_px,
                            double altitude_m, ApproachGeometry* result) {
  if (!std::isfinite(u_px) || !std::isfinite(v_px) || !std::isfinite(altitude_m) ||
      !(altitude_m > 0.0)) {
    return false;
  }
  // Eq. 14: linear in v, fov_v over height_px (1/12 degree per pixel with the defaults).
  const double heading = (v_px - camera.v0_px) * camera.fov_v_rad / camera.height_px;
  // Eqs. 17-18. The angle of the ray from the vertical is (90 deg - depression) + theta; the
  // paper's 15 degrees is 90 - 75. Eq. 19 flips the sign for rays behind the vertical so that l
  // stays positive; we keep Eq. 18's sign throughout so that l < 0 marks "behind" (the switch
  // condition).
  const double from_vertical =
      (M_PI_2 - camera.axis_depression_rad) + rayAngleFromAxis(camera, u_px);
  if (!(std::fabs(from_vertical) < M_PI_2 - kMinDownComponent))
    return false;
  result->heading_rad = heading;
  result->distance_m = altitude_m * std::tan(from_vertical);
  return true;
}

bool approachFromPixelExact(const FrontCameraModel& camera, double u_px, double v_px,
                            double roll_rad, double pitch_rad, double altitude_m,
                            ApproachGeometry* result) {
  if (!std::isfinite(u_px) || !std::isfinite(v_px) || !std::isfinite(roll_rad) ||
      !std::isfinite(pitch_rad) || !std::isfinite(altitude_m) || !(altitude_m > 0.0)) {
    return false;
  }
  // Level the ray with roll and pitch only: the result is in the yaw-aligned level frame, so x is
  // along the drone's heading and y to its right.
  EulerAngles level;
  level.roll_rad = roll_rad;
  level.pitch_rad = pitch_rad;
  const Eigen::Vector3d ray = rotationBodyToLocal(level) * camera.rayInBody(u_px, v_px);
  if (!(ray.z() > kMinDownComponent))
    return false;
  const Eigen::Vector3d ground = ray * (altitude_m / ray.z());
  // Bearing of the platform from x_B is atan2(y, x), positive to the right; the heading of x_B
  // relative to the line to the platform is its negative.
  result->heading_rad = -std::atan2(ground.y(), ground.x());
  result->distance_m = ground.x();
  return true;
}

}  // namespace geometry
}  // namespace deck_landing
