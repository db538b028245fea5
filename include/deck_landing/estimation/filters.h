// The three filters of the shared estimator (paper Secs. 4.3 and 5.2):
//
//   ApproachFilter         front camera: the platform's ground point in the drone's level frame,
//                          from which the heading (Eq. 14) and the horizontal distance l
//                          (Eqs. 15-19) are derived.
//   AttitudeAltitudeFilter KF1: roll and pitch from the IMU, the height above the deck z_l from the
//                          sonar, with the deck's heave as a state of its own.
//   PositionYawFilter      KF2: the H centre (x_l, y_l) in L, its rate, and the yaw psi, from the H
//                          detection (Eqs. 24-27), predicted with the IMU's yaw increments.
//
// Frames: L is north-east-down at the drone (Sec. 2.2). The "level frame" is L turned by the yaw:
// x along the drone's heading, y to its right, z down; a vector v in the level frame is
// R_z(psi) v in L, R_z(psi) = [cos -sin; sin cos] (psi clockwise seen from above).
// Times are seconds on the caller's clock, passed in.
//
// ROS-free: Eigen and std only.
#pragma once

#include <deque>
#include <string>

#include <Eigen/Core>

#include "deck_landing/estimation/kalman_filter.h"
#include "deck_landing/params/field_list.h"

namespace deck_landing {
namespace estimation {

/// R_z(psi) of the file comment: level frame -> L, horizontal components.
Eigen::Matrix2d yawRotation(double yaw_rad);

/// Discretises dx/dt = A x + w, E[w w^T] = Qc delta(t), over `dt_s` (Van Loan's method): x_k+1 =
/// F x_k with noise covariance Qd. Instantiated for N = 4 and 5.
template <int N>
void discretise(const Eigen::Matrix<double, N, N>& a, const Eigen::Matrix<double, N, N>& qc,
                double dt_s, Eigen::Matrix<double, N, N>* f, Eigen::Matrix<double, N, N>* qd);

// ------------------------------------------------------------------------------------------------
/// Filter on the platform's ground point (forward, right) [m] relative to the drone in the level
/// frame, state (f, s, df/dt, ds/dt): driven by the drone's acceleration from the IMU (the point
/// accelerates opposite to the drone) plus white acceleration; without the IMU's acceleration,
/// constant velocity. The drone's yaw turns the level frame: a yaw change dpsi rotates the point
/// by R_z(-dpsi).
struct ApproachFilterParams {
  /// White acceleration of the ground point beyond the IMU's (the deck's, the IMU's errors), or
  /// all of it without the IMU's acceleration [m/s^2/sqrt(Hz)]
  double acceleration_sigma_mps2 = 0.8;
  double initial_velocity_sigma_mps = 0.5;  ///< std of the velocity at the first sighting [m/s]
  double lost_timeout_s = 1.0;  ///< without an accepted LED detection for this long: not valid [s]
  double gate_nis = 9.21;       ///< innovation gate on the 2-D point (chi-square 2 dof; 99%: 9.21)
  int reinit_after_gated = 10;  ///< this many gated detections in a row re-initialise the filter

  /// True when every field lies within its bounds (fieldList()); otherwise `why` names it.
  bool isValid(std::string* why = nullptr) const;
};

/// The one list of the fields of `params` (their bounds are what isValid() checks), named
/// "<prefix><field>", the estimator's names by default.
params::FieldList fieldList(ApproachFilterParams& params, const std::string& prefix = "approach.");

class ApproachFilter {
 public:
  using State = Eigen::Matrix<double, 4, 1>;
  using Covariance = Eigen::Matrix<double, 4, 4>;

  explicit ApproachFilter(const ApproachFilterParams& params = ApproachFilterParams());

  void reset();
  /// Predicts to `time_s` (ignored when not after the filter's time); `yaw_change_rad` is the
  /// drone's yaw change since the last predict (from the IMU); `drone_accel_level_mps2` the
  /// drone's horizontal acceleration in its level frame held over the step, when `has_accel`.
  void predict(double time_s, double yaw_change_rad,
               const Eigen::Vector2d& drone_accel_level_mps2 = Eigen::Vector2d::Zero(),
               bool has_accel = false);
  /// A ground point `point_level_m` measured `lag_s` before the filter's time, with covariance
  /// `covariance_m2`; the drone has turned by `yaw_change_since_rad` since. Initialises the
  /// filter when it is not valid.
  UpdateResult update(const Eigen::Vector2d& point_level_m, const Eigen::Matrix2d& covariance_m2,
                      double lag_s, double yaw_change_since_rad);

