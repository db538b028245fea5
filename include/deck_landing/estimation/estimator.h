// The shared estimator (paper Secs. 4.3 and 5.2): one estimate of the H centre relative to the
// drone and of the drone's attitude, from the first sight of the LEDs to touchdown.
//
//   approach stage  LED centroid (front camera) -> ground point of the platform in the level frame
//                   (approachFromPixelExact by default, or the paper's Eqs. 14-18) ->
//                   ApproachFilter
//                   -> heading and horizontal distance l (l < 0: the switch condition).
//   landing stage   sonar + IMU -> KF1 (z_l, phi, theta, and the deck's heave);
//                   H detection (bottom camera) -> Eqs. 25-27 and Eq. 24 -> KF2 (x_l, y_l, psi).
//
// The yaw psi is one state from start to end: before the first H it is the IMU's (drifting) yaw
// plus imu_yaw_offset_rad, carried by the IMU's increments; each H fixes it modulo pi, on the
// branch nearest the prediction, so it never flips by 180 degrees. At the first H, KF2's position
// starts from the approach stage's estimate (when recent), so the handover does not jump.
//
// Inputs are rejected (and counted by source and reason) when a field is NaN or inf, a range is
// zero or negative or outside the sonar's limits (never wider than the configured ones), a value
// is physically impossible (a body rate beyond 35 rad/s, a specific force beyond 16 g, an angle
// outside its range, a detection outside the image), a stamp lies in the future or beyond the
// horizon, or the innovation gate fails. A clock that goes backward (a simulator restart) resets
// the filters. No estimate ever carries a NaN.
//
// The observation models (LED and H) are in measurement_models.h, the IMU's recent readings in
// imu_history.h; the Estimator wires them to the filters, the gates and the counters.
//
// Time: seconds on the caller's clock (sim time under /clock), passed in. ROS-free: Eigen and std.
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include <Eigen/Core>

#include "deck_landing/estimation/filters.h"
#include "deck_landing/estimation/imu_history.h"
#include "deck_landing/estimation/measurement_models.h"
#include "deck_landing/geometry/bottom_camera.h"
#include "deck_landing/geometry/front_camera.h"

namespace deck_landing {
namespace estimation {

struct EstimatorParams {
  geometry::FrontCameraModel front_camera;    ///< until a camera_info says otherwise
  geometry::BottomCameraModel bottom_camera;  ///< until a camera_info says otherwise
  ApproachModel approach_model = ApproachModel::kExact;
  ApproachFilterParams approach;
  AttitudeAltitudeParams kf1;
  PositionYawParams kf2;

  double led_pixel_sigma_px = 2.0;  ///< noise of the LED centroid (u, v) [px]
  double h_pixel_sigma_px = 1.0;    ///< noise of the H centre (u, v) [px]
  double h_angle_sigma_rad = 0.02;  ///< noise of the H's angle gamma [rad]
  double pad_set_angle_rad = 0.0;   ///< delta of Eq. 24: the H's axis from north [rad]
  double deck_half_size_m = 0.30;  ///< half the plate's side: the sonar sees the deck within it [m]
  double imu_yaw_offset_rad = 0.0;   ///< north-referenced yaw minus the IMU's yaw at start [rad]
  double max_yaw_sigma_rad = 0.2;    ///< yaw_valid while its std stays below this [rad]
  double horizon_s = 0.5;            ///< inputs stamped older than now - horizon are rejected [s]
  double future_tolerance_s = 0.02;  ///< inputs stamped later than now + this are rejected [s]
  double clock_jump_tolerance_s = 0.05;  ///< `now` going back by more than this resets [s]
  double imu_timeout_s = 0.5;            ///< attitude_valid only with an IMU sample this recent [s]
  double sonar_timeout_s = 0.5;     ///< altitude_valid only with a sonar reading this recent [s]
  double sonar_min_range_m = 0.02;  ///< used when a sample gives no valid limits [m]
  double sonar_max_range_m = 6.0;   ///< used when a sample gives no valid limits [m]

