// The estimator's two observation models: what one detection says in the drone's level frame
// (x forward along the heading, y right, z down; the yaw left out), and its covariance from the
// pixel noise, the attitude and the height, propagated to first order by central differences.
//
//   LED (approach stage)  the platform's centroid (u, v) in the front camera, the attitude and the
//                         altitude -> the platform's ground point (forward, right) [m]:
//                         geometry::approachFromPixelExact, or the paper's Eqs. 14-18.
//   H (landing stage)     the H's centre (u, v) and angle gamma in the bottom camera, the attitude
//                         and the height z_l -> the H centre (x, y) [m] and the angle of its axis
//                         [rad]: Eqs. 25-27 with the yaw 0, for the centre and a probe along the
//                         axis.
//
// ROS-free: Eigen and std only.
#pragma once

#include <Eigen/Core>

#include "deck_landing/geometry/bottom_camera.h"
#include "deck_landing/geometry/front_camera.h"

namespace deck_landing {
namespace estimation {

/// Which approach-stage geometry turns the LED pixel into a ground point.
enum class ApproachModel {
  kExact,  ///< geometry::approachFromPixelExact: the tilted, rolled pinhole, with roll and pitch
  kPaper,  ///< geometry::approachFromPixelPaper: Eq. 14 (heading linear in v) and Eqs. 15-18
};

/// The drone when the image was taken: its attitude and its height over the deck, with their
/// uncertainties.
struct DroneAtImage {
  double roll_rad = 0.0;
  double pitch_rad = 0.0;
  Eigen::Matrix2d attitude_covariance = Eigen::Matrix2d::Zero();  ///< of (roll, pitch) [rad^2]
  double height_m = 0.0;            ///< the camera above the deck's surface (z_l) [m]
  double height_variance_m2 = 0.0;  ///< [m^2]
};

/// The platform's ground point seen by the front camera, in the level frame.
struct LedObservation {
  Eigen::Vector2d point_level_m = Eigen::Vector2d::Zero();  ///< (forward, right) [m]
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Zero();     ///< [m^2]
};

/// The H seen by the bottom camera, in the level frame.
struct HLevelObservation {
  Eigen::Vector3d value =
      Eigen::Vector3d::Zero();  ///< (x [m], y [m], axis angle from x to y [rad])
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  /// d(value)/d(u, v, gamma, roll, pitch, height): the attitude's columns are 3 and 4.
  Eigen::Matrix<double, 3, 6> jacobian = Eigen::Matrix<double, 3, 6>::Zero();
};

/// (u, v, roll, pitch, altitude) -> the ground point (forward, right) under `model`; false when
/// the ray misses the ground (or the distance is 0 for the exact model).
bool ledGroundPoint(const geometry::FrontCameraModel& camera, ApproachModel model,
                    const Eigen::Matrix<double, 5, 1>& in, Eigen::Vector2d* point_level_m);

/// The LED centroid (u_px, v_px), of noise `pixel_sigma_px` on each axis, as an observation;
/// false when ledGroundPoint() fails at the centroid or at a difference step around it.
bool ledObservation(const geometry::FrontCameraModel& camera, ApproachModel model, double u_px,
                    double v_px, double pixel_sigma_px, const DroneAtImage& drone,
                    LedObservation* out);

/// (u, v, gamma, roll, pitch, z_l) -> the H centre and the angle of its axis in the level frame
/// (the axis leaves the image along (sin gamma, cos gamma) in (u, v)); false when a ray misses
/// the deck.
bool locateHInLevelFrame(const geometry::BottomCameraModel& camera,
                         const Eigen::Matrix<double, 6, 1>& in, Eigen::Vector3d* out);

/// The H detection (u_px, v_px, angle_rad) as an observation, with the pixel noise
/// `pixel_sigma_px` and the angle noise `angle_sigma_rad`; the angle kept continuous around its
/// value at the detection. False when a ray misses the deck.
bool hLevelObservation(const geometry::BottomCameraModel& camera, double u_px, double v_px,
                       double angle_rad, double pixel_sigma_px, double angle_sigma_rad,
                       const DroneAtImage& drone, HLevelObservation* out);

}  // namespace estimation
}  // namespace deck_landing