  /// True when initialised and an LED detection was accepted within lost_timeout_s of `time_s`.
  bool valid(double time_s) const;
  double time() const { return time_s_; }
  const State& state() const { return kf_.state(); }
  const Covariance& covariance() const { return kf_.covariance(); }

 private:
  ApproachFilterParams params_;
  LinearKalmanFilter<4> kf_;
  bool initialised_ = false;
  double time_s_ = 0.0;
  double last_accepted_s_ = -1e300;
  int gated_in_a_row_ = 0;
};

// ------------------------------------------------------------------------------------------------
/// KF1 (Sec. 5.2): roll and pitch, and the vertical channel.
///
/// Attitude state (phi, theta): predicted with the gyro's body rates through the Euler-angle
/// kinematics of Eq. 6's order, corrected by the IMU's roll and pitch.
///
/// Vertical state (a, w, e, de/dt, b): a the drone's altitude above the deck's mean surface [m,
/// up], w its rate, e the deck's heave (surface above its mean) [m, up], de/dt its rate, b the bias
/// of the vertical acceleration from the IMU [m/s^2]. The drone's altitude is driven by the IMU's
/// vertical acceleration (minus b); the heave is a damped oscillator driven by white noise (the
/// narrow-band model of ship heave) with a steady-state std heave_sigma_m. The sonar measures
/// a - e over the deck and a + floor_offset_m over the floor, so a change of the sonar reading
/// that the accelerometer does not confirm is taken as heave, not as drone motion. The height
/// above the deck z_l = a - e is what the landing controller tracks; a = z_l + e is the drone's
/// own altitude, which a hover controller can hold without chasing the heave.
struct AttitudeAltitudeParams {
  double attitude_sigma_rad = 0.005;  ///< IMU roll/pitch measurement noise [rad]
  double gyro_sigma_radps = 0.002;    ///< noise of the gyro rates used to predict [rad/s/sqrt(Hz)]
  double attitude_rate_sigma_radps = 1.0;  ///< attitude random walk without gyro [rad/s/sqrt(Hz)]
  double sonar_sigma_m = 0.01;             ///< sonar noise (of the tilt-corrected height) [m]
  /// Sonar innovation gate (chi-square 1 dof; 99.9%: 10.83). A gate drops the largest
  /// innovations of good readings too, which makes the filter overconfident: 99% measurably so.
  double sonar_gate_nis = 10.83;
  /// Gated sonar readings in a row that re-initialise the vertical state: readings the model
  /// cannot explain, that many times over, mean a new surface below (a step onto the deck) [-].
  int sonar_reinit_after_gated = 5;
  /// Noise of the IMU's vertical acceleration [m/s^2/sqrt(Hz)].
  double acceleration_sigma_mps2 = 0.05;
  double acceleration_sigma_no_imu_mps2 = 1.5;  ///< the drone's white vertical acceleration when
                                                ///< the IMU gives no acceleration [m/s^2/sqrt(Hz)]
  double accel_bias_sigma_mps2 = 0.1;           ///< std of the accelerometer bias at start [m/s^2]
  double accel_bias_walk_mps2 = 0.001;          ///< random walk of that bias [m/s^2/sqrt(s)]
  double heave_sigma_m = 0.03;  ///< steady-state std of the deck heave [m] (0: no heave)
  double heave_period_s = 4.0;  ///< natural period of the heave model [s]
  double heave_damping = 0.1;   ///< damping ratio of the heave model [-] (narrow band)
  double floor_offset_m = 0.0;  ///< the floor's depth below the deck's mean surface [m]
  double initial_vertical_speed_sigma_mps = 0.3;  ///< std of w at the first sonar reading [m/s]

  /// True when every field lies within its bounds (fieldList()); otherwise `why` names it.
  bool isValid(std::string* why = nullptr) const;
};

/// The one list of the fields of `params` (their bounds are what isValid() checks), named
/// "<prefix><field>", the estimator's names by default.
params::FieldList fieldList(AttitudeAltitudeParams& params, const std::string& prefix = "kf1.");

class AttitudeAltitudeFilter {
 public:
  using Vertical = Eigen::Matrix<double, 5, 1>;
  using VerticalCovariance = Eigen::Matrix<double, 5, 5>;
  enum VerticalIndex { kAltitude = 0, kClimbRate = 1, kHeave = 2, kHeaveRate = 3, kAccelBias = 4 };

