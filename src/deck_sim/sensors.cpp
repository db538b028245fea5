#include "deck_sim/sensors.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "deck_landing/params/validation.h"

namespace deck_sim {

namespace dp = deck_landing::params;
using dp::Bounds;
using dp::fail;
using dp::FieldList;

namespace {

double gaussian(std::mt19937_64* rng, double std_dev) {
  if (std_dev <= 0.0)
    return 0.0;  // no draw: switching a noise off leaves the other streams alone
  return std::normal_distribution<double>(0.0, std_dev)(*rng);
}
}  // namespace

FieldList fieldList(ImuParams& p, const std::string& prefix) {
  const auto noise = [&](const char* key, double& value, const char* unit, const char* doc) {
    return dp::real(prefix + key, value, unit, Bounds::nonNegative(), doc);
  };
  return {
      dp::real(prefix + "rate_hz", p.rate_hz, "Hz", Bounds::positive(), "readings per second"),
      noise("roll_pitch_noise_std_rad", p.roll_pitch_noise_std_rad, "rad", "attitude noise"),
      noise("yaw_noise_std_rad", p.yaw_noise_std_rad, "rad", "heading noise"),
      noise("yaw_drift_flying_radps", p.yaw_drift_flying_radps, "rad/s", "heading drift, flying"),
      noise("yaw_drift_ground_radps", p.yaw_drift_ground_radps, "rad/s", "heading drift, landed"),
      noise("gyro_noise_std_radps", p.gyro_noise_std_radps, "rad/s", "rate noise"),
      noise("accel_noise_std_mps2", p.accel_noise_std_mps2, "m/s^2", "specific-force noise"),
      dp::real(prefix + "gyro_bias_std_radps", p.gyro_bias_std_radps, "rad/s",
               Bounds::within(0.0, 1.0), "turn-on gyro bias, drawn per axis"),
      dp::real(prefix + "gyro_bias_walk_radps_per_sqrt_s", p.gyro_bias_walk_radps_per_sqrt_s,
               "rad/s/sqrt(s)", Bounds::within(0.0, 0.1), "random walk of the gyro bias"),
      dp::real(prefix + "accel_bias_std_mps2", p.accel_bias_std_mps2, "m/s^2",
               Bounds::within(0.0, 2.0), "turn-on accelerometer bias, drawn per axis"),
      dp::real(prefix + "accel_bias_walk_mps2_per_sqrt_s", p.accel_bias_walk_mps2_per_sqrt_s,
               "m/s^2/sqrt(s)", Bounds::within(0.0, 0.5), "random walk of the accelerometer bias"),
      dp::real(prefix + "misalignment_std_rad", p.misalignment_std_rad, "rad",
               Bounds::within(0.0, 0.2), "the IMU frame turned from B, each axis drawn once"),
  };
}

bool ImuParams::isValid(std::string* why) const {
  ImuParams copy = *this;
  return dp::checkFields(fieldList(copy), why);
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

FieldList fieldList(OpticalFlowParams& p, const std::string& prefix) {
  return {
      dp::real(prefix + "rate_hz", p.rate_hz, "Hz", Bounds::aboveUpTo(0.0, 1000.0),
               "velocity estimates per second"),
      dp::real(prefix + "noise_std_mps", p.noise_std_mps, "m/s", Bounds::within(0.0, 5.0),
               "white noise of each estimate"),
      dp::real(prefix + "bias_walk_mps_per_sqrt_s", p.bias_walk_mps_per_sqrt_s, "m/s/sqrt(s)",
               Bounds::within(0.0, 1.0), "random walk of the estimate's bias"),
  };
}

bool OpticalFlowParams::isValid(std::string* why) const {
  OpticalFlowParams copy = *this;
  return dp::checkFields(fieldList(copy), why);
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

FieldList fieldList(SonarParams& p, const std::string& prefix) {
  return {
      dp::real(prefix + "rate_hz", p.rate_hz, "Hz", Bounds::positive(), "readings per second"),
      dp::real(prefix + "noise_std_m", p.noise_std_m, "m", Bounds::nonNegative(), "range noise"),
      dp::real(prefix + "min_range_m", p.min_range_m, "m", Bounds::nonNegative(),
               "shorter readings are -inf (REP 117)"),
      dp::real(prefix + "max_range_m", p.max_range_m, "m", Bounds::finite(),
               "no echo beyond: +inf; above min_range_m"),
      dp::real(prefix + "field_of_view_rad", p.field_of_view_rad, "rad",
               Bounds::between(0.0, M_PI), "the beam's full opening"),
      dp::boolean(prefix + "beam_cone", p.beam_cone,
                  "true: the nearest surface in the beam; false: straight along z_B"),
  };
}

bool SonarParams::isValid(std::string* why) const {
  SonarParams copy = *this;
  if (!dp::checkFields(fieldList(copy), why))
    return false;
  if (max_range_m <= min_range_m)
    return fail(why, "max_range_m must be greater than min_range_m");
  // Not in the list: a scenario sets them under faults.
  if (!Bounds::within(0.0, 1.0).contains(outlier_probability))
    return fail(why, "outlier_probability must lie in [0, 1]");
  if (!Bounds::within(0.0, 1.0).contains(dropout_probability))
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
