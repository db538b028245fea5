#include "deck_sim/sensors.h"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace deck_sim {

namespace {
bool fail(std::string* why, const std::string& text) {
  if (why)
    *why = text;
  return false;
}
bool nonNegative(double v) {
  return std::isfinite(v) && v >= 0.0;
}

double gaussian(std::mt19937_64* rng, double std_dev) {
  if (std_dev <= 0.0)
    return 0.0;  // no draw: switching a noise off leaves the other streams alone
  return std::normal_distribution<double>(0.0, std_dev)(*rng);
}
}  // namespace

bool ImuParams::isValid(std::string* why) const {
  if (!std::isfinite(rate_hz) || rate_hz <= 0.0)
    return fail(why, "rate_hz must be positive");
  if (!nonNegative(roll_pitch_noise_std_rad))
    return fail(why, "roll_pitch_noise_std_rad must not be negative");
  if (!nonNegative(yaw_noise_std_rad))
    return fail(why, "yaw_noise_std_rad must not be negative");
  if (!nonNegative(yaw_drift_flying_radps))
    return fail(why, "yaw_drift_flying_radps must not be negative");
  if (!nonNegative(yaw_drift_ground_radps))
    return fail(why, "yaw_drift_ground_radps must not be negative");
  if (!nonNegative(gyro_noise_std_radps))
    return fail(why, "gyro_noise_std_radps must not be negative");
  if (!nonNegative(accel_noise_std_mps2))
    return fail(why, "accel_noise_std_mps2 must not be negative");
  if (!nonNegative(gyro_bias_std_radps) || gyro_bias_std_radps > 1.0)
    return fail(why, "gyro_bias_std_radps must lie in [0, 1] rad/s");
  if (!nonNegative(gyro_bias_walk_radps_per_sqrt_s) || gyro_bias_walk_radps_per_sqrt_s > 0.1)
    return fail(why, "gyro_bias_walk_radps_per_sqrt_s must lie in [0, 0.1]");
  if (!nonNegative(accel_bias_std_mps2) || accel_bias_std_mps2 > 2.0)
    return fail(why, "accel_bias_std_mps2 must lie in [0, 2] m/s^2");
  if (!nonNegative(accel_bias_walk_mps2_per_sqrt_s) || accel_bias_walk_mps2_per_sqrt_s > 0.5)
    return fail(why, "accel_bias_walk_mps2_per_sqrt_s must lie in [0, 0.5]");
  if (!nonNegative(misalignment_std_rad) || misalignment_std_rad > 0.2)
    return fail(why, "misalignment_std_rad must lie in [0, 0.2] rad");
  return true;
}

ImuModel::ImuModel(const ImuParams& params, double gravity_mps2, std::mt19937_64* rng,
                   std::mt19937_64* bias_rng)
    : params_(params), bias_rng_(bias_rng), gravity_mps2_(gravity_mps2), rng_(rng) {
  std::string why;
  if (!params_.isValid(&why))
    throw std::invalid_argument("imu." + why);
  drift_sign_ = std::bernoulli_distribution(0.5)(*rng_) ? 1.0 : -1.0;
  biased_ = params_.gyro_bias_std_radps > 0.0 || params_.gyro_bias_walk_radps_per_sqrt_s > 0.0 ||
            params_.accel_bias_std_mps2 > 0.0 || params_.accel_bias_walk_mps2_per_sqrt_s > 0.0;
  misaligned_ = params_.misalignment_std_rad > 0.0;
  if ((biased_ || misaligned_) && !bias_rng_)
    throw std::invalid_argument("imu: biases and misalignment need a generator");
  for (int i = 0; i < 3; ++i) {
    gyro_bias_[i] = gaussian(bias_rng_, params_.gyro_bias_std_radps);
    accel_bias_[i] = gaussian(bias_rng_, params_.accel_bias_std_mps2);
  }
  if (misaligned_) {
    Eigen::Vector3d angles;
    for (int i = 0; i < 3; ++i)
      angles[i] = gaussian(bias_rng_, params_.misalignment_std_rad);
    misalignment_ = Eigen::AngleAxisd(angles.norm(), angles.normalized()).toRotationMatrix();
  }
}

void ImuModel::walkBiases(double dt_s) {
  const double gyro_step = params_.gyro_bias_walk_radps_per_sqrt_s * std::sqrt(dt_s);
  const double accel_step = params_.accel_bias_walk_mps2_per_sqrt_s * std::sqrt(dt_s);
  for (int i = 0; i < 3; ++i) {
    gyro_bias_[i] += gaussian(bias_rng_, gyro_step);
    accel_bias_[i] += gaussian(bias_rng_, accel_step);
  }
}