  explicit AttitudeAltitudeFilter(const AttitudeAltitudeParams& params = AttitudeAltitudeParams());

  void reset();
  /// Predicts to `time_s` with the last rates and acceleration given by setImuInputs.
  void predict(double time_s);
  /// Body rates (p, q, r) in B [rad/s] and the upward acceleration of the drone in L [m/s^2]
  /// (specific force rotated to L plus gravity); `has_*` false when the IMU does not give them.
  void setImuInputs(const Eigen::Vector3d& body_rates_radps, bool has_rates, double up_accel_mps2,
                    bool has_accel);
  /// IMU roll and pitch [rad]. Initialises the attitude at the first call.
  void updateAttitude(double roll_rad, double pitch_rad);
  /// Sonar range along z_B [m], corrected for the tilt with the attitude estimate; `over_deck`
  /// chooses the measurement model (a - e or a + floor_offset_m). Initialises the vertical state
  /// at the first reading. `lag_s`: how long before the filter's time it was measured.
  UpdateResult updateSonar(double range_m, bool over_deck, double lag_s);

  bool attitudeInitialised() const { return attitude_initialised_; }
  bool verticalInitialised() const { return vertical_initialised_; }
  double time() const { return time_s_; }
  double roll() const { return attitude_.state()(0); }
  double pitch() const { return attitude_.state()(1); }
  const Eigen::Matrix2d& attitudeCovariance() const { return attitude_.covariance(); }
  const Vertical& vertical() const { return vertical_.state(); }
  const VerticalCovariance& verticalCovariance() const { return vertical_.covariance(); }
  /// z_l = a - e [m] and its variance [m^2].
  double heightAboveDeck() const;
  double heightAboveDeckVariance() const;
  /// dz_l/dt = w - de/dt [m/s].
  double heightAboveDeckRate() const;

 private:
  void wrapRoll();
  void predictVertical(double dt_s);

  AttitudeAltitudeParams params_;
  LinearKalmanFilter<2> attitude_;
  LinearKalmanFilter<5> vertical_;
  bool attitude_initialised_ = false;
  bool vertical_initialised_ = false;
  bool time_set_ = false;
  double time_s_ = 0.0;
  Eigen::Vector3d rates_ = Eigen::Vector3d::Zero();
  bool has_rates_ = false;
  double up_accel_ = 0.0;
  bool has_accel_ = false;
  int sonar_gated_in_a_row_ = 0;
};

// ------------------------------------------------------------------------------------------------
/// KF2 (Sec. 5.2): state (x_l, y_l, vx_l, vy_l, psi): the H centre relative to the drone in L [m],
/// its rate [m/s], and the yaw [rad]. The position is driven by the drone's horizontal
/// acceleration in L from the IMU (specific force rotated by the attitude, plus gravity: exact
/// kinematics, no drag model), the H's own horizontal motion being white acceleration noise;
/// without the IMU's acceleration, a constant-velocity model. The yaw is carried by the IMU's yaw
/// increments (drift-free over seconds, drifting over minutes: a random walk).
struct PositionYawParams {
  /// White relative acceleration beyond the IMU's: the deck's, the accelerometer's noise
  /// [m/s^2/sqrt(Hz)]. The roll/pitch noise's share is added from beginImuSample's covariance.
  double acceleration_sigma_mps2 = 0.3;
  double acceleration_sigma_no_imu_mps2 = 0.5;  ///< the same without the IMU's acceleration
  double yaw_walk_rad2_per_s = 1.5e-4;      ///< yaw random walk: IMU drift, 12 deg/min [rad^2/s]
  double initial_velocity_sigma_mps = 0.5;  ///< velocity std at the first H without a prior [m/s]
  double initial_yaw_sigma_rad = 0.5;       ///< yaw std of the IMU's prior before the first H [rad]
  double lost_timeout_s = 3.0;  ///< without an accepted H for this long: position lost [s]
  /// Innovation gate (chi-square 3 dof; 99.9%: 16.27). A 95% gate would drop 1 in 20 good
  /// detections, the largest innovations, and leave KF2 about 6% overconfident (NEES study).
  double gate_nis = 16.27;
  int reinit_after_gated = 10;  ///< gated H detections in a row that re-initialise

