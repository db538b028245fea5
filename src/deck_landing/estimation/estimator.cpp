#include "deck_landing/estimation/estimator.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "deck_landing/geometry/frames.h"
#include "deck_landing/params/validation.h"

namespace deck_landing {
namespace estimation {

namespace {
/// A detected pixel within the image (and kDetectionMarginPx around it).
bool insideImage(double u_px, double v_px, int width_px, int height_px) {
  return u_px >= -kDetectionMarginPx && u_px <= width_px + kDetectionMarginPx &&
         v_px >= -kDetectionMarginPx && v_px <= height_px + kDetectionMarginPx;
}

constexpr double kGravity = 9.80665;        // [m/s^2]
constexpr double kUnknownVariance = 1e4;    // reported for a component never estimated
constexpr double kImuHistoryMarginS = 0.5;  // kept beyond the horizon [s]

using params::fail;

}  // namespace

params::FieldList fieldList(EstimatorParams& p) {
  using params::Bounds;
  const Bounds positive = Bounds::positive();
  const Bounds non_negative = Bounds::nonNegative();
  const Bounds finite = Bounds::finite();
  params::FieldList list = {
      params::choice("approach_model", p.approach_model,
                     {{"exact", ApproachModel::kExact}, {"paper", ApproachModel::kPaper}},
                     "exact: tilted, rolled pinhole; paper: Eqs. 14-18"),
      params::real("led_pixel_sigma_px", p.led_pixel_sigma_px, "px", positive,
                   "noise of the LED centroid (u, v)"),
      params::real("h_pixel_sigma_px", p.h_pixel_sigma_px, "px", positive,
                   "noise of the H centre (u, v)"),
      params::real("h_angle_sigma_rad", p.h_angle_sigma_rad, "rad", positive,
                   "noise of the H's angle gamma"),
      params::real("pad_set_angle_rad", p.pad_set_angle_rad, "rad", finite,
                   "delta of Eq. 24: the H's axis from north"),
      params::real("deck_half_size_m", p.deck_half_size_m, "m", positive,
                   "half the plate's side: the sonar sees the deck within it"),
      params::real("imu_yaw_offset_rad", p.imu_yaw_offset_rad, "rad", finite,
                   "north-referenced yaw minus the IMU's yaw at start"),
      params::real("max_yaw_sigma_rad", p.max_yaw_sigma_rad, "rad", positive,
                   "yaw_valid while the yaw's std is below this"),
      params::real("horizon_s", p.horizon_s, "s", positive,
                   "inputs stamped earlier than now - horizon are rejected"),
      params::real("future_tolerance_s", p.future_tolerance_s, "s", non_negative,
                   "inputs stamped later than now + this are rejected"),
      params::real("clock_jump_tolerance_s", p.clock_jump_tolerance_s, "s", non_negative,
                   "the clock going back by more than this resets the filters"),
      params::real("imu_timeout_s", p.imu_timeout_s, "s", positive,
                   "attitude_valid only with an IMU sample this recent"),
      params::real("sonar_timeout_s", p.sonar_timeout_s, "s", positive,
                   "altitude_valid only with a sonar reading this recent"),
      params::real("sonar_min_range_m", p.sonar_min_range_m, "m", non_negative,
                   "used when a sample gives no valid limits"),
      params::real("sonar_max_range_m", p.sonar_max_range_m, "m", finite,
                   "used when a sample gives no valid limits; above sonar_min_range_m"),
  };
  params::append(list, fieldList(p.approach));
  params::append(list, fieldList(p.kf1));
  params::append(list, fieldList(p.kf2));
  // The camera models' own isValid() checks their fields (and how they relate: u0 within the
  // width), so their entries here only ask for finite numbers.
  geometry::FrontCameraModel& front = p.front_camera;
  geometry::BottomCameraModel& bottom = p.bottom_camera;
  const Bounds any = finite;
  params::append(
      list,
      {
          params::integer("front_camera.width_px", front.width_px, "px", any, "image width"),
          params::integer("front_camera.height_px", front.height_px, "px", any, "image height"),
          params::real("front_camera.axis_depression_rad", front.axis_depression_rad, "rad", any,
                       "axis below x_B (not in camera_info)"),
          params::real("front_camera.fov_u_rad", front.fov_u_rad, "rad", any,
                       "field of view across u"),
          params::real("front_camera.fov_v_rad", front.fov_v_rad, "rad", any,
                       "field of view across v"),
          params::real("front_camera.u0_px", front.u0_px, "px", any, "principal point, column"),
          params::real("front_camera.v0_px", front.v0_px, "px", any, "principal point, row"),
          params::integer("bottom_camera.width_px", bottom.width_px, "px", any, "image width"),
          params::integer("bottom_camera.height_px", bottom.height_px, "px", any, "image height"),
          params::real("bottom_camera.k_over_f", bottom.k_over_f, "1/px", any,
                       "pixel size over focal length (Eqs. 9-12)"),
          params::real("bottom_camera.u0_px", bottom.u0_px, "px", any, "principal point, column"),
          params::real("bottom_camera.v0_px", bottom.v0_px, "px", any, "principal point, row"),
      });
  return list;
}

bool EstimatorParams::isValid(std::string* why) const {
  std::string nested;
  if (!front_camera.isValid(&nested))
    return fail(why, "front_camera." + nested);
  if (!bottom_camera.isValid(&nested))
    return fail(why, "bottom_camera." + nested);
  EstimatorParams copy = *this;
  if (!params::checkFields(fieldList(copy), why))
    return false;
  if (sonar_max_range_m <= sonar_min_range_m)
    return fail(why, "sonar_max_range_m must be finite and above sonar_min_range_m");
  return true;
}

const char* inputSourceName(InputSource source) {
  switch (source) {
    case InputSource::kImu:
      return "imu";
    case InputSource::kSonar:
      return "sonar";
    case InputSource::kLed:
      return "led_detection";
    case InputSource::kH:
      return "h_detection";
    default:
      return "unknown";
  }
}

const char* rejectReasonName(RejectReason reason) {
  switch (reason) {
    case RejectReason::kNonFinite:
      return "non_finite";
    case RejectReason::kBadRange:
      return "bad_range";
    case RejectReason::kOutOfRange:
      return "out_of_range";
    case RejectReason::kFromFuture:
      return "from_future";
    case RejectReason::kTooOld:
      return "too_old";
    case RejectReason::kGated:
      return "gated";
    case RejectReason::kGeometry:
      return "geometry";
    case RejectReason::kNotReady:
      return "not_ready";
    case RejectReason::kImplausible:
      return "implausible";
    default:
      return "unknown";
  }
}

std::uint64_t RejectionCounters::total(RejectReason reason) const {
  std::uint64_t sum = 0;
  for (const auto& row : counts_)
    sum += row[static_cast<int>(reason)];
  return sum;
}

std::uint64_t RejectionCounters::total(InputSource source) const {
  std::uint64_t sum = 0;
  for (std::uint64_t value : counts_[static_cast<int>(source)])
    sum += value;
  return sum;
}

std::uint64_t RejectionCounters::total() const {
  std::uint64_t sum = 0;
  for (const auto& row : counts_)
    for (std::uint64_t value : row)
      sum += value;
  return sum;
}

// ------------------------------------------------------------------------------------------------
Estimator::Estimator(const EstimatorParams& params) : params_(params) {
  std::string why;
  if (!params_.isValid(&why))
    throw std::invalid_argument("estimator parameter " + why);
  approach_ = ApproachFilter(params_.approach);
  kf1_ = AttitudeAltitudeFilter(params_.kf1);
  kf2_ = PositionYawFilter(params_.kf2);
}

void Estimator::reset() {
  approach_.reset();
  kf1_.reset();
  kf2_.reset();
  imu_history_.clear();
  have_time_ = false;
  filter_time_s_ = 0.0;
  yaw_at_last_predict_ = 0.0;
  drone_accel_.setZero();
  has_drone_accel_ = false;
  last_imu_s_ = last_sonar_s_ = -1e300;
}

bool Estimator::setFrontCamera(const geometry::FrontCameraModel& camera) {
  if (!camera.isValid())
    return false;
  params_.front_camera = camera;
  return true;
}

bool Estimator::setBottomCamera(const geometry::BottomCameraModel& camera) {
  if (!camera.isValid())
    return false;
  params_.bottom_camera = camera;
  return true;
}

void Estimator::observeClock(double now_s) {
  if (have_now_ && now_s < latest_now_s_ - params_.clock_jump_tolerance_s) {
    // The clock went back (a simulator restart, a bag loop): what we know belongs to another time.
    reset();
    ++clock_resets_;
    latest_now_s_ = now_s;
  }
  latest_now_s_ = have_now_ ? std::max(latest_now_s_, now_s) : now_s;
  have_now_ = true;
}

bool Estimator::admitDetection(InputSource source, double stamp_s, bool fields_finite, bool found,
                               bool filters_ready, double now_s) {
  if (!fields_finite) {
    rejections_.add(source, RejectReason::kNonFinite);
    return false;
  }
  if (!admit(source, stamp_s, now_s) || !found)
    return false;
  if (!filters_ready) {
    rejections_.add(source, RejectReason::kNotReady);
    return false;
  }
  return true;
}

bool Estimator::admit(InputSource source, double stamp_s, double now_s) {
  if (!std::isfinite(stamp_s) || !std::isfinite(now_s)) {
    rejections_.add(source, RejectReason::kNonFinite);
    return false;
  }
  observeClock(now_s);
  if (stamp_s > now_s + params_.future_tolerance_s) {
    rejections_.add(source, RejectReason::kFromFuture);
    return false;
  }
  if (stamp_s < now_s - params_.horizon_s ||
      (have_time_ && stamp_s < filter_time_s_ - params_.horizon_s)) {
    rejections_.add(source, RejectReason::kTooOld);
    return false;
  }
  return true;
}

double Estimator::latestImuYaw() const {
  return imu_history_.empty() ? yaw_at_last_predict_ : imu_history_.newest().yaw_unwrapped_rad;
}

void Estimator::predictTo(double time_s) {
  if (!have_time_) {
    have_time_ = true;
    filter_time_s_ = time_s;
    yaw_at_last_predict_ = latestImuYaw();
    kf1_.predict(time_s);
    approach_.predict(time_s, 0.0);
    kf2_.predict(time_s, 0.0);
    return;
  }
  if (!(time_s > filter_time_s_))
    return;
  const double yaw_change = latestImuYaw() - yaw_at_last_predict_;
  yaw_at_last_predict_ = latestImuYaw();
  kf1_.predict(time_s);
  approach_.predict(time_s, yaw_change, drone_accel_, has_drone_accel_);
  kf2_.predict(time_s, yaw_change, drone_accel_, has_drone_accel_);
  filter_time_s_ = time_s;
}

void Estimator::attitudeAt(double stamp_s, double* roll, double* pitch, Eigen::Matrix2d* covariance,
                           ImuHistory::Sources* sources) const {
  ImuHistory::Record record;
  ImuHistory::Sources used;
  if (imu_history_.at(stamp_s, &record, &used)) {
    // The IMU's own reading at the image's time: its noise, not the filter's lagged smoothing.
    // Interpolated between two samples of independent noise, its variance is sum(w_i^2) sigma^2.
    *roll = record.roll_rad;
    *pitch = record.pitch_rad;
    double weight2 = 0.0;
    for (int i = 0; i < used.count; ++i)
      weight2 += used.weights[i] * used.weights[i];
    *covariance = Eigen::Matrix2d::Identity() * weight2 * params_.kf1.attitude_sigma_rad *
                  params_.kf1.attitude_sigma_rad;
    if (sources)
      *sources = used;
    return;
  }
  if (sources)
    *sources = ImuHistory::Sources();
  *roll = kf1_.roll();
  *pitch = kf1_.pitch();
  *covariance = kf1_.attitudeCovariance();
}

DroneAtImage Estimator::droneAtImage(double stamp_s, double lag_s,
                                     ImuHistory::Sources* sources) const {
  DroneAtImage drone;
  attitudeAt(stamp_s, &drone.roll_rad, &drone.pitch_rad, &drone.attitude_covariance, sources);
  drone.height_m = kf1_.heightAboveDeck() - kf1_.heightAboveDeckRate() * lag_s;
  drone.height_variance_m2 = kf1_.heightAboveDeckVariance();
  return drone;
}

bool Estimator::overDeck(double time_s) const {
  if (!kf2_.positionValid(time_s))
    return false;
  const auto& x = kf2_.state();
  return std::hypot(x(PositionYawFilter::kX), x(PositionYawFilter::kY)) < params_.deck_half_size_m;
}

bool Estimator::addImu(const ImuSample& s, double now_s) {
  const bool finite = std::isfinite(s.stamp_s) && std::isfinite(s.roll_rad) &&
                      std::isfinite(s.pitch_rad) && std::isfinite(s.yaw_rad) &&
                      (!s.has_rates || s.body_rates_radps.allFinite()) &&
                      (!s.has_specific_force || s.specific_force_mps2.allFinite());
  if (!finite) {
    rejections_.add(InputSource::kImu, RejectReason::kNonFinite);
    return false;
  }
  const bool plausible =
      std::fabs(s.roll_rad) <= M_PI + 1e-9 && std::fabs(s.pitch_rad) <= M_PI_2 + 1e-9 &&
      std::fabs(s.yaw_rad) <= M_PI + 1e-9 &&
      (!s.has_rates || s.body_rates_radps.lpNorm<Eigen::Infinity>() <= kMaxBodyRateRadps) &&
      (!s.has_specific_force || s.specific_force_mps2.norm() <= kMaxSpecificForceMps2);
  if (!plausible) {
    rejections_.add(InputSource::kImu, RejectReason::kImplausible);
    return false;
  }
  if (!admit(InputSource::kImu, s.stamp_s, now_s))
    return false;
  const bool first = imu_history_.empty();
  if (!imu_history_.add(s.stamp_s, s.roll_rad, s.pitch_rad, s.yaw_rad)) {
    // Out of order (or repeated): the history must stay sorted.
    rejections_.add(InputSource::kImu, RejectReason::kTooOld);
    return false;
  }
  if (first) {
    if (!kf2_.hasYawPrior())
      kf2_.setYawPrior(s.yaw_rad + params_.imu_yaw_offset_rad);
    yaw_at_last_predict_ = s.yaw_rad;
  }
  imu_history_.forgetBefore(s.stamp_s - params_.horizon_s - kImuHistoryMarginS);
  // Predict with the inputs held since the previous sample, then take this sample's.
  predictTo(s.stamp_s);
  Eigen::Matrix2d accel_jacobian = Eigen::Matrix2d::Zero();  // d(drone_accel_)/d(roll, pitch)
  const double up_accel = takeImuAcceleration(s, &accel_jacobian);
  // The sample's roll/pitch error is shared by the acceleration above and any H seen at its time.
  kf2_.beginImuSample(s.stamp_s, accel_jacobian,
                      Eigen::Matrix2d::Identity() * params_.kf1.attitude_sigma_rad *
                          params_.kf1.attitude_sigma_rad);
  kf2_.forgetImuSamplesBefore(imu_history_.oldest().stamp_s);
  kf1_.setImuInputs(s.body_rates_radps, s.has_rates, up_accel, s.has_specific_force);
  kf1_.updateAttitude(s.roll_rad, s.pitch_rad);
  last_imu_s_ = std::max(last_imu_s_, s.stamp_s);
  checkFinite();
  return true;
}

double Estimator::takeImuAcceleration(const ImuSample& s, Eigen::Matrix2d* accel_jacobian) {
  double up_accel = 0.0;
  has_drone_accel_ = s.has_specific_force;
  drone_accel_.setZero();
  if (s.has_specific_force) {
    // The drone's kinematic acceleration a = C f_B + g (north-east-down) in its level frame (the
    // yaw left out: KF2 applies its own); up is -z.
    const auto accelLevel = [&s](double roll, double pitch) {
      geometry::EulerAngles attitude;
      attitude.roll_rad = roll;
      attitude.pitch_rad = pitch;
      return Eigen::Vector3d(geometry::rotationBodyToLocal(attitude) * s.specific_force_mps2 +
                             Eigen::Vector3d(0, 0, kGravity));
    };
    const Eigen::Vector3d accel_level = accelLevel(s.roll_rad, s.pitch_rad);
    up_accel = -accel_level.z();
    drone_accel_ = accel_level.head<2>();
    constexpr double kStep = 1e-4;  // [rad]
    accel_jacobian->col(0) =
        (accelLevel(s.roll_rad + kStep, s.pitch_rad) - accelLevel(s.roll_rad - kStep, s.pitch_rad))
            .head<2>() /
        (2.0 * kStep);
    accel_jacobian->col(1) =
        (accelLevel(s.roll_rad, s.pitch_rad + kStep) - accelLevel(s.roll_rad, s.pitch_rad - kStep))
            .head<2>() /
        (2.0 * kStep);
  }
  return up_accel;
}

bool Estimator::addSonar(const SonarSample& s, double now_s) {
  // REP 117: -inf (nearer than min_range) and +inf (nothing within max_range) are what a working
  // sonar reads on the ground or high up: no height to fuse, and no bad input either.
  if (std::isinf(s.range_m) && std::isfinite(s.stamp_s))
    return false;
  if (!std::isfinite(s.stamp_s) || !std::isfinite(s.range_m)) {
    rejections_.add(InputSource::kSonar, RejectReason::kNonFinite);
    return false;
  }
  if (!(s.range_m > 0.0)) {
    rejections_.add(InputSource::kSonar, RejectReason::kBadRange);
    return false;
  }
  // The sensor's own limits may narrow the configured ones, never widen them: a message claiming
  // a 1e300 m range is not a sonar.
  double min_range = params_.sonar_min_range_m, max_range = params_.sonar_max_range_m;
  if (std::isfinite(s.min_range_m) && std::isfinite(s.max_range_m) && s.min_range_m >= 0.0 &&
      s.max_range_m > s.min_range_m) {
    min_range = std::max(min_range, s.min_range_m);
    max_range = std::min(max_range, s.max_range_m);
  }
  if (s.range_m < min_range || s.range_m > max_range) {
    rejections_.add(InputSource::kSonar, RejectReason::kOutOfRange);
    return false;
  }
  if (!admit(InputSource::kSonar, s.stamp_s, now_s))
    return false;
  predictTo(s.stamp_s);
  const double lag = std::max(0.0, filter_time_s_ - s.stamp_s);
  const UpdateResult result = kf1_.updateSonar(s.range_m, overDeck(filter_time_s_), lag);
  checkFinite();
  if (!result.accepted) {
    rejections_.add(InputSource::kSonar, RejectReason::kGated);
    return false;
  }
  last_sonar_s_ = std::max(last_sonar_s_, s.stamp_s);
  return true;
}

bool Estimator::addLedDetection(const LedDetectionSample& s, double now_s) {
  const bool finite = !s.found || (std::isfinite(s.u_px) && std::isfinite(s.v_px));
  if (finite && s.found &&
      !insideImage(s.u_px, s.v_px, params_.front_camera.width_px, params_.front_camera.height_px)) {
    rejections_.add(InputSource::kLed, RejectReason::kImplausible);
    return false;
  }
  if (!admitDetection(InputSource::kLed, s.stamp_s, finite, s.found, kf1_.verticalInitialised(),
                      now_s))
    return false;
  predictTo(s.stamp_s);
  const double lag = std::max(0.0, filter_time_s_ - s.stamp_s);
  // (u, v, roll, pitch, altitude) -> the platform's ground point (forward, right) in the level
  // frame.
  LedObservation obs;
  if (!ledObservation(params_.front_camera, params_.approach_model, s.u_px, s.v_px,
                      params_.led_pixel_sigma_px, droneAtImage(s.stamp_s, lag), &obs)) {
    rejections_.add(InputSource::kLed, RejectReason::kGeometry);
    return false;
  }
  const double yaw_change = imu_history_.yawChangeSince(s.stamp_s);
  const UpdateResult result = approach_.update(obs.point_level_m, obs.covariance, lag, yaw_change);
  checkFinite();
  if (!result.accepted) {
    rejections_.add(InputSource::kLed, RejectReason::kGated);
    return false;
  }
  return true;
}

PositionPrior Estimator::approachPrior() const {
  const double yaw = kf2_.state()(PositionYawFilter::kYaw);
  const double yaw_var = kf2_.covariance()(PositionYawFilter::kYaw, PositionYawFilter::kYaw);
  const Eigen::Matrix2d rot = yawRotation(yaw);
  Eigen::Matrix2d d_rot;
  d_rot << -std::sin(yaw), -std::cos(yaw), std::cos(yaw), -std::sin(yaw);
  const ApproachFilter::State& x = approach_.state();
  PositionPrior prior;
  prior.position_m = rot * x.head<2>();
  prior.velocity_mps = rot * x.tail<2>();
  Eigen::Matrix4d turn = Eigen::Matrix4d::Zero();
  turn.topLeftCorner<2, 2>() = rot;
  turn.bottomRightCorner<2, 2>() = rot;
  prior.covariance = turn * approach_.covariance() * turn.transpose();
  // The yaw's uncertainty turns position and velocity alike: d(R_z(psi) p)/d(psi) = R_z' p.
  Eigen::Vector4d d_yaw;
  d_yaw << d_rot * x.head<2>(), d_rot * x.tail<2>();
  prior.covariance += d_yaw * yaw_var * d_yaw.transpose();
  prior.yaw_covariance = d_yaw * yaw_var;
  return prior;
}

bool Estimator::hObservation(const HDetectionSample& s, double lag_s, HObservation* obs) const {
  ImuHistory::Sources attitude_sources;
  const DroneAtImage drone = droneAtImage(s.stamp_s, lag_s, &attitude_sources);
  HLevelObservation level;
  if (!hLevelObservation(params_.bottom_camera, s.u_px, s.v_px, s.angle_rad,
                         params_.h_pixel_sigma_px, params_.h_angle_sigma_rad, drone, &level))
    return false;
  obs->attitude_sample_count = attitude_sources.count;
  for (int i = 0; i < attitude_sources.count; ++i) {
    obs->attitude_stamps_s[i] = attitude_sources.stamps_s[i];
    obs->attitude_weights[i] = attitude_sources.weights[i];
  }
  obs->attitude_jacobian = level.jacobian.middleCols<2>(3);
  obs->point_level_m = level.value.head<2>();
  obs->axis_angle_level_rad = level.value(2);
  obs->covariance = level.covariance;
  obs->pad_set_angle_rad = params_.pad_set_angle_rad;
  obs->lag_s = lag_s;
  obs->yaw_change_since_rad = imu_history_.yawChangeSince(s.stamp_s);
  return true;
}

bool Estimator::addHDetection(const HDetectionSample& s, double now_s) {
  const bool finite =
      !s.found || (std::isfinite(s.u_px) && std::isfinite(s.v_px) && std::isfinite(s.angle_rad));
  if (finite && s.found &&
      (!insideImage(s.u_px, s.v_px, params_.bottom_camera.width_px,
                    params_.bottom_camera.height_px) ||
       std::fabs(s.angle_rad) > 2.0 * M_PI)) {
    rejections_.add(InputSource::kH, RejectReason::kImplausible);
    return false;
  }
  if (!admitDetection(InputSource::kH, s.stamp_s, finite, s.found,
                      kf1_.verticalInitialised() && kf1_.attitudeInitialised(), now_s))
    return false;
  predictTo(s.stamp_s);
  HObservation obs;
  if (!hObservation(s, std::max(0.0, filter_time_s_ - s.stamp_s), &obs)) {
    rejections_.add(InputSource::kH, RejectReason::kGeometry);
    return false;
  }
  PositionPrior prior;
  const bool use_prior = !kf2_.positionValid(filter_time_s_) && approach_.valid(filter_time_s_);
  if (use_prior)
    prior = approachPrior();
  const PositionYawFilter::HUpdate result = kf2_.update(obs, use_prior ? &prior : nullptr);
  checkFinite();
  if (!result.accepted) {
    rejections_.add(InputSource::kH, RejectReason::kGated);
    return false;
  }
  return true;
}

void Estimator::checkFinite() {
  const bool finite = approach_.state().allFinite() && approach_.covariance().allFinite() &&
                      kf1_.vertical().allFinite() && kf1_.verticalCovariance().allFinite() &&
                      std::isfinite(kf1_.roll()) && std::isfinite(kf1_.pitch()) &&
                      kf1_.attitudeCovariance().allFinite() && kf2_.state().allFinite() &&
                      kf2_.covariance().allFinite();
  if (!finite) {
    ++numerical_resets_;
    reset();
  }
}

void Estimator::fillAttitudeAndHeight(double now_s, Estimate* e) const {
  e->attitude_valid = kf1_.attitudeInitialised() && now_s - last_imu_s_ <= params_.imu_timeout_s;
  if (kf1_.attitudeInitialised()) {
    e->roll_rad = kf1_.roll();
    e->pitch_rad = kf1_.pitch();
    e->covariance.block<2, 2>(3, 3) = kf1_.attitudeCovariance();
  }
  e->altitude_valid =
      kf1_.verticalInitialised() && now_s - last_sonar_s_ <= params_.sonar_timeout_s;
  if (kf1_.verticalInitialised()) {
    const auto& v = kf1_.vertical();
    e->z_l_m = kf1_.heightAboveDeck();
    e->vz_l_mps = kf1_.heightAboveDeckRate();
    e->covariance(2, 2) = kf1_.heightAboveDeckVariance();
    e->deck_heave_m = v(AttitudeAltitudeFilter::kHeave);
    e->deck_heave_rate_mps = v(AttitudeAltitudeFilter::kHeaveRate);
    e->drone_altitude_m = v(AttitudeAltitudeFilter::kAltitude);
    e->drone_climb_rate_mps = v(AttitudeAltitudeFilter::kClimbRate);
  }
}

void Estimator::fillPositionAndYaw(double now_s, Estimate* e) const {
  const auto& x2 = kf2_.state();
  const auto& p2 = kf2_.covariance();
  using K2 = PositionYawFilter;
  e->yaw_rad = geometry::wrapAngle(x2(K2::kYaw));
  e->covariance(5, 5) = p2(K2::kYaw, K2::kYaw);
  e->yaw_valid = kf2_.yawFixed() && std::sqrt(p2(K2::kYaw, K2::kYaw)) < params_.max_yaw_sigma_rad;

  e->position_valid = kf2_.positionValid(now_s);
  const bool leds = approach_.valid(now_s);
  if (e->position_valid) {
    e->stage = Estimate::Stage::kLanding;
    e->x_l_m = x2(K2::kX);
    e->y_l_m = x2(K2::kY);
    e->vx_l_mps = x2(K2::kVx);
    e->vy_l_mps = x2(K2::kVy);
    e->covariance.block<2, 2>(0, 0) = p2.block<2, 2>(K2::kX, K2::kX);
    e->covariance.block<2, 1>(0, 5) = p2.block<2, 1>(K2::kX, K2::kYaw);
    e->covariance.block<1, 2>(5, 0) = p2.block<1, 2>(K2::kYaw, K2::kX);
  } else if (leds) {
    e->stage = Estimate::Stage::kApproach;
    const PositionPrior prior = approachPrior();
    e->x_l_m = prior.position_m.x();
    e->y_l_m = prior.position_m.y();
    e->vx_l_mps = prior.velocity_mps.x();
    e->vy_l_mps = prior.velocity_mps.y();
    e->covariance.block<2, 2>(0, 0) = prior.covariance.topLeftCorner<2, 2>();
    e->covariance.block<2, 1>(0, 5) = prior.yaw_covariance.head<2>();
    e->covariance.block<1, 2>(5, 0) = prior.yaw_covariance.head<2>().transpose();
  }

  // Approach outputs: from the LEDs, or from KF2 once the H is seen, so that l and the heading stay
  // continuous through the handover.
  Eigen::Vector2d level = Eigen::Vector2d::Zero();
  if (e->position_valid) {
    level = yawRotation(-x2(K2::kYaw)) * Eigen::Vector2d(e->x_l_m, e->y_l_m);
    e->approach_valid = true;
  } else if (leds) {
    level = approach_.state().head<2>();
    e->approach_valid = true;
  }
  if (e->approach_valid) {
    const double forward =
        params_.approach_model == ApproachModel::kExact ? level.x() : std::fabs(level.x());
    e->approach_heading_rad = -std::atan2(level.y(), forward);
    e->approach_distance_m = level.x();
  }
}

namespace {
/// True when no field of `e` is NaN or inf.
bool allFinite(const Estimate& e) {
  const double scalars[] = {e.x_l_m,
                            e.y_l_m,
                            e.z_l_m,
                            e.vx_l_mps,
                            e.vy_l_mps,
                            e.vz_l_mps,
                            e.roll_rad,
                            e.pitch_rad,
                            e.yaw_rad,
                            e.approach_heading_rad,
                            e.approach_distance_m,
                            e.deck_heave_m,
                            e.deck_heave_rate_mps,
                            e.drone_altitude_m,
                            e.drone_climb_rate_mps};
  bool finite = e.covariance.allFinite();
  for (double value : scalars)
    finite = finite && std::isfinite(value);
  return finite;
}
}  // namespace

Estimate Estimator::advanceTo(double now_s) {
  Estimate e;
  if (!std::isfinite(now_s)) {
    now_s = have_time_ ? filter_time_s_ : 0.0;
  } else {
    observeClock(now_s);
    if (have_time_)
      predictTo(now_s);
    checkFinite();
  }
  e.stamp_s = now_s;
  e.covariance.setZero();
  e.covariance.diagonal().setConstant(kUnknownVariance);
  fillAttitudeAndHeight(now_s, &e);
  fillPositionAndYaw(now_s, &e);

  // Last line of defence: nothing non-finite leaves the estimator.
  if (!allFinite(e)) {
    ++numerical_resets_;
    reset();
    Estimate empty;
    empty.stamp_s = now_s;
    empty.covariance.diagonal().setConstant(kUnknownVariance);
    return empty;
  }
  return e;
}

}  // namespace estimation
}  // namespace deck_landing
