#include "deck_landing/estimation/filters.h"

#include <cmath>
#include <utility>
#include <vector>

#include <unsupported/Eigen/MatrixFunctions>

#include "deck_landing/geometry/frames.h"

namespace deck_landing {
namespace estimation {

namespace {

using params::Bounds;

// The position prior of a fix without any: wide enough that the measurement alone decides.
constexpr double kUninformedPositionVariance = 1e4;  // [m^2]

}  // namespace

Eigen::Matrix2d yawRotation(double yaw_rad) {
  const double c = std::cos(yaw_rad), s = std::sin(yaw_rad);
  Eigen::Matrix2d r;
  r << c, -s, s, c;
  return r;
}

template <int N>
void discretise(const Eigen::Matrix<double, N, N>& a, const Eigen::Matrix<double, N, N>& qc,
                double dt_s, Eigen::Matrix<double, N, N>* f, Eigen::Matrix<double, N, N>* qd) {
  // Van Loan (1978): exp([-A Qc; 0 A^T] dt) = [. F^-1 Qd; 0 F^T].
  Eigen::Matrix<double, 2 * N, 2 * N> m = Eigen::Matrix<double, 2 * N, 2 * N>::Zero();
  m.template topLeftCorner<N, N>() = -a * dt_s;
  m.template topRightCorner<N, N>() = qc * dt_s;
  m.template bottomRightCorner<N, N>() = a.transpose() * dt_s;
  const Eigen::Matrix<double, 2 * N, 2 * N> e = m.exp();
  *f = e.template bottomRightCorner<N, N>().transpose();
  *qd = (*f) * e.template topRightCorner<N, N>();
  *qd = 0.5 * (*qd + qd->transpose());
}

template void discretise<4>(const Eigen::Matrix4d&, const Eigen::Matrix4d&, double,
                            Eigen::Matrix4d*, Eigen::Matrix4d*);
template void discretise<5>(const Eigen::Matrix<double, 5, 5>&, const Eigen::Matrix<double, 5, 5>&,
                            double, Eigen::Matrix<double, 5, 5>*, Eigen::Matrix<double, 5, 5>*);

// ------------------------------------------------------------------------------------------------
params::FieldList fieldList(ApproachFilterParams& p, const std::string& prefix) {
  const Bounds positive = Bounds::positive();
  return {
      params::real(prefix + "acceleration_sigma_mps2", p.acceleration_sigma_mps2, "m/s^2/sqrt(Hz)",
                   positive, "white acceleration of the ground point beyond the IMU's"),
      params::real(prefix + "initial_velocity_sigma_mps", p.initial_velocity_sigma_mps, "m/s",
                   positive, "velocity std at the first sighting"),
      params::real(prefix + "lost_timeout_s", p.lost_timeout_s, "s", positive,
                   "no accepted LED detection for this long: not valid"),
      params::real(prefix + "gate_nis", p.gate_nis, "-", positive,
                   "innovation gate, chi-square 2 dof"),
      params::integer(prefix + "reinit_after_gated", p.reinit_after_gated, "-", Bounds::atLeast(1),
                      "gated detections in a row that restart the filter"),
  };
}

bool ApproachFilterParams::isValid(std::string* why) const {
  ApproachFilterParams copy = *this;
  return params::checkFields(fieldList(copy), why);
}

ApproachFilter::ApproachFilter(const ApproachFilterParams& params) : params_(params) {
  reset();
}

void ApproachFilter::reset() {
  kf_.reset(State::Zero(), Covariance::Identity());
  initialised_ = false;
  time_s_ = 0.0;
  last_accepted_s_ = -1e300;
  gated_in_a_row_ = 0;
}

void ApproachFilter::predict(double time_s, double yaw_change_rad,
                             const Eigen::Vector2d& drone_accel_level_mps2, bool has_accel) {
  if (!initialised_) {
    time_s_ = time_s;
    return;
  }
  const double dt = std::max(0.0, time_s - time_s_);
  Eigen::Matrix4d a = Eigen::Matrix4d::Zero();
  a.topRightCorner<2, 2>().setIdentity();
  Eigen::Matrix4d qc = Eigen::Matrix4d::Zero();
  qc.bottomRightCorner<2, 2>() = Eigen::Matrix2d::Identity() * params_.acceleration_sigma_mps2 *
                                 params_.acceleration_sigma_mps2;
  Eigen::Matrix4d f, q;
  discretise<4>(a, qc, dt, &f, &q);
  State u = State::Zero();
  if (has_accel) {
    // The point relative to the drone accelerates opposite to it (exact for a held acceleration).
    u.head<2>() = -0.5 * drone_accel_level_mps2 * dt * dt;
    u.tail<2>() = -drone_accel_level_mps2 * dt;
  }
  // The drone's turn by dpsi turns the level frame: points and velocities rotate by -dpsi.
  Eigen::Matrix4d turn = Eigen::Matrix4d::Zero();
  turn.topLeftCorner<2, 2>() = yawRotation(-yaw_change_rad);
  turn.bottomRightCorner<2, 2>() = yawRotation(-yaw_change_rad);
  kf_.predict(turn * f, turn * q * turn.transpose(), turn * u);
  time_s_ = std::max(time_s_, time_s);
}

UpdateResult ApproachFilter::update(const Eigen::Vector2d& point_level_m,
                                    const Eigen::Matrix2d& covariance_m2, double lag_s,
                                    double yaw_change_since_rad) {
  // The point as it would be seen now in the turned level frame, before the translation of the
  // lag, which the measurement matrix carries: z = p(t) - v lag.
  const Eigen::Matrix2d turn = yawRotation(-yaw_change_since_rad);
  const Eigen::Vector2d z = turn * point_level_m;
  const Eigen::Matrix2d r = turn * covariance_m2 * turn.transpose();
  UpdateResult result;
  const auto initialise = [&] {
    Covariance p = Covariance::Zero();
    p.topLeftCorner<2, 2>() = r;
    p.bottomRightCorner<2, 2>() = Eigen::Matrix2d::Identity() * params_.initial_velocity_sigma_mps *
                                  params_.initial_velocity_sigma_mps;
    State x = State::Zero();
    x.head<2>() = z;
    kf_.reset(x, p);
    initialised_ = true;
    gated_in_a_row_ = 0;
    last_accepted_s_ = time_s_ - lag_s;
    result.accepted = true;
    result.nis = 0.0;
  };
  if (!valid(time_s_)) {
    initialise();
    return result;
  }
  Eigen::Matrix<double, 2, 4> h = Eigen::Matrix<double, 2, 4>::Zero();
  h.leftCols<2>().setIdentity();
  h.rightCols<2>() = -lag_s * Eigen::Matrix2d::Identity();
  result = kf_.update<2>(z, h, r, params_.gate_nis);
  if (result.accepted) {
    gated_in_a_row_ = 0;
    last_accepted_s_ = std::max(last_accepted_s_, time_s_ - lag_s);
  } else if (++gated_in_a_row_ >= params_.reinit_after_gated) {
    // The filter has lost the platform (or locked on something else): start again from here.
    initialise();
  }
  return result;
}

bool ApproachFilter::valid(double time_s) const {
  return initialised_ && time_s - last_accepted_s_ <= params_.lost_timeout_s;
}

// ------------------------------------------------------------------------------------------------
params::FieldList fieldList(AttitudeAltitudeParams& p, const std::string& prefix) {
  const Bounds positive = Bounds::positive();
  const Bounds non_negative = Bounds::nonNegative();
  return {
      params::real(prefix + "attitude_sigma_rad", p.attitude_sigma_rad, "rad", positive,
                   "IMU roll/pitch noise"),
      params::real(prefix + "gyro_sigma_radps", p.gyro_sigma_radps, "rad/s/sqrt(Hz)", positive,
                   "gyro noise, drives the attitude prediction"),
      params::real(prefix + "attitude_rate_sigma_radps", p.attitude_rate_sigma_radps,
                   "rad/s/sqrt(Hz)", positive, "attitude random walk without gyro rates"),
      params::real(prefix + "sonar_sigma_m", p.sonar_sigma_m, "m", positive, "sonar noise"),
      params::real(prefix + "sonar_gate_nis", p.sonar_gate_nis, "-", positive,
                   "sonar innovation gate, chi-square 1 dof"),
      params::integer(prefix + "sonar_reinit_after_gated", p.sonar_reinit_after_gated, "-",
                      Bounds::atLeast(1), "gated readings in a row that mean a new surface"),
      params::real(prefix + "acceleration_sigma_mps2", p.acceleration_sigma_mps2, "m/s^2/sqrt(Hz)",
                   positive, "noise of the IMU's vertical acceleration"),
      params::real(prefix + "acceleration_sigma_no_imu_mps2", p.acceleration_sigma_no_imu_mps2,
                   "m/s^2/sqrt(Hz)", positive,
                   "the drone's vertical acceleration without an accelerometer"),
      params::real(prefix + "accel_bias_sigma_mps2", p.accel_bias_sigma_mps2, "m/s^2", non_negative,
                   "accelerometer bias std at start"),
      params::real(prefix + "accel_bias_walk_mps2", p.accel_bias_walk_mps2, "m/s^2/sqrt(s)",
                   non_negative, "random walk of that bias"),
      params::real(prefix + "heave_sigma_m", p.heave_sigma_m, "m", non_negative,
                   "steady-state std of the deck heave (0: no heave)"),
      params::real(prefix + "heave_period_s", p.heave_period_s, "s", positive,
                   "natural period of the heave model"),
      params::real(prefix + "heave_damping", p.heave_damping, "-", positive,
                   "damping ratio of the heave model"),
      params::real(prefix + "floor_offset_m", p.floor_offset_m, "m", Bounds::finite(),
                   "the floor's depth below the deck's mean surface"),
      params::real(prefix + "initial_vertical_speed_sigma_mps", p.initial_vertical_speed_sigma_mps,
                   "m/s", positive, "climb rate std at the first sonar reading"),
  };
}

bool AttitudeAltitudeParams::isValid(std::string* why) const {
  AttitudeAltitudeParams copy = *this;
  return params::checkFields(fieldList(copy), why);
}

AttitudeAltitudeFilter::AttitudeAltitudeFilter(const AttitudeAltitudeParams& params)
    : params_(params) {
  reset();
}

void AttitudeAltitudeFilter::reset() {
  attitude_.reset(Eigen::Vector2d::Zero(), Eigen::Matrix2d::Identity());
  vertical_.reset(Vertical::Zero(), VerticalCovariance::Identity());
  attitude_initialised_ = vertical_initialised_ = time_set_ = false;
  time_s_ = 0.0;
  rates_.setZero();
  has_rates_ = has_accel_ = false;
  up_accel_ = 0.0;
  sonar_gated_in_a_row_ = 0;
}

void AttitudeAltitudeFilter::setImuInputs(const Eigen::Vector3d& body_rates_radps, bool has_rates,
                                          double up_accel_mps2, bool has_accel) {
  rates_ = has_rates ? body_rates_radps : Eigen::Vector3d::Zero();
  has_rates_ = has_rates;
  up_accel_ = has_accel ? up_accel_mps2 : 0.0;
  has_accel_ = has_accel;
}

void AttitudeAltitudeFilter::predict(double time_s) {
  if (!time_set_) {
    time_s_ = time_s;
    time_set_ = true;
    return;
  }
  const double dt = time_s - time_s_;
  if (!(dt > 0.0))
    return;
  time_s_ = time_s;
  if (attitude_initialised_) {
    // Euler-angle kinematics of the yaw-pitch-roll order of Eq. 6.
    const double phi = attitude_.state()(0), theta = attitude_.state()(1);
    Eigen::Vector2d rate = Eigen::Vector2d::Zero();
    double sigma = params_.attitude_rate_sigma_radps;
    if (has_rates_ && std::fabs(std::cos(theta)) > 1e-3) {
      const double p = rates_.x(), q = rates_.y(), r = rates_.z();
      rate << p + std::tan(theta) * (q * std::sin(phi) + r * std::cos(phi)),
          q * std::cos(phi) - r * std::sin(phi);
      sigma = params_.gyro_sigma_radps;
    }
    attitude_.predict(Eigen::Matrix2d::Identity(), Eigen::Matrix2d::Identity() * sigma * sigma * dt,
                      rate * dt);
    wrapRoll();
  }
  if (vertical_initialised_)
    predictVertical(dt);
}

void AttitudeAltitudeFilter::predictVertical(double dt) {
  const double omega = 2.0 * M_PI / params_.heave_period_s;
  const double zeta = params_.heave_damping;
  VerticalCovariance a = VerticalCovariance::Zero();
  a(kAltitude, kClimbRate) = 1.0;
  if (has_accel_)
    a(kClimbRate, kAccelBias) = -1.0;  // the bias only matters when integrated
  a(kHeave, kHeaveRate) = 1.0;
  a(kHeaveRate, kHeave) = -omega * omega;
  a(kHeaveRate, kHeaveRate) = -2.0 * zeta * omega;
  VerticalCovariance qc = VerticalCovariance::Zero();
  const double accel_sigma =
      has_accel_ ? params_.acceleration_sigma_mps2 : params_.acceleration_sigma_no_imu_mps2;
  qc(kClimbRate, kClimbRate) = accel_sigma * accel_sigma;
  // A damped oscillator driven by white noise of density q has variance q / (4 zeta omega^3).
  qc(kHeaveRate, kHeaveRate) =
      4.0 * zeta * omega * omega * omega * params_.heave_sigma_m * params_.heave_sigma_m;
  qc(kAccelBias, kAccelBias) =
      has_accel_ ? params_.accel_bias_walk_mps2 * params_.accel_bias_walk_mps2 : 0.0;
  VerticalCovariance f, q;
  discretise<5>(a, qc, dt, &f, &q);
  Vertical u = Vertical::Zero();
  u(kAltitude) = 0.5 * up_accel_ * dt * dt;  // exact for an acceleration held over dt
  u(kClimbRate) = up_accel_ * dt;
  vertical_.predict(f, q, u);
}

void AttitudeAltitudeFilter::updateAttitude(double roll_rad, double pitch_rad) {
  const Eigen::Vector2d z(roll_rad, pitch_rad);
  const Eigen::Matrix2d r =
      Eigen::Matrix2d::Identity() * params_.attitude_sigma_rad * params_.attitude_sigma_rad;
  if (!attitude_initialised_) {
    attitude_.reset(z, r);
    attitude_initialised_ = true;
    return;
  }
  Eigen::Vector2d innovation = z - attitude_.state();
  innovation(0) = geometry::wrapAngle(innovation(0));
  attitude_.updateWithInnovation<2>(innovation, Eigen::Matrix2d::Identity(), r, INFINITY);
  wrapRoll();
}

void AttitudeAltitudeFilter::wrapRoll() {
  // Roll is an angle: kept in [-pi, pi] so that it never wanders off by whole turns.
  attitude_.mutableState()(0) = geometry::wrapAngle(attitude_.state()(0));
}

UpdateResult AttitudeAltitudeFilter::updateSonar(double range_m, bool over_deck, double lag_s) {
  // The sonar looks along z_B: the height is its range times the cosine of the tilt.
  const double height = range_m * std::cos(roll()) * std::cos(pitch());
  const double z = over_deck ? height : height - params_.floor_offset_m;
  const double r_var = params_.sonar_sigma_m * params_.sonar_sigma_m;
  UpdateResult result;
  const auto initialise = [&] {
    const double omega = 2.0 * M_PI / params_.heave_period_s;
    const double heave_var = over_deck ? params_.heave_sigma_m * params_.heave_sigma_m : 0.0;
    Vertical x = Vertical::Zero();
    x(kAltitude) = z;  // with the heave at its mean, a = z
    VerticalCovariance p = VerticalCovariance::Zero();
    p(kAltitude, kAltitude) = r_var + heave_var;
    p(kAltitude, kHeave) = p(kHeave, kAltitude) = heave_var;  // a = z + e
    p(kClimbRate, kClimbRate) =
        params_.initial_vertical_speed_sigma_mps * params_.initial_vertical_speed_sigma_mps;
    p(kHeave, kHeave) = params_.heave_sigma_m * params_.heave_sigma_m;
    p(kHeaveRate, kHeaveRate) = p(kHeave, kHeave) * omega * omega;
    p(kAccelBias, kAccelBias) = params_.accel_bias_sigma_mps2 * params_.accel_bias_sigma_mps2;
    if (vertical_initialised_) {
      // A re-initialisation keeps what the sonar does not tell: the bias estimate.
      x(kAccelBias) = vertical_.state()(kAccelBias);
      p(kAccelBias, kAccelBias) = vertical_.covariance()(kAccelBias, kAccelBias);
    }
    vertical_.reset(x, p);
    vertical_initialised_ = true;
    sonar_gated_in_a_row_ = 0;
    result.accepted = true;
    result.nis = 0.0;
  };
  if (!vertical_initialised_) {
    initialise();
    return result;
  }
  // Lag: a(t - lag) = a - w lag, e(t - lag) = e - de/dt lag.
  Eigen::Matrix<double, 1, 5> h = Eigen::Matrix<double, 1, 5>::Zero();
  h(kAltitude) = 1.0;
  h(kClimbRate) = -lag_s;
  if (over_deck) {
    h(kHeave) = -1.0;
    h(kHeaveRate) = lag_s;
  }
  result = vertical_.update<1>(Eigen::Matrix<double, 1, 1>(z), h,
                               Eigen::Matrix<double, 1, 1>(r_var), params_.sonar_gate_nis);
  if (result.accepted) {
    sonar_gated_in_a_row_ = 0;
  } else if (++sonar_gated_in_a_row_ >= params_.sonar_reinit_after_gated) {
    // Consistent readings the model cannot explain: a new surface (a step onto the deck, say).
    initialise();
  }
  return result;
}

double AttitudeAltitudeFilter::heightAboveDeck() const {
  return vertical_.state()(kAltitude) - vertical_.state()(kHeave);
}

double AttitudeAltitudeFilter::heightAboveDeckVariance() const {
  const VerticalCovariance& p = vertical_.covariance();
  return p(kAltitude, kAltitude) + p(kHeave, kHeave) - 2.0 * p(kAltitude, kHeave);
}

double AttitudeAltitudeFilter::heightAboveDeckRate() const {
  return vertical_.state()(kClimbRate) - vertical_.state()(kHeaveRate);
}

// ------------------------------------------------------------------------------------------------
params::FieldList fieldList(PositionYawParams& p, const std::string& prefix) {
  const Bounds positive = Bounds::positive();
  return {
      params::real(prefix + "acceleration_sigma_mps2", p.acceleration_sigma_mps2, "m/s^2/sqrt(Hz)",
                   positive, "relative acceleration beyond the IMU's"),
      params::real(prefix + "acceleration_sigma_no_imu_mps2", p.acceleration_sigma_no_imu_mps2,
                   "m/s^2/sqrt(Hz)", positive, "the same without the IMU's acceleration"),
      params::real(prefix + "yaw_walk_rad2_per_s", p.yaw_walk_rad2_per_s, "rad^2/s", positive,
                   "yaw random walk: the IMU's drift"),
      params::real(prefix + "initial_velocity_sigma_mps", p.initial_velocity_sigma_mps, "m/s",
                   positive, "velocity std at a fix without a prior"),
      params::real(prefix + "initial_yaw_sigma_rad", p.initial_yaw_sigma_rad, "rad", positive,
                   "std of the IMU's yaw prior before the first H"),
      params::real(prefix + "lost_timeout_s", p.lost_timeout_s, "s", positive,
                   "without an accepted H for this long: position lost"),
      params::real(prefix + "gate_nis", p.gate_nis, "-", positive,
                   "innovation gate, chi-square 3 dof"),
      params::integer(prefix + "reinit_after_gated", p.reinit_after_gated, "-", Bounds::atLeast(1),
                      "gated H in a row that re-initialise the position"),
  };
}

bool PositionYawParams::isValid(std::string* why) const {
  PositionYawParams copy = *this;
  return params::checkFields(fieldList(copy), why);
}

PositionYawFilter::PositionYawFilter(const PositionYawParams& params) : params_(params) {
  reset();
}

void PositionYawFilter::reset() {
  Covariance p = Covariance::Zero();
  p.diagonal() << kUninformedPositionVariance, kUninformedPositionVariance, 1.0, 1.0,
      params_.initial_yaw_sigma_rad * params_.initial_yaw_sigma_rad;
  kf_.reset(State::Zero(), p);
  imu_attitudes_.clear();
  has_yaw_prior_ = yaw_fixed_ = position_initialised_ = time_set_ = false;
  time_s_ = 0.0;
  last_accepted_s_ = -1e300;
  gated_in_a_row_ = 0;
}

void PositionYawFilter::setYawPrior(double yaw_rad) {
  if (has_yaw_prior_ || yaw_fixed_)
    return;
  kf_.mutableState()(kYaw) = geometry::wrapAngle(yaw_rad);
  has_yaw_prior_ = true;
}

void PositionYawFilter::beginImuSample(double stamp_s, const Eigen::Matrix2d& accel_jacobian,
                                       const Eigen::Matrix2d& attitude_covariance) {
  imu_attitudes_.push_back(
      {stamp_s, accel_jacobian, attitude_covariance, Eigen::Matrix<double, 5, 2>::Zero()});
}

void PositionYawFilter::forgetImuSamplesBefore(double stamp_s) {
  while (imu_attitudes_.size() > 1 && imu_attitudes_.front().stamp_s < stamp_s)
    imu_attitudes_.pop_front();
}

void PositionYawFilter::forgetPositionCorrelation() {
  for (ImuAttitude& sample : imu_attitudes_)
    sample.cross.topRows<4>().setZero();
}

void PositionYawFilter::predict(double time_s, double yaw_change_rad,
                                const Eigen::Vector2d& drone_accel_level_mps2, bool has_accel) {
  if (!time_set_) {
    time_s_ = time_s;
    time_set_ = true;
  }
  const double dt = std::max(0.0, time_s - time_s_);
  Covariance a = Covariance::Zero();
  a(kX, kVx) = a(kY, kVy) = 1.0;
  Covariance qc = Covariance::Zero();
  if (position_initialised_) {
    const double sigma =
        has_accel ? params_.acceleration_sigma_mps2 : params_.acceleration_sigma_no_imu_mps2;
    qc(kVx, kVx) = qc(kVy, kVy) = sigma * sigma;
  }
  qc(kYaw, kYaw) = params_.yaw_walk_rad2_per_s;
  Covariance f, q;
  discretise<5>(a, qc, dt, &f, &q);
  if (!position_initialised_)
    f.topLeftCorner<4, 4>().setIdentity();  // nothing to carry yet
  State u = State::Zero();
  u(kYaw) = yaw_change_rad;
  Eigen::Matrix<double, 5, 2> attitude_input = Eigen::Matrix<double, 5, 2>::Zero();
  if (has_accel && position_initialised_) {
    // The H relative to the drone accelerates opposite to the drone: -R_z(psi) a_level, with psi
    // at the middle of the step. Its derivative in psi couples the yaw into the position.
    const double yaw = kf_.state()(kYaw) + 0.5 * yaw_change_rad;
    const Eigen::Vector2d accel = yawRotation(yaw) * drone_accel_level_mps2;
    Eigen::Matrix2d d_rot;
    d_rot << -std::sin(yaw), -std::cos(yaw), std::cos(yaw), -std::sin(yaw);
    const Eigen::Vector2d d_accel = d_rot * drone_accel_level_mps2;
    u.head<2>() = -0.5 * accel * dt * dt;
    u.segment<2>(kVx) = -accel * dt;
    // u is linear in the state's yaw around the current estimate: fold that slope into F.
    f.block<2, 1>(kX, kYaw) += -0.5 * d_accel * dt * dt;
    f.block<2, 1>(kVx, kYaw) += -d_accel * dt;
    u.head<2>() -= -0.5 * d_accel * dt * dt * kf_.state()(kYaw);
    u.segment<2>(kVx) -= -d_accel * dt * kf_.state()(kYaw);
    if (!imu_attitudes_.empty()) {
      // The current sample's attitude error d moves the acceleration by G d, and so the state's
      // error by g d, g = B R_z(psi) G (B: 0.5 dt^2 on the position, dt on the velocity), the same
      // d for every step until the next sample: P <- F P F^T + Q + g S g^T + F C g^T + g C^T F^T,
      // C <- F C + g S, with C the cross-covariance of the state's error with d, S its covariance.
      Eigen::Matrix<double, 5, 2> b = Eigen::Matrix<double, 5, 2>::Zero();
      b.topRows<2>() = 0.5 * dt * dt * Eigen::Matrix2d::Identity();
      b.middleRows<2>(kVx) = dt * Eigen::Matrix2d::Identity();
      attitude_input = b * yawRotation(yaw) * imu_attitudes_.back().accel_jacobian;
      const ImuAttitude& current = imu_attitudes_.back();
      const Covariance shared = f * current.cross * attitude_input.transpose();
      q += attitude_input * current.covariance * attitude_input.transpose() + shared +
           shared.transpose();
    }
  }
  for (ImuAttitude& sample : imu_attitudes_)
    sample.cross = f * sample.cross;
  if (!imu_attitudes_.empty())
    imu_attitudes_.back().cross += attitude_input * imu_attitudes_.back().covariance;
  kf_.predict(f, q, u);
  kf_.mutableState()(kYaw) = geometry::wrapAngle(kf_.state()(kYaw));
  time_s_ = std::max(time_s_, time_s);
}

PositionYawFilter::HMeasurement PositionYawFilter::measurementOf(const HObservation& obs) const {
  HMeasurement m;
  // Eq. 24, psi = gamma + delta, here with the exact axis angle in the level frame: psi = delta -
  // alpha (a level drone has alpha = -gamma). The H is symmetric: take the branch nearest the
  // yaw predicted for the time of the image.
  const double predicted_then = kf_.state()(kYaw) - obs.yaw_change_since_rad;
  const double raw = obs.pad_set_angle_rad - obs.axis_angle_level_rad;
  const double yaw_then = predicted_then + geometry::wrapHalfTurn(raw - predicted_then);
  m.measured_yaw_rad = geometry::wrapAngle(yaw_then);

  // Eq. 25 in the horizontal: the point in L is R_z(psi) times the point in the level frame.
  const Eigen::Matrix2d rot = yawRotation(yaw_then);
  Eigen::Matrix2d d_rot;
  d_rot << -std::sin(yaw_then), -std::cos(yaw_then), std::cos(yaw_then), -std::sin(yaw_then);
  Eigen::Matrix3d jacobian = Eigen::Matrix3d::Zero();  // d(x_l, y_l, psi) / d(point, alpha)
  jacobian.topLeftCorner<2, 2>() = rot;
  jacobian.topRightCorner<2, 1>() = -d_rot * obs.point_level_m;
  jacobian(2, 2) = -1.0;
  // noalias(): evaluated as a new matrix is; an aliased assignment sums in another order (1 ulp).
  m.r.noalias() = jacobian * obs.covariance * jacobian.transpose();
  m.z.head<2>() = rot * obs.point_level_m;
  m.z(2) = yaw_then + obs.yaw_change_since_rad;  // the yaw now

  // Lag: x(t - lag) = x - vx lag; the yaw is carried to now by the IMU's increment.
  m.h.setZero();
  m.h(0, kX) = m.h(1, kY) = m.h(2, kYaw) = 1.0;
  m.h(0, kVx) = m.h(1, kVy) = -obs.lag_s;
  // The measurement's attitude error, shared with the acceleration KF2 integrated since then.
  m.attitude_jacobian = jacobian * obs.attitude_jacobian;
  return m;
}

UpdateResult PositionYawFilter::fuse(const HObservation& obs, const HMeasurement& m, double gate) {
  Eigen::Matrix<double, 5, 3> cross = Eigen::Matrix<double, 5, 3>::Zero();
  std::vector<std::pair<ImuAttitude*, double>> used;
  for (int i = 0; i < obs.attitude_sample_count && i < 2; ++i) {
    for (ImuAttitude& sample : imu_attitudes_) {
      if (std::fabs(sample.stamp_s - obs.attitude_stamps_s[i]) < 1e-9) {
        cross += obs.attitude_weights[i] * sample.cross * m.attitude_jacobian.transpose();
        used.emplace_back(&sample, obs.attitude_weights[i]);
        break;
      }
    }
  }
  Eigen::Vector3d innovation = m.z - m.h * kf_.state();
  innovation(2) = geometry::wrapAngle(innovation(2));
  Eigen::Matrix<double, 5, 3> k;
  const UpdateResult result = kf_.updateCorrelated<3>(innovation, m.h, m.r, cross, gate, &k);
  if (result.accepted) {
    // e <- (I - K H) e - K v: the cross-covariances with each sample's attitude error follow.
    const Covariance i_kh = Covariance::Identity() - k * m.h;
    for (ImuAttitude& sample : imu_attitudes_)
      sample.cross = i_kh * sample.cross;
    for (const auto& entry : used)
      entry.first->cross -= k * m.attitude_jacobian * (entry.second * entry.first->covariance);
  }
  return result;
}

void PositionYawFilter::accept(const UpdateResult& result, bool initialised, double lag_s,
                               HUpdate* out) {
  out->accepted = true;
  out->initialised = initialised;
  out->nis = result.nis;
  position_initialised_ = yaw_fixed_ = true;
  gated_in_a_row_ = 0;
  last_accepted_s_ = std::max(last_accepted_s_, time_s_ - lag_s);
  kf_.mutableState()(kYaw) = geometry::wrapAngle(kf_.state()(kYaw));
}

void PositionYawFilter::initialiseFromMeasurement(const HObservation& obs, const HMeasurement& m,
                                                  HUpdate* out) {
  // The position block forgets, the yaw keeps its estimate.
  State x = kf_.state();
  Covariance p = kf_.covariance();
  x.head<4>().setZero();
  p.topRows<4>().setZero();
  p.leftCols<4>().setZero();
  p(kX, kX) = p(kY, kY) = kUninformedPositionVariance;
  p(kVx, kVx) = p(kVy, kVy) =
      params_.initial_velocity_sigma_mps * params_.initial_velocity_sigma_mps;
  kf_.reset(x, p);
  forgetPositionCorrelation();
  accept(fuse(obs, m, INFINITY), true, obs.lag_s, out);
}

void PositionYawFilter::startFromPrior(const PositionPrior& prior) {
  State x = kf_.state();
  Covariance p = kf_.covariance();
  x.head<4>() << prior.position_m, prior.velocity_mps;
  p.topRows<4>().setZero();
  p.leftCols<4>().setZero();
  p.topLeftCorner<4, 4>() = prior.covariance;
  p.block<4, 1>(0, kYaw) = prior.yaw_covariance;
  p.block<1, 4>(kYaw, 0) = prior.yaw_covariance.transpose();
  kf_.reset(x, p);
  forgetPositionCorrelation();
}

PositionYawFilter::HUpdate PositionYawFilter::update(const HObservation& obs,
                                                     const PositionPrior* prior) {
  HUpdate out;
  const HMeasurement m = measurementOf(obs);
  out.measured_yaw_rad = m.measured_yaw_rad;
  if (!positionValid(time_s_)) {
    if (prior) {
      startFromPrior(*prior);
      const UpdateResult result = fuse(obs, m, params_.gate_nis);
      if (result.accepted) {
        accept(result, true, obs.lag_s, &out);
        return out;
      }
    }
    initialiseFromMeasurement(obs, m, &out);
    return out;
  }
  const UpdateResult result = fuse(obs, m, params_.gate_nis);
  out.nis = result.nis;
  if (result.accepted) {
    accept(result, false, obs.lag_s, &out);
  } else if (++gated_in_a_row_ >= params_.reinit_after_gated) {
    // Many H in a row that the filter cannot explain: trust the detector again.
    initialiseFromMeasurement(obs, m, &out);
  }
  return out;
}

bool PositionYawFilter::positionValid(double time_s) const {
  return position_initialised_ && time_s - last_accepted_s_ <= params_.lost_timeout_s;
}

}  // namespace estimation
}  // namespace deck_landing