ImuSample ImuModel::sample(const DroneState& truth, bool rotors_on, double stamp_s) {
  const double dt = first_ ? 0.0 : stamp_s - last_stamp_s_;
  first_ = false;
  last_stamp_s_ = stamp_s;
  yaw_drift_rad_ += drift_sign_ * dt *
                    (rotors_on ? params_.yaw_drift_flying_radps : params_.yaw_drift_ground_radps);

  if (biased_ && dt > 0.0)
    walkBiases(dt);

  // The attitude, rates and force of the IMU's frame: B's, or B's turned by the misalignment.
  const deck_landing::geometry::EulerAngles attitude =
      misaligned_ ? eulerFromBodyToInertial(truth.pose.linear() * misalignment_) : truth.attitude;
  ImuSample s;
  s.stamp_s = stamp_s;
  s.attitude.roll_rad = attitude.roll_rad + gaussian(rng_, params_.roll_pitch_noise_std_rad);
  s.attitude.pitch_rad = attitude.pitch_rad + gaussian(rng_, params_.roll_pitch_noise_std_rad);
  s.attitude.yaw_rad = deck_landing::geometry::wrapAngle(attitude.yaw_rad + yaw_drift_rad_ +
                                                         gaussian(rng_, params_.yaw_noise_std_rad));
  s.orientation_body_to_inertial = Eigen::Quaterniond(bodyToInertial(s.attitude));
  const Eigen::Vector3d rates = misaligned_
                                    ? Eigen::Vector3d(misalignment_.transpose() *
                                                      truth.angular_velocity_body_radps)
                                    : truth.angular_velocity_body_radps;
  for (int i = 0; i < 3; ++i) {
    s.angular_velocity_radps[i] = rates[i] + gaussian(rng_, params_.gyro_noise_std_radps);
  }
  // An accelerometer measures the specific force a - g, in B.
  const Eigen::Vector3d specific_force_n =
      truth.acceleration_mps2 + Eigen::Vector3d(0.0, 0.0, gravity_mps2_);
  s.linear_acceleration_mps2 = truth.pose.linear().transpose() * specific_force_n;
  if (misaligned_)
    s.linear_acceleration_mps2 = misalignment_.transpose() * s.linear_acceleration_mps2;
  for (int i = 0; i < 3; ++i) {
    s.linear_acceleration_mps2[i] += gaussian(rng_, params_.accel_noise_std_mps2);
  }
  if (biased_) {
    s.angular_velocity_radps += gyro_bias_;
    s.linear_acceleration_mps2 += accel_bias_;
  }
  return s;
}

bool OpticalFlowParams::isValid(std::string* why) const {
  if (!std::isfinite(rate_hz) || rate_hz <= 0.0 || rate_hz > 1000.0)
    return fail(why, "rate_hz must lie in (0, 1000] Hz");
  if (!nonNegative(noise_std_mps) || noise_std_mps > 5.0)
    return fail(why, "noise_std_mps must lie in [0, 5] m/s");
  if (!nonNegative(bias_walk_mps_per_sqrt_s) || bias_walk_mps_per_sqrt_s > 1.0)
    return fail(why, "bias_walk_mps_per_sqrt_s must lie in [0, 1] m/s/sqrt(s)");
  return true;
}

OpticalFlowErrorModel::OpticalFlowErrorModel(const OpticalFlowParams& params,
                                             std::mt19937_64* rng)
    : params_(params), rng_(rng) {
  std::string why;
  if (!params_.isValid(&why))
    throw std::invalid_argument("optical_flow." + why);
}

const Eigen::Vector2d& OpticalFlowErrorModel::errorAt(double time_s) {
  const auto index = static_cast<std::int64_t>(std::floor(time_s * params_.rate_hz));
  const double walk = params_.bias_walk_mps_per_sqrt_s * std::sqrt(1.0 / params_.rate_hz);
  for (; last_index_ < index; ++last_index_) {
    for (int i = 0; i < 2; ++i) {
      bias_mps_[i] += gaussian(rng_, walk);
      error_mps_[i] = bias_mps_[i] + gaussian(rng_, params_.noise_std_mps);
    }
  }
  return error_mps_;
}