  /// True when every field lies within its bounds (fieldList()); otherwise `why` names it.
  bool isValid(std::string* why = nullptr) const;
};

/// The one list of the fields of `params` (their bounds are what isValid() checks), named
/// "<prefix><field>", the estimator's names by default.
params::FieldList fieldList(PositionYawParams& params, const std::string& prefix = "kf2.");

/// One H detection turned into the level frame (Eqs. 25-27 with yaw 0).
struct HObservation {
  Eigen::Vector2d point_level_m = Eigen::Vector2d::Zero();  ///< H centre in the level frame [m]
  double axis_angle_level_rad = 0.0;  ///< angle of the H's axis in the level frame, from x toward
                                      ///< y; defined modulo pi [rad]
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Identity();  ///< of (point, axis angle)
  double pad_set_angle_rad = 0.0;     ///< delta of Eq. 24: the H's axis from north [rad]
  double lag_s = 0.0;                 ///< measured this long before the filter's time [s]
  double yaw_change_since_rad = 0.0;  ///< the drone's yaw change since then (IMU) [rad]
  /// The IMU samples (stamps, interpolation weights) whose roll and pitch located the H, and
  /// d(point, axis angle)/d(roll, pitch): their error is part of `covariance` and is shared with
  /// the acceleration KF2 integrated (see PositionYawFilter::beginImuSample). Empty: the attitude
  /// came from elsewhere.
  int attitude_sample_count = 0;
  double attitude_stamps_s[2] = {0.0, 0.0};
  double attitude_weights[2] = {0.0, 0.0};
  Eigen::Matrix<double, 3, 2> attitude_jacobian = Eigen::Matrix<double, 3, 2>::Zero();
};

/// Position prior for the first H fix (from the approach stage), in L.
struct PositionPrior {
  Eigen::Vector2d position_m = Eigen::Vector2d::Zero();
  Eigen::Vector2d velocity_mps = Eigen::Vector2d::Zero();
  Eigen::Matrix4d covariance = Eigen::Matrix4d::Identity();  ///< of (x, y, vx, vy)
  /// Of (x, y, vx, vy) with the filter's yaw: a prior turned into L by that yaw moves with it, so
  /// that the H's yaw correction turns the prior instead of overruling it.
  Eigen::Vector4d yaw_covariance = Eigen::Vector4d::Zero();
};

class PositionYawFilter {
 public:
  using State = Eigen::Matrix<double, 5, 1>;
  using Covariance = Eigen::Matrix<double, 5, 5>;
  enum Index { kX = 0, kY = 1, kVx = 2, kVy = 3, kYaw = 4 };

  /// The outcome of an H update.
  struct HUpdate {
    bool accepted = false;
    bool initialised = false;  ///< the update (re-)initialised the position
    double nis = 0.0;
    double measured_yaw_rad = 0.0;  ///< the yaw chosen among psi and psi + pi (Eq. 24)
  };

  explicit PositionYawFilter(const PositionYawParams& params = PositionYawParams());

