// A synthetic world for the estimator's tests: a truth trajectory of the drone over the deck, and
// sensors with known, seeded noise that see it through the geometry headers (the same pinhole
// models the simulator renders with).
//
// World frame W: north-east-down, origin at the H centre's mean position; the deck heaves along
// -z (heave e up: the H is at (0, 0, -e)). The drone's lens is at d; the H relative to the drone in
// L is (-d_x, -d_y, -e - d_z).
#pragma once

#include <random>

#include <Eigen/Core>

#include "deck_landing/estimation/estimator.h"
#include "deck_landing/geometry/bottom_camera.h"
#include "deck_landing/geometry/frames.h"
#include "deck_landing/geometry/front_camera.h"

namespace synthetic {

struct Truth {
  double t = 0.0;
  Eigen::Vector3d drone_m = Eigen::Vector3d(0, 0, -1);  ///< lens position in W [m]
  Eigen::Vector3d velocity_mps = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel_mps2 = Eigen::Vector3d::Zero();
  deck_landing::geometry::EulerAngles attitude;
  Eigen::Vector3d euler_rates = Eigen::Vector3d::Zero();  ///< d(roll, pitch, yaw)/dt [rad/s]
  double heave_m = 0.0;
  double heave_rate_mps = 0.0;

  double xL() const { return -drone_m.x(); }
  double yL() const { return -drone_m.y(); }
  double zL() const { return -heave_m - drone_m.z(); }
  double altitude() const { return -drone_m.z(); }  ///< above the deck's mean level
};

struct Noise {
  double attitude_rad = 0.005;
  double yaw_drift_walk_rad2_per_s = 1.5e-4;  ///< random walk of the IMU's yaw error
  double gyro_radps = 0.01;                   ///< per sample
  double accel_mps2 = 0.05;                   ///< per sample
  double accel_bias_up_mps2 = 0.0;            ///< bias of the vertical acceleration
  double sonar_m = 0.01;
  double h_px = 1.0;
  double h_angle_rad = 0.02;
  double led_px = 2.0;
  double imu_yaw_offset_rad = 0.0;  ///< the IMU's yaw minus the truth at t = 0
};

/// Noisy sensors of the truth; every draw from one seeded generator.
class Sensors {
 public:
  Sensors(unsigned seed, const Noise& noise, double pad_set_angle_rad = 0.0);

  deck_landing::estimation::ImuSample imu(const Truth& truth, double dt_s);
  deck_landing::estimation::SonarSample sonar(const Truth& truth);
  /// False when the H centre (or its axis probe) is outside the bottom image.
  bool h(const Truth& truth, deck_landing::estimation::HDetectionSample* out);
  /// False when the platform centre is outside the front image.
  bool led(const Truth& truth, deck_landing::estimation::LedDetectionSample* out);

  double imuYawError() const { return yaw_drift_; }
  /// False: report the H and the LEDs wherever they project, inside the image or not.
  bool require_in_image = true;
  /// False: IMU samples without rates and accelerations (a driver that fills only the orientation).
  bool imu_vectors = true;
  double normal(double sigma) { return sigma * gauss_(rng_); }

  deck_landing::geometry::BottomCameraModel bottom;
  deck_landing::geometry::FrontCameraModel front;
  /// The bottom camera's mounting: its axes in B (identity: as the estimator assumes, Eq. 7).
  Eigen::Matrix3d bottom_mount = Eigen::Matrix3d::Identity();

 private:
  Noise noise_;
  double pad_set_angle_rad_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> gauss_{0.0, 1.0};
  double yaw_drift_ = 0.0;
};

/// Estimator parameters matching `noise`, for IMU samples `imu_dt_s` apart (per-sample noise to
/// noise density).
deck_landing::estimation::EstimatorParams paramsFor(const Noise& noise, double imu_dt_s = 0.01);

/// Error of the estimate in (x_l, y_l, z_l, roll, pitch, yaw), the yaw wrapped.
Eigen::Matrix<double, 6, 1> error(const deck_landing::estimation::Estimate& e, const Truth& truth);

}  // namespace synthetic