bool SonarParams::isValid(std::string* why) const {
  if (!std::isfinite(rate_hz) || rate_hz <= 0.0)
    return fail(why, "rate_hz must be positive");
  if (!nonNegative(noise_std_m))
    return fail(why, "noise_std_m must not be negative");
  if (!nonNegative(min_range_m))
    return fail(why, "min_range_m must not be negative");
  if (!std::isfinite(max_range_m) || max_range_m <= min_range_m)
    return fail(why, "max_range_m must be greater than min_range_m");
  if (!std::isfinite(outlier_probability) || outlier_probability < 0.0 || outlier_probability > 1.0)
    return fail(why, "outlier_probability must lie in [0, 1]");
  if (!std::isfinite(field_of_view_rad) || field_of_view_rad <= 0.0 || field_of_view_rad >= M_PI)
    return fail(why, "field_of_view_rad must lie in (0, pi)");
  if (!std::isfinite(dropout_probability) || dropout_probability < 0.0 || dropout_probability > 1.0)
    return fail(why, "dropout_probability must lie in [0, 1]");
  return true;
}

bool SonarModel::nearestInCone(const World& world, const Eigen::Vector3d& origin,
                               const Eigen::Matrix3d& body, double max_range_m,
                               double* distance_m, Surface* surface) const {
  // The axis, and rings at half and all of the half-opening, 12 rays each: a surface of the
  // deck's size (0.6 m) within 6 m falls between no two rays of the outer ring.
  constexpr int kRings = 2, kRaysPerRing = 12;
  const double half_opening = 0.5 * params_.field_of_view_rad;
  bool hit = false;
  for (int ring = 0; ring <= kRings; ++ring) {
    const double off_axis = half_opening * ring / kRings;
    for (int k = 0; k < (ring == 0 ? 1 : kRaysPerRing); ++k) {
      const double azimuth = 2.0 * M_PI * (k + 0.5 * (ring % 2)) / kRaysPerRing;
      const Eigen::Vector3d in_body(std::sin(off_axis) * std::cos(azimuth),
                                    std::sin(off_axis) * std::sin(azimuth), std::cos(off_axis));
      double d = 0.0;
      Surface what = Surface::kNone;
      if (world.rayTest(origin, body * in_body, max_range_m, &d, &what) && (!hit || d < *distance_m)) {
        hit = true;
        *distance_m = d;
        *surface = what;
      }
    }
  }
  return hit;
}

SonarModel::SonarModel(const SonarParams& params, std::mt19937_64* rng)
    : params_(params), rng_(rng) {
  std::string why;
  if (!params_.isValid(&why))
    throw std::invalid_argument("sonar." + why);
}

SonarSample SonarModel::sample(const World& world, double stamp_s) {
  SonarSample s;
  s.stamp_s = stamp_s;
  const DroneState truth = world.droneState();
  const Eigen::Vector3d down_body = truth.pose.linear().col(2);  // z_B in N
  double distance = 0.0;
  // Look a little beyond the maximum so that a reading just past it is reported as such.
  const bool hit =
      params_.beam_cone
          ? nearestInCone(world, truth.pose.translation(), truth.pose.linear(),
                          2.0 * params_.max_range_m, &distance, &s.surface)
          : world.rayTest(truth.pose.translation(), down_body, 2.0 * params_.max_range_m,
                          &distance, &s.surface);
  s.true_range_m = hit ? distance : std::numeric_limits<double>::quiet_NaN();
  double measured = hit ? distance + gaussian(rng_, params_.noise_std_m)
                        : std::numeric_limits<double>::infinity();
  if (params_.outlier_probability > 0.0 &&
      std::bernoulli_distribution(params_.outlier_probability)(*rng_)) {
    measured =
        std::uniform_real_distribution<double>(params_.min_range_m, params_.max_range_m)(*rng_);
    s.outlier = true;
  }
  if (params_.dropout_probability > 0.0 &&
      std::bernoulli_distribution(params_.dropout_probability)(*rng_)) {
    measured = std::numeric_limits<double>::infinity();  // no echo
    s.outlier = false;
    s.dropout = true;
  }
  if (measured > params_.max_range_m) {
    s.range_m = std::numeric_limits<double>::infinity();
  } else if (measured < params_.min_range_m) {
    s.range_m = -std::numeric_limits<double>::infinity();
  } else {
    s.range_m = measured;
    s.valid = true;
  }
  return s;
}

}  // namespace deck_sim