  /// Forgets everything (the yaw prior too).
  void reset();
  /// The yaw before any H (e.g. the IMU's, which drifts), with std initial_yaw_sigma_rad. Ignored
  /// once set, until reset.
  void setYawPrior(double yaw_rad);
  bool hasYawPrior() const { return has_yaw_prior_; }
  /// A new IMU sample, stamped `stamp_s`, drives the predicts that follow. Its roll/pitch error
  /// (covariance `attitude_covariance`) turned its specific force into the level frame, so it is
  /// an error of the acceleration held until the next sample (through `accel_jacobian`, d(level
  /// acceleration)/d(roll, pitch)); and an H seen at its time is located with the same roll and
  /// pitch. The IMU's attitude noise being white from sample to sample, the filter keeps, for each
  /// recent sample, the cross-covariance of its own error with that sample's attitude error, and
  /// the H update allows for it (a Kalman filter with correlated process and measurement noise).
  /// Without this the attitude noise counts as independent twice and KF2 is overconfident.
  void beginImuSample(double stamp_s, const Eigen::Matrix2d& accel_jacobian,
                      const Eigen::Matrix2d& attitude_covariance);
  /// Drops the samples stamped before `stamp_s` (no H older than that will be fused).
  void forgetImuSamplesBefore(double stamp_s);
  /// `drone_accel_level_mps2`: the drone's horizontal acceleration in its level frame (forward,
  /// right), held over the step; it is turned into L with the filter's own yaw, whose uncertainty
  /// therefore enters the velocity's (the EKF Jacobian). `has_accel` false when unknown; when
  /// known, its attitude error is that of the last beginImuSample.
  void predict(double time_s, double yaw_change_rad,
               const Eigen::Vector2d& drone_accel_level_mps2 = Eigen::Vector2d::Zero(),
               bool has_accel = false);
  /// Fuses an H detection. The yaw of Eq. 24, psi = delta - (axis angle) modulo pi, is taken on the
  /// branch nearest the predicted yaw, so it never flips by 180 degrees. When the position is not
  /// valid, (re-)initialises it, from `prior` if given (then gated) or from the measurement alone.
  HUpdate update(const HObservation& observation, const PositionPrior* prior = nullptr);

  /// True when an H was accepted within lost_timeout_s of `time_s`.
  bool positionValid(double time_s) const;
  /// True once an H has fixed the yaw (since the last reset).
  bool yawFixed() const { return yaw_fixed_; }
  double time() const { return time_s_; }
  const State& state() const { return kf_.state(); }
  const Covariance& covariance() const { return kf_.covariance(); }

 private:
  struct ImuAttitude {
    double stamp_s;
    Eigen::Matrix2d accel_jacobian;
    Eigen::Matrix2d covariance;
    Eigen::Matrix<double, 5, 2> cross;  ///< E[(state error) (this sample's roll/pitch error)^T]
  };
  /// The cross-covariance of the state's error with the measurement noise of `observation`
  /// (through its attitude), 5x3, and of that noise with each sample's attitude error.
  Eigen::Matrix<double, 5, 3> attitudeCross(const HObservation& observation,
                                            const Eigen::Matrix<double, 3, 2>& attitude_jacobian);
  /// After a position (re-)initialisation: the new position knows nothing of past attitude errors.
  void forgetPositionCorrelation();
  /// An H observation as a measurement of the state: z = (x_l, y_l, psi now) with covariance r,
  /// z = h x (the lag carried back by the velocity), and the yaw chosen of Eq. 24's two branches.
  struct HMeasurement {
    Eigen::Vector3d z = Eigen::Vector3d::Zero();
    Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
    Eigen::Matrix<double, 3, 5> h = Eigen::Matrix<double, 3, 5>::Zero();
    /// d(z)/d(roll, pitch) of the observation's IMU samples.
    Eigen::Matrix<double, 3, 2> attitude_jacobian = Eigen::Matrix<double, 3, 2>::Zero();
    double measured_yaw_rad = 0.0;
  };
  /// Eqs. 24-25: `obs` in L, with the yaw branch nearest the prediction for the image's time.
  HMeasurement measurementOf(const HObservation& obs) const;
  /// The correlated-noise update with `m`, gated at `gate`; on acceptance the cross-covariances
  /// with the IMU samples' attitude errors follow the state's.
  UpdateResult fuse(const HObservation& obs, const HMeasurement& m, double gate);
  /// Books an accepted update into `out` and the filter's bookkeeping.
  void accept(const UpdateResult& result, bool initialised, double lag_s, HUpdate* out);
  /// A fix from the measurement alone (ungated): the position forgets, the yaw keeps its estimate.
  void initialiseFromMeasurement(const HObservation& obs, const HMeasurement& m, HUpdate* out);
  /// The position and velocity (and their covariance with the yaw) from `prior`.
  void startFromPrior(const PositionPrior& prior);

  PositionYawParams params_;
  LinearKalmanFilter<5> kf_;
  std::deque<ImuAttitude> imu_attitudes_;
  bool has_yaw_prior_ = false;
  bool yaw_fixed_ = false;
  bool position_initialised_ = false;
  bool time_set_ = false;
  double time_s_ = 0.0;
  double last_accepted_s_ = -1e300;
  int gated_in_a_row_ = 0;
};

}  // namespace estimation
}  // namespace deck_landing