  /// True when every field (and every nested struct) is valid: within its bounds in fieldList(),
  /// the camera models valid, sonar_max_range_m above sonar_min_range_m; otherwise `why` names
  /// the field ("kf1.sonar_sigma_m must be finite and positive").
  bool isValid(std::string* why = nullptr) const;
};

/// The one list of the estimator's parameters (those of the nested filters under "approach.",
/// "kf1.", "kf2.", and of the cameras under "front_camera." and "bottom_camera."): its ROS
/// wrapper loads through it (~kf1/sonar_sigma_m for "kf1.sonar_sigma_m") and rejects any other key,
/// config/estimator.yaml holds exactly these fields with the struct's defaults (a test checks it).
params::FieldList fieldList(EstimatorParams& params);

// ---- inputs
// --------------------------------------------------------------------------------------

/// Physical limits of the inputs: beyond them a sample is no measurement (counted implausible).
constexpr double kMaxBodyRateRadps = 35.0;       ///< 2000 deg/s, the widest MEMS gyro range
constexpr double kMaxSpecificForceMps2 = 160.0;  ///< 16 g, the widest MEMS accelerometer range
/// A detection may lie this far outside the image (sub-pixel fits at the border) [px].
constexpr double kDetectionMarginPx = 2.0;

/// One IMU sample. Angles are those of B relative to L (Eq. 6); vectors are in B.
struct ImuSample {
  double stamp_s = 0.0;
  double roll_rad = 0.0;
  double pitch_rad = 0.0;
  double yaw_rad = 0.0;  ///< the IMU's own yaw: it drifts; only its increments are used
  bool has_rates = false;
  Eigen::Vector3d body_rates_radps = Eigen::Vector3d::Zero();  ///< (p, q, r) about x_B, y_B, z_B
  bool has_specific_force = false;
  Eigen::Vector3d specific_force_mps2 = Eigen::Vector3d::Zero();  ///< accelerometer in B (at rest:
                                                                  ///< (0, 0, -9.81))
};

struct SonarSample {
  double stamp_s = 0.0;
  double range_m = 0.0;      ///< distance along z_B to the surface below [m]
  double min_range_m = NAN;  ///< the sensor's limits [m]; not finite or not ordered: the params'
  double max_range_m = NAN;
};

struct LedDetectionSample {
  double stamp_s = 0.0;
  bool found = false;
  double u_px = 0.0;  ///< platform centroid, column [px]
  double v_px = 0.0;  ///< platform centroid, row [px]
};

struct HDetectionSample {
  double stamp_s = 0.0;
  bool found = false;
  double u_px = 0.0;       ///< H centre, column [px]
  double v_px = 0.0;       ///< H centre, row [px]
  double angle_rad = 0.0;  ///< gamma: from the image's v axis to the H's axis, toward +u [rad]
};

// ---- output
// --------------------------------------------------------------------------------------

/// The ROS-free mirror of deck_landing/StateEstimate (see msg/StateEstimate.msg), plus the heave.
struct Estimate {
  enum class Stage { kNone = 0, kApproach = 1, kLanding = 2 };

  double stamp_s = 0.0;
  Stage stage = Stage::kNone;
  double x_l_m = 0.0;  ///< H centre relative to the drone, north [m] (L). In the approach stage:
  double y_l_m = 0.0;  ///< from the LEDs and the yaw estimate (position_valid stays false)
  double z_l_m = 0.0;  ///< height above the deck's surface under the drone [m] (down positive)
  double vx_l_mps = 0.0;
  double vy_l_mps = 0.0;
  double vz_l_mps = 0.0;  ///< dz_l/dt [m/s]
  double roll_rad = 0.0;
  double pitch_rad = 0.0;
  double yaw_rad = 0.0;  ///< heading of x_B from north, clockwise [rad]
  /// Covariance of (x_l, y_l, z_l, roll, pitch, yaw) [m^2, m rad, rad^2].
  Eigen::Matrix<double, 6, 6> covariance = Eigen::Matrix<double, 6, 6>::Zero();
  bool position_valid = false;  ///< x_l, y_l from the H (KF2)
  bool altitude_valid = false;
  bool attitude_valid = false;
  bool yaw_valid = false;  ///< the yaw has been fixed by the H and its std is small

