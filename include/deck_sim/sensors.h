// Sensor models of the simulator: the AR.Drone's IMU (roll and pitch with small noise, a yaw that
// drifts: about 12 deg/min flying and 4 deg/min standing, paper Sec. 2.1.1) and its ultrasonic
// altimeter (a Bullet ray along z_B to the deck or the floor, with noise, range limits and optional
// outliers). Every random draw comes from the generator passed in.
//
// ROS-free: Eigen and std only.
#pragma once

#include <cmath>
#include <cstdint>
#include <random>
#include <string>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "deck_landing/geometry/frames.h"
#include "deck_sim/world.h"
#include "deck_landing/params/field_list.h"

namespace deck_sim {

struct ImuParams {
  double rate_hz = 100.0;                   ///< [Hz]
  double roll_pitch_noise_std_rad = 0.002;  ///< white noise on roll and pitch [rad]
  double yaw_noise_std_rad = 0.002;         ///< white noise on yaw [rad]
  double yaw_drift_flying_radps =
      12.0 * M_PI / 180.0 / 60.0;  ///< while the rotors turn [rad/s] (12 deg/min)
  double yaw_drift_ground_radps =
      4.0 * M_PI / 180.0 / 60.0;        ///< with the rotors off [rad/s] (4 deg/min)
  double gyro_noise_std_radps = 0.005;  ///< [rad/s]
  double accel_noise_std_mps2 = 0.05;   ///< [m/s^2]
  // Biases (per axis of B, none by default): a turn-on value drawn once, then a random walk,
  // b(t + dt) = b(t) + walk sqrt(dt) n, so that var(b(t) - b(0)) = walk^2 t.
  double gyro_bias_std_radps = 0.0;               ///< turn-on bias [rad/s]
  double gyro_bias_walk_radps_per_sqrt_s = 0.0;   ///< [rad/s/sqrt(s)]
  double accel_bias_std_mps2 = 0.0;               ///< turn-on bias [m/s^2]
  double accel_bias_walk_mps2_per_sqrt_s = 0.0;   ///< [m/s^2/sqrt(s)]
  /// The IMU's frame turned from B by a fixed small rotation, each axis drawn once with this std:
  /// the attitude, rates and specific force are reported in that frame [rad].
  double misalignment_std_rad = 0.0;

  bool isValid(std::string* why = nullptr) const;
};
/// The fields with their units and bounds (isValid() checks them, and how they relate), each
/// named `prefix` + its key ("imu." in a scenario).
deck_landing::params::FieldList fieldList(ImuParams& params, const std::string& prefix = "");

/// One IMU reading, as the drone's firmware reports it.
struct ImuSample {
  double stamp_s = 0.0;
  /// Attitude estimate: Eq. 6 angles of B relative to L (roll, pitch noisy; yaw noisy and
  /// drifting).
  deck_landing::geometry::EulerAngles attitude;
  /// The same as a rotation B -> N (what sensor_msgs/Imu's orientation carries).
  Eigen::Quaterniond orientation_body_to_inertial = Eigen::Quaterniond::Identity();
  Eigen::Vector3d angular_velocity_radps = Eigen::Vector3d::Zero();  ///< in B
  /// Specific force in B [m/s^2]: at rest (0, 0, -g), since z_B points down.
  Eigen::Vector3d linear_acceleration_mps2 = Eigen::Vector3d::Zero();
};

class ImuModel {
 public:
  /// Draws the drift's direction from `rng`. Throws std::invalid_argument on bad parameters. The
  /// biases and the misalignment draw from `bias_rng` (needed only when they are on), so that
  /// switching them on leaves the noise's draws alone.
  ImuModel(const ImuParams& params, double gravity_mps2, std::mt19937_64* rng,
           std::mt19937_64* bias_rng = nullptr);
  /// A reading of `truth` at `stamp_s`; the yaw drift grows since the previous reading at the
  /// flying or standing rate.
  ImuSample sample(const DroneState& truth, bool rotors_on, double stamp_s);
  /// The drift accumulated so far [rad].
  double yawDriftRad() const { return yaw_drift_rad_; }
  const Eigen::Vector3d& gyroBias() const { return gyro_bias_; }    ///< [rad/s]
  const Eigen::Vector3d& accelBias() const { return accel_bias_; }  ///< [m/s^2]
  /// The IMU frame in B.
  const Eigen::Matrix3d& misalignment() const { return misalignment_; }

 private:
  void walkBiases(double dt_s);

