#include "synthetic.h"

#include <cmath>

namespace dg = deck_landing::geometry;
namespace de = deck_landing::estimation;

namespace synthetic {

namespace {
constexpr double kGravity = 9.80665;

// Body rates (p, q, r) from the Euler rates of the yaw-pitch-roll order (Eq. 6).
Eigen::Vector3d bodyRates(const dg::EulerAngles& a, const Eigen::Vector3d& d) {
  const double sf = std::sin(a.roll_rad), cf = std::cos(a.roll_rad);
  const double st = std::sin(a.pitch_rad), ct = std::cos(a.pitch_rad);
  return Eigen::Vector3d(d.x() - d.z() * st, d.y() * cf + d.z() * sf * ct,
                         -d.y() * sf + d.z() * cf * ct);
}
}  // namespace

Sensors::Sensors(unsigned seed, const Noise& noise, double pad_set_angle_rad)
    : noise_(noise), pad_set_angle_rad_(pad_set_angle_rad), rng_(seed) {
  yaw_drift_ = noise.imu_yaw_offset_rad;
}

de::ImuSample Sensors::imu(const Truth& truth, double dt_s) {
  yaw_drift_ += normal(std::sqrt(noise_.yaw_drift_walk_rad2_per_s * dt_s));
  de::ImuSample s;
  s.stamp_s = truth.t;
  s.roll_rad = truth.attitude.roll_rad + normal(noise_.attitude_rad);
  s.pitch_rad = truth.attitude.pitch_rad + normal(noise_.attitude_rad);
  s.yaw_rad = dg::wrapAngle(truth.attitude.yaw_rad + yaw_drift_);
  s.has_rates = imu_vectors;
  s.body_rates_radps = bodyRates(truth.attitude, truth.euler_rates) +
                       Eigen::Vector3d(normal(noise_.gyro_radps), normal(noise_.gyro_radps),
                                       normal(noise_.gyro_radps));
  s.has_specific_force = imu_vectors;
  // f_B = C_L^B (a_L - g_L), g_L = (0, 0, g) in north-east-down.
  const Eigen::Matrix3d c = dg::rotationBodyToLocal(truth.attitude);
  s.specific_force_mps2 = c.transpose() * (truth.accel_mps2 - Eigen::Vector3d(0, 0, kGravity)) +
                          Eigen::Vector3d(normal(noise_.accel_mps2), normal(noise_.accel_mps2),
                                          normal(noise_.accel_mps2)) +
                          c.transpose() * Eigen::Vector3d(0, 0, -noise_.accel_bias_up_mps2);
  return s;
}

de::SonarSample Sensors::sonar(const Truth& truth) {
  de::SonarSample s;
  s.stamp_s = truth.t;
  // Along z_B to the (level) deck surface.
  s.range_m =
      truth.zL() / (std::cos(truth.attitude.roll_rad) * std::cos(truth.attitude.pitch_rad)) +
      normal(noise_.sonar_m);
  s.min_range_m = 0.02;
  s.max_range_m = 6.0;
  return s;
}

bool Sensors::h(const Truth& truth, de::HDetectionSample* out) {
  const Eigen::Matrix3d c = dg::rotationBodyToLocal(truth.attitude);
  const Eigen::Vector3d h_centre(0.0, 0.0, -truth.heave_m);
  const Eigen::Vector3d axis(std::cos(pad_set_angle_rad_), std::sin(pad_set_angle_rad_), 0.0);
  Eigen::Vector2d uv, uv_probe;
  const Eigen::Matrix3d local_to_camera = bottom_mount.transpose() * c.transpose();
  if (!bottom.project(local_to_camera * (h_centre - truth.drone_m), &uv) ||
      !bottom.project(local_to_camera * (h_centre + 0.05 * axis - truth.drone_m), &uv_probe) ||
      (require_in_image && !bottom.contains(uv))) {
    return false;
  }
  const Eigen::Vector2d d = uv_probe - uv;
  out->stamp_s = truth.t;
  out->found = true;
  out->u_px = uv.x() + normal(noise_.h_px);
  out->v_px = uv.y() + normal(noise_.h_px);
  // gamma from the v axis toward +u, modulo pi as the detector reports it.
  out->angle_rad = dg::wrapHalfTurn(std::atan2(d.x(), d.y()) + normal(noise_.h_angle_rad));
  return true;
}

bool Sensors::led(const Truth& truth, de::LedDetectionSample* out) {
  const Eigen::Matrix3d c = dg::rotationBodyToLocal(truth.attitude);
  const Eigen::Vector3d centre(0.0, 0.0, -truth.heave_m);
  Eigen::Vector2d uv;
  if (!front.project(c.transpose() * (centre - truth.drone_m), &uv) ||
      (require_in_image && !front.contains(uv)))
    return false;
  out->stamp_s = truth.t;
  out->found = true;
  out->u_px = uv.x() + normal(noise_.led_px);
  out->v_px = uv.y() + normal(noise_.led_px);
  return true;
}

de::EstimatorParams paramsFor(const Noise& noise, double imu_dt_s) {
  de::EstimatorParams p;
  p.kf1.gyro_sigma_radps = noise.gyro_radps * std::sqrt(imu_dt_s);
  p.kf1.acceleration_sigma_mps2 = noise.accel_mps2 * std::sqrt(imu_dt_s);
  p.kf1.attitude_sigma_rad = noise.attitude_rad;
  p.kf1.sonar_sigma_m = noise.sonar_m;
  p.h_pixel_sigma_px = noise.h_px;
  p.h_angle_sigma_rad = noise.h_angle_rad;
  p.led_pixel_sigma_px = noise.led_px;
  p.kf2.yaw_walk_rad2_per_s = noise.yaw_drift_walk_rad2_per_s;
  // The horizontal acceleration from the IMU errs by its own noise and by g times the attitude's;
  // KF2 models the second itself, from kf1.attitude_sigma_rad (it is shared with the H).
  p.kf2.acceleration_sigma_mps2 = noise.accel_mps2 * std::sqrt(imu_dt_s);
  // The approach filter counts both as white (the platform does not move here).
  p.approach.acceleration_sigma_mps2 =
      std::hypot(noise.accel_mps2, 9.80665 * noise.attitude_rad) * std::sqrt(imu_dt_s);
  return p;
}

Eigen::Matrix<double, 6, 1> error(const de::Estimate& e, const Truth& truth) {
  Eigen::Matrix<double, 6, 1> err;
  err << e.x_l_m - truth.xL(), e.y_l_m - truth.yL(), e.z_l_m - truth.zL(),
      e.roll_rad - truth.attitude.roll_rad, e.pitch_rad - truth.attitude.pitch_rad,
      dg::wrapAngle(e.yaw_rad - truth.attitude.yaw_rad);
  return err;
}

}  // namespace synthetic