  bool approach_valid = false;
  double approach_heading_rad = 0.0;  ///< yaw of x_B relative to the line to the platform [rad]
  double approach_distance_m = 0.0;   ///< l [m]; < 0 when the platform is behind

  double deck_heave_m = 0.0;  ///< the deck surface above its mean level [m, up]
  double deck_heave_rate_mps = 0.0;
  /// The drone's own altitude above the deck's mean level, z_l + deck_heave [m], and its rate.
  double drone_altitude_m = 0.0;
  double drone_climb_rate_mps = 0.0;
};

// ---- counters
// ------------------------------------------------------------------------------------

enum class InputSource { kImu = 0, kSonar, kLed, kH, kCount };
enum class RejectReason {
  kNonFinite = 0,  ///< NaN or inf in a field
  kBadRange,       ///< zero or negative range
  kOutOfRange,     ///< outside the sonar's limits
  kFromFuture,     ///< stamped later than now + future_tolerance_s
  kTooOld,         ///< stamped earlier than now - horizon_s
  kGated,          ///< the innovation gate (chi-square) rejected it
  kGeometry,       ///< the pixel's ray does not reach the deck plane
  kNotReady,       ///< a filter it needs has no estimate yet (no sonar or IMU)
  kImplausible,    ///< finite but physically impossible (see the add* calls)
  kCount
};
const char* inputSourceName(
    InputSource source);  ///< "imu", "sonar", "led_detection", "h_detection"
const char* rejectReasonName(RejectReason reason);  ///< "non_finite", "bad_range", ...

class RejectionCounters {
 public:
  void add(InputSource source, RejectReason reason) {
    ++counts_[static_cast<int>(source)][static_cast<int>(reason)];
  }
  std::uint64_t count(InputSource source, RejectReason reason) const {
    return counts_[static_cast<int>(source)][static_cast<int>(reason)];
  }
  std::uint64_t total(RejectReason reason) const;
  std::uint64_t total(InputSource source) const;
  std::uint64_t total() const;

 private:
  std::array<std::array<std::uint64_t, static_cast<int>(RejectReason::kCount)>,
             static_cast<int>(InputSource::kCount)>
      counts_{};
};

// ---- the estimator
// -------------------------------------------------------------------------------

class Estimator {
 public:
  /// Throws std::invalid_argument naming the bad field when `params` is not valid.
  explicit Estimator(const EstimatorParams& params);

  /// Each add* takes the sample and `now_s`, the caller's current time. Returns true when the
  /// sample was used; false when rejected (counted) or not informative (a frame without the
  /// platform: `found` false).
  bool addImu(const ImuSample& sample, double now_s);
  bool addSonar(const SonarSample& sample, double now_s);
  bool addLedDetection(const LedDetectionSample& sample, double now_s);
  bool addHDetection(const HDetectionSample& sample, double now_s);
  /// Counts an input that the caller rejected before it became a sample (e.g. an IMU message
  /// whose quaternion is not a unit one), so that every rejection shows in one table.
  void countRejection(InputSource source, RejectReason reason) { rejections_.add(source, reason); }

  /// Advances the filters to `now_s` (predicts them; a clock gone backward resets them) and returns
  /// the estimate there. Not a getter: every call moves the filters' time. Never NaN.
  Estimate advanceTo(double now_s);

  /// Camera models from camera_info; false (and unchanged) when not valid.
  bool setFrontCamera(const geometry::FrontCameraModel& camera);
  bool setBottomCamera(const geometry::BottomCameraModel& camera);

  /// Forgets every estimate (not the counters).
  void reset();

