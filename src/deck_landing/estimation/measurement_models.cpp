#include "deck_landing/estimation/measurement_models.h"

#include <cmath>

#include "deck_landing/estimation/kalman_filter.h"
#include "deck_landing/geometry/frames.h"

namespace deck_landing {
namespace estimation {

namespace {
constexpr double kAxisProbeLengthPx = 20.0;  // second point along the H's axis [px]
}  // namespace

bool ledGroundPoint(const geometry::FrontCameraModel& camera, ApproachModel model,
                    const Eigen::Matrix<double, 5, 1>& in, Eigen::Vector2d* out) {
  geometry::ApproachGeometry g;
  if (model == ApproachModel::kExact) {
    if (!geometry::approachFromPixelExact(camera, in(0), in(1), in(2), in(3), in(4), &g))
      return false;
    // heading = -atan2(right, forward), distance = forward: right = forward tan(-heading).
    if (std::fabs(g.distance_m) < 1e-9)
      return false;
    *out = Eigen::Vector2d(g.distance_m, g.distance_m * std::tan(-g.heading_rad));
  } else {
    if (!geometry::approachFromPixelPaper(camera, in(0), in(1), in(4), &g))
      return false;
    // Eq. 14's heading is the angle off the camera's axis line, ahead or behind.
    *out = Eigen::Vector2d(g.distance_m, std::fabs(g.distance_m) * std::tan(-g.heading_rad));
  }
  return out->allFinite();
}

bool ledObservation(const geometry::FrontCameraModel& camera, ApproachModel model, double u_px,
                    double v_px, double pixel_sigma_px, const DroneAtImage& drone,
                    LedObservation* out) {
  const auto ground_point = [&camera, model](const Eigen::Matrix<double, 5, 1>& in,
                                             Eigen::Vector2d* point) {
    return ledGroundPoint(camera, model, in, point);
  };
  Eigen::Matrix<double, 5, 1> in, step;
  in << u_px, v_px, drone.roll_rad, drone.pitch_rad, drone.height_m;
  step << 0.5, 0.5, 1e-4, 1e-4, 1e-4;
  Eigen::Matrix<double, 5, 5> in_cov = Eigen::Matrix<double, 5, 5>::Zero();
  in_cov(0, 0) = in_cov(1, 1) = pixel_sigma_px * pixel_sigma_px;
  in_cov.block<2, 2>(2, 2) = drone.attitude_covariance;
  in_cov(4, 4) = drone.height_variance_m2;
  return propagateCovariance<5, 2>(ground_point, in, step, in_cov, &out->point_level_m,
                                   &out->covariance);
}

bool locateHInLevelFrame(const geometry::BottomCameraModel& camera,
                         const Eigen::Matrix<double, 6, 1>& in, Eigen::Vector3d* out) {
  geometry::EulerAngles level;
  level.roll_rad = in(3);
  level.pitch_rad = in(4);
  geometry::PixelOnPlane centre, probe;
  if (!geometry::locatePixel(camera, in(0), in(1), level, in(5), &centre))
    return false;
  if (!geometry::locatePixel(camera, in(0) + kAxisProbeLengthPx * std::sin(in(2)),
                             in(1) + kAxisProbeLengthPx * std::cos(in(2)), level, in(5), &probe))
    return false;
  const Eigen::Vector3d axis = probe.in_local_m - centre.in_local_m;
  *out =
      Eigen::Vector3d(centre.in_local_m.x(), centre.in_local_m.y(), std::atan2(axis.y(), axis.x()));
  return true;
}

bool hLevelObservation(const geometry::BottomCameraModel& camera, double u_px, double v_px,
                       double angle_rad, double pixel_sigma_px, double angle_sigma_rad,
                       const DroneAtImage& drone, HLevelObservation* out) {
  Eigen::Matrix<double, 6, 1> in, step;
  in << u_px, v_px, angle_rad, drone.roll_rad, drone.pitch_rad, drone.height_m;
  step << 0.5, 0.5, 1e-3, 1e-4, 1e-4, 1e-4;
  Eigen::Vector3d reference;
  if (!locateHInLevelFrame(camera, in, &reference))
    return false;
  // Keep the angle continuous around the reference so the differences do not see a wrap.
  const auto located = [&](const Eigen::Matrix<double, 6, 1>& x, Eigen::Vector3d* value) {
    if (!locateHInLevelFrame(camera, x, value))
      return false;
    (*value)(2) = reference(2) + geometry::wrapAngle((*value)(2) - reference(2));
    return true;
  };
  Eigen::Matrix<double, 6, 6> in_cov = Eigen::Matrix<double, 6, 6>::Zero();
  in_cov(0, 0) = in_cov(1, 1) = pixel_sigma_px * pixel_sigma_px;
  in_cov(2, 2) = angle_sigma_rad * angle_sigma_rad;
  in_cov.block<2, 2>(3, 3) = drone.attitude_covariance;
  // The height's error enters as measurement noise of its variance. It is correlated from frame to
  // frame, which KF2 neglects: its share scales with the H's offset over the height (x_l dz / z_l)
  // and is small over the deck (measured in test_estimator's NEES study at 0.15 m off the H).
  in_cov(5, 5) = drone.height_variance_m2;
  return propagateCovariance<6, 3>(located, in, step, in_cov, &out->value, &out->covariance,
                                   &out->jacobian);
}

}  // namespace estimation
}  // namespace deck_landing