  ImuParams params_;
  std::mt19937_64* bias_rng_;
  bool biased_ = false, misaligned_ = false;
  Eigen::Vector3d gyro_bias_ = Eigen::Vector3d::Zero(), accel_bias_ = Eigen::Vector3d::Zero();
  Eigen::Matrix3d misalignment_ = Eigen::Matrix3d::Identity();
  double gravity_mps2_;
  std::mt19937_64* rng_;
  double drift_sign_ = 1.0;
  double yaw_drift_rad_ = 0.0;
  double last_stamp_s_ = 0.0;
  bool first_ = true;
};

/// The error of the drone's own optical-flow velocity estimate (the bottom camera's flow, which
/// the firmware's hover mode holds at zero): a bias that walks and white noise, per axis of the
/// level body frame. Zero by default (the hover mode, when on, sees the true velocity).
struct OpticalFlowParams {
  double rate_hz = 60.0;                  ///< estimates per second (the flow camera's frame rate) [Hz]
  double noise_std_mps = 0.0;             ///< white noise of each estimate [m/s]
  double bias_walk_mps_per_sqrt_s = 0.0;  ///< random-walk density of the bias [m/s/sqrt(s)]

  bool isValid(std::string* why = nullptr) const;
};
/// The fields with their units and bounds (isValid() checks them, and how they relate), each
/// named `prefix` + its key ("drone.optical_flow." in a scenario).
deck_landing::params::FieldList fieldList(OpticalFlowParams& params, const std::string& prefix = "");

/// Draws the flow estimate's error (bias and noise); a new estimate every 1 / rate_hz.
class OpticalFlowErrorModel {
 public:
  OpticalFlowErrorModel(const OpticalFlowParams& params, std::mt19937_64* rng);
  /// The error in effect at `time_s` (non-decreasing from call to call) [m/s].
  const Eigen::Vector2d& errorAt(double time_s);
  const Eigen::Vector2d& bias() const { return bias_mps_; }

 private:
  OpticalFlowParams params_;
  std::mt19937_64* rng_;
  std::int64_t last_index_ = 0;
  Eigen::Vector2d bias_mps_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d error_mps_ = Eigen::Vector2d::Zero();
};

struct SonarParams {
  double rate_hz = 25.0;             ///< [Hz]
  double noise_std_m = 0.005;        ///< white noise on the range [m]
  double min_range_m = 0.05;         ///< shorter readings are invalid (-inf, REP 117) [m]
  double max_range_m = 6.0;          ///< no echo beyond (+inf, REP 117) [m]
  double outlier_probability = 0.0;  ///< chance that a reading is a uniform draw in the range [-]
  double field_of_view_rad = 0.35;   ///< the cone's full opening [rad] (sensor_msgs/Range's)
  /// true: the echo of the nearest surface anywhere in the cone of field_of_view_rad (a deck's
  /// edge included), from rays over it; false: the surface straight along z_B.
  bool beam_cone = false;
  double dropout_probability = 0.0;  ///< chance that a reading has no echo (+inf) [-]

  bool isValid(std::string* why = nullptr) const;
};
/// The fields with their units and bounds (isValid() checks them, and how they relate), each
/// named `prefix` + its key ("sonar." in a scenario).
/// (outlier_probability and dropout_probability are not in it: a scenario sets them under
/// faults; isValid() checks them.)
deck_landing::params::FieldList fieldList(SonarParams& params, const std::string& prefix = "");

struct SonarSample {
  double stamp_s = 0.0;
  double range_m = 0.0;              ///< measured; +inf beyond max_range_m, -inf below min_range_m
  double true_range_m = 0.0;         ///< geometry along z_B (NaN when the ray hit nothing)
  bool valid = false;                ///< range_m within [min_range_m, max_range_m]
  bool outlier = false;              ///< range_m is an injected outlier
  bool dropout = false;              ///< no echo was returned (range_m +inf)
  Surface surface = Surface::kNone;  ///< what the ray hit
};

class SonarModel {
 public:
  SonarModel(const SonarParams& params, std::mt19937_64* rng);
  /// A reading from the drone's pose in `world`: the ray from B's origin along z_B.
  SonarSample sample(const World& world, double stamp_s);

 private:
  /// The nearest surface in the cone around `axis` (N) from `origin`: false when none.
  bool nearestInCone(const World& world, const Eigen::Vector3d& origin, const Eigen::Matrix3d& body,
                     double max_range_m, double* distance_m, Surface* surface) const;

  SonarParams params_;
  std::mt19937_64* rng_;
};

}  // namespace deck_sim