  const EstimatorParams& params() const { return params_; }
  const RejectionCounters& rejections() const { return rejections_; }
  /// Resets caused by `now` going backward.
  std::uint64_t clockResets() const { return clock_resets_; }
  /// Resets because a filter produced a non-finite value (should stay 0).
  std::uint64_t numericalResets() const { return numerical_resets_; }

  const ApproachFilter& approachFilter() const { return approach_; }
  const AttitudeAltitudeFilter& kf1() const { return kf1_; }
  const PositionYawFilter& kf2() const { return kf2_; }

 private:
  /// Checks the clock and the stamp; counts and returns false when the sample must be dropped.
  bool admit(InputSource source, double stamp_s, double now_s);
  /// A detection's checks, in order: its fields finite, admit(), found (false, not counted: a
  /// frame without the target), the filters it needs ready. Counts what it rejects.
  bool admitDetection(InputSource source, double stamp_s, bool fields_finite, bool found,
                      bool filters_ready, double now_s);
  /// Takes `now_s` as the latest time; a jump back beyond clock_jump_tolerance_s resets.
  void observeClock(double now_s);
  /// Predicts every filter to `time_s` when it is later than the filters' time.
  void predictTo(double time_s);
  /// The IMU's newest unwrapped yaw (the one at the last predict when there is none) [rad].
  double latestImuYaw() const;
  /// Attitude and its covariance for an image stamped `stamp_s`; `sources` the IMU samples it
  /// comes from (none when it is KF1's estimate).
  void attitudeAt(double stamp_s, double* roll, double* pitch, Eigen::Matrix2d* covariance,
                  ImuHistory::Sources* sources = nullptr) const;
  /// The attitude at an image stamped `stamp_s` (attitudeAt) and KF1's height above the deck
  /// taken back by `lag_s`, with their uncertainties: what the observation models need.
  DroneAtImage droneAtImage(double stamp_s, double lag_s,
                            ImuHistory::Sources* sources = nullptr) const;
  /// The IMU sample's acceleration for the filters: KF1's vertical input, KF2's horizontal one
  /// (drone_accel_) and d(horizontal)/d(roll, pitch) into `accel_jacobian`; returns the upward
  /// acceleration [m/s^2] (0 without a specific force).
  double takeImuAcceleration(const ImuSample& sample, Eigen::Matrix2d* accel_jacobian);
  /// The H detection `s` as KF2's observation (Eqs. 25-27 with the yaw 0, and its covariance from
  /// the pixel, angle, attitude and height noise), measured `lag_s` before the filters' time;
  /// false when its rays miss the deck.
  bool hObservation(const HDetectionSample& s, double lag_s, HObservation* obs) const;
  /// The estimate's roll, pitch and their validity (KF1's attitude), z_l and the heave (KF1's
  /// vertical state), at `now_s`.
  void fillAttitudeAndHeight(double now_s, Estimate* e) const;
  /// The estimate's yaw and position (KF2 or, before the H, the approach stage) and the approach
  /// outputs (heading and l), at `now_s`.
  void fillPositionAndYaw(double now_s, Estimate* e) const;
  bool overDeck(double time_s) const;
  PositionPrior approachPrior() const;
  void checkFinite();

  EstimatorParams params_;
  ApproachFilter approach_;
  AttitudeAltitudeFilter kf1_;
  PositionYawFilter kf2_;
  RejectionCounters rejections_;
  ImuHistory imu_history_;
  bool have_now_ = false;
  double latest_now_s_ = 0.0;
  bool have_time_ = false;
  double filter_time_s_ = 0.0;
  double yaw_at_last_predict_ = 0.0;  ///< the IMU's unwrapped yaw at the last predict
  Eigen::Vector2d drone_accel_ = Eigen::Vector2d::Zero();  ///< horizontal, level frame, from IMU
  bool has_drone_accel_ = false;
  double last_imu_s_ = -1e300;
  double last_sonar_s_ = -1e300;
  std::uint64_t clock_resets_ = 0;
  std::uint64_t numerical_resets_ = 0;
};

}  // namespace estimation
}  // namespace deck_landing
