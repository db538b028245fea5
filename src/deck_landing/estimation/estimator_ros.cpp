#include "deck_landing/estimation/estimator_ros.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include <std_msgs/UInt64.h>
#include <std_msgs/UInt64MultiArray.h>
#include <Eigen/Geometry>
#include <boost/make_shared.hpp>

#include "deck_landing/geometry/frames.h"
#include "deck_landing/ros/camera_info.h"
#include "deck_landing/ros/field_loading_ros.h"
#include "deck_landing/ros/message_checks.h"
#include "deck_landing/ros/safe_time.h"

namespace deck_landing {

namespace est = estimation;

namespace {

void loadParams(const ros::NodeHandle& pnh, est::EstimatorParams* p, EstimatorRosParams* r) {
  const params::FieldList core = est::fieldList(*p);
  const params::FieldList wrapper = fieldList(*r);
  field_loading::loadFields(pnh, "estimator", {&core, &wrapper});
  // The checks that relate fields: the core's names them "kf1.sonar_sigma_m" (~kf1/sonar_sigma_m).
  std::string why;
  if (!p->isValid(&why))
    field_loading::failOnProblem(pnh, "estimator", why);
  if (r->max_clock_lead_s < p->future_tolerance_s)
    field_loading::fail(pnh, "estimator", "max_clock_lead_s",
                        "must be a number >= ~future_tolerance_s [s]");
}

// Takes B vectors to the IMU's body frame (and back: it is its own inverse).
Eigen::Matrix3d bodyToImuBody(const std::string& body_frame) {
  Eigen::Matrix3d m = Eigen::Matrix3d::Identity();
  if (body_frame == "flu")
    m.diagonal() << 1.0, -1.0, -1.0;
  return m;
}

// New rejections since the last summary, as "source reason count, ..." and their sum.
struct RejectionNews {
  std::ostringstream text;
  std::uint64_t total = 0;
  void add(est::InputSource source, est::RejectReason reason, std::uint64_t count) {
    text << (total ? ", " : "") << est::inputSourceName(source) << " "
         << est::rejectReasonName(reason) << " " << count;
    total += count;
  }
};

}  // namespace

params::FieldList fieldList(EstimatorRosParams& r) {
  return {
      params::real("publish_rate_hz", r.publish_rate_hz, "Hz", params::Bounds::within(20.0, 1000.0),
                   "state_estimate rate in ROS time"),
      params::boolean("publish_on_detections", r.publish_on_detections,
                      "instead of the timer: one estimate per camera tick"),
      params::boolean("one_camera_per_tick", r.one_camera_per_tick,
                      "with publish_on_detections: one camera streams at a time"),
      params::boolean("clock_from_stamps", r.clock_from_stamps,
                      "the filters' clock from the newest plausible input stamp"),
      params::text("frame_id", r.frame_id, "header.frame_id of state_estimate"),
      params::choice<std::string>("imu_world_frame", r.imu_world_frame,
                                  {{"enu", "enu"}, {"ned", "ned"}},
                                  "the IMU's orientation is relative to: enu (REP-103) or ned (L)"),
      params::choice<std::string>("imu_body_frame", r.imu_body_frame,
                                  {{"flu", "flu"}, {"frd", "frd"}},
                                  "its body frame: flu (REP-103 base_link) or frd (B)"),
      params::boolean("use_camera_info", r.use_camera_info,
                      "take the camera models from camera_info when valid"),
      params::real("max_clock_lead_s", r.max_clock_lead_s, "s", params::Bounds::nonNegative(),
                   "an input stamped further ahead of this node's clock is rejected; "
                   ">= future_tolerance_s"),
  };
}

bool EstimatorRos::toSample(const sensor_msgs::Imu& msg, const EstimatorRosParams& params,
                            est::ImuSample* sample, ImuRefusal* refusal) {
  // REP-145: a covariance starting with -1 means the field is not provided.
  if (msg.orientation_covariance[0] == -1.0) {
    if (refusal)
      *refusal = ImuRefusal::kNoOrientation;
    return false;
  }
  sample->stamp_s = msg.header.stamp.toSec();
  Eigen::Quaterniond q(msg.orientation.w, msg.orientation.x, msg.orientation.y, msg.orientation.z);
  // An orientation is a unit quaternion; a zero one would read as roll pi, yaw pi/2. A NaN falls
  // through to the core, which counts it as non-finite.
  constexpr double kUnitTolerance = 0.01;
  if (std::fabs(q.norm() - 1.0) > kUnitTolerance) {
    if (refusal)
      *refusal = ImuRefusal::kNotUnitQuaternion;
    return false;
  }
  q.normalize();
  Eigen::Matrix3d world_to_local = Eigen::Matrix3d::Identity();
  if (params.imu_world_frame == "enu")
    world_to_local = geometry::rotationLocalToInertial().transpose();
  const Eigen::Matrix3d b_to_imu = bodyToImuBody(params.imu_body_frame);
  // C_B^L = C_W^L R_imu^W C_B^imu.
  const Eigen::Matrix3d body_to_local = world_to_local * q.toRotationMatrix() * b_to_imu;
  if (body_to_local.allFinite()) {
    const geometry::EulerAngles angles = geometry::eulerAnglesFromRotation(body_to_local);
    sample->roll_rad = angles.roll_rad;
    sample->pitch_rad = angles.pitch_rad;
    sample->yaw_rad = angles.yaw_rad;
  } else {
    sample->roll_rad = sample->pitch_rad = sample->yaw_rad = NAN;
  }
  const Eigen::Vector3d rates(msg.angular_velocity.x, msg.angular_velocity.y,
                              msg.angular_velocity.z);
  sample->has_rates = msg.angular_velocity_covariance[0] != -1.0;
  sample->body_rates_radps = b_to_imu * rates;
  const Eigen::Vector3d force(msg.linear_acceleration.x, msg.linear_acceleration.y,
                              msg.linear_acceleration.z);
  // An all-zero acceleration is a field left unfilled (a real accelerometer sees gravity).
  sample->has_specific_force =
      msg.linear_acceleration_covariance[0] != -1.0 && !(force.allFinite() && force.norm() < 1e-3);
  sample->specific_force_mps2 = b_to_imu * force;
  return true;
}

StateEstimate EstimatorRos::toMessage(const est::Estimate& e, const std::string& frame_id) {
  StateEstimate msg;
  msg.header.stamp = ros_time::timeFromSeconds(e.stamp_s);
  msg.header.frame_id = frame_id;
  msg.stage = static_cast<std::uint8_t>(e.stage);
  msg.x_l = e.x_l_m;
  msg.y_l = e.y_l_m;
  msg.z_l = e.z_l_m;
  msg.vx_l = e.vx_l_mps;
  msg.vy_l = e.vy_l_mps;
  msg.vz_l = e.vz_l_mps;
  msg.roll = e.roll_rad;
  msg.pitch = e.pitch_rad;
  msg.yaw = e.yaw_rad;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j)
      msg.covariance[6 * i + j] = e.covariance(i, j);
  msg.position_valid = e.position_valid;
  msg.altitude_valid = e.altitude_valid;
  msg.attitude_valid = e.attitude_valid;
  msg.yaw_valid = e.yaw_valid;
  msg.approach_valid = e.approach_valid;
  msg.approach_heading = e.approach_heading_rad;
  msg.approach_distance = e.approach_distance_m;
  msg.deck_heave = e.deck_heave_m;
  msg.deck_heave_rate = e.deck_heave_rate_mps;
  return msg;
}

EstimatorRos::EstimatorRos(ros::NodeHandle nh, ros::NodeHandle private_nh) : guard_("estimator") {
  est::EstimatorParams params;
  loadParams(private_nh, &params, &params_);
  estimator_ = std::make_unique<est::Estimator>(params);
  future_tolerance_s_ = params.future_tolerance_s;
  ROS_INFO(
      "estimator: %s approach geometry, H noise %.2f px / %.3f rad, sonar %.3f m, IMU "
      "attitude %.4f rad, heave %.3f m over %.1f s, gates (approach %.2f, sonar %.2f, H %.2f), "
      "horizon %.2f s, IMU frames %s/%s, %.0f Hz",
      params.approach_model == est::ApproachModel::kExact ? "exact" : "paper (Eqs. 14-18)",
      params.h_pixel_sigma_px, params.h_angle_sigma_rad, params.kf1.sonar_sigma_m,
      params.kf1.attitude_sigma_rad, params.kf1.heave_sigma_m, params.kf1.heave_period_s,
      params.approach.gate_nis, params.kf1.sonar_gate_nis, params.kf2.gate_nis, params.horizon_s,
      params_.imu_world_frame.c_str(), params_.imu_body_frame.c_str(), params_.publish_rate_hz);

  // Deep: a lockstep run outpaces a subscriber over TCP (a trial's recorder), and a publisher drops
  // what such a subscriber has not read yet. In this process messages are handed over at once.
  estimate_pub_ = nh.advertise<StateEstimate>("state_estimate", 2000);
  rejected_pub_ = private_nh.advertise<std_msgs::UInt64MultiArray>("rejected_inputs", 1, true);
  clock_resets_pub_ = private_nh.advertise<std_msgs::UInt64>("clock_resets", 1, true);
  exceptions_pub_ = private_nh.advertise<std_msgs::UInt64>("callback_exceptions", 1, true);
  implausible_pub_ = private_nh.advertise<std_msgs::UInt64>("implausible_estimates", 1, true);
  reportRejections();  // latch the zeros so that the topics exist from the start

  // Every callback runs inside guard_: an exception is counted and reported, never the end of
  // the nodelet manager.
  const ros::TransportHints hints = ros::TransportHints().tcpNoDelay();
  const auto countException = [this] { publishCount(exceptions_pub_, guard_.count()); };
  imu_sub_ =
      subscribeGuarded(nh, guard_, "imu", 200, &EstimatorRos::onImu, this, hints, countException);
  sonar_sub_ = subscribeGuarded(nh, guard_, "sonar", 20, &EstimatorRos::onSonar, this, hints,
                                countException);
  led_sub_ = subscribeGuarded(nh, guard_, "led_detection", 10, &EstimatorRos::onLed, this, hints,
                              countException);
  h_sub_ = subscribeGuarded(nh, guard_, "h_detection", 10, &EstimatorRos::onH, this, hints,
                            countException);
  if (params_.use_camera_info) {
    front_info_sub_ =
        subscribeGuarded(nh, guard_, "front_camera/camera_info", 1, &EstimatorRos::onFrontInfo,
                         this, ros::TransportHints(), countException);
    bottom_info_sub_ =
        subscribeGuarded(nh, guard_, "bottom_camera/camera_info", 1, &EstimatorRos::onBottomInfo,
                         this, ros::TransportHints(), countException);
  }
  // A timer in ROS time: under /clock it follows the simulator.
  if (!params_.publish_on_detections) {
    timer_ = nh.createTimer(ros::Duration(1.0 / params_.publish_rate_hz),
                            [this](const ros::TimerEvent& event) {
                              if (!guard_.run("timer", [&] { onTimer(event); }))
                                publishCount(exceptions_pub_, guard_.count());
                            });
  }
}

void EstimatorRos::publishCount(ros::Publisher& publisher, std::uint64_t count) {
  std_msgs::UInt64 msg;
  msg.data = count;
  publisher.publish(msg);
}

bool EstimatorRos::stampUsable(const ros::Time& stamp) const {
  return ros_time::checkStamp(stamp, ros::Time::now(), params_.max_clock_lead_s, INFINITY) !=
         ros_time::StampCheck::kFromFuture;
}

void EstimatorRos::onImu(const sensor_msgs::Imu::ConstPtr& msg) {
  est::ImuSample sample;
  std::lock_guard<std::mutex> lock(mutex_);
  ImuRefusal refusal = ImuRefusal::kNoOrientation;
  if (!toSample(*msg, params_, &sample, &refusal)) {
    if (refusal == ImuRefusal::kNotUnitQuaternion) {
      estimator_->countRejection(est::InputSource::kImu, est::RejectReason::kImplausible);
      return;  // reported with the other rejections
    }
    ++imu_without_orientation_;
    ROS_WARN_THROTTLE(5.0,
                      "estimator: IMU message without orientation (covariance[0] = -1) "
                      "ignored (%lu so far)",
                      static_cast<unsigned long>(imu_without_orientation_));
    return;
  }
  estimator_->addImu(sample, inputClock(sample.stamp_s));
}

void EstimatorRos::onSonar(const sensor_msgs::Range::ConstPtr& msg) {
  est::SonarSample sample;
  sample.stamp_s = msg->header.stamp.toSec();
  sample.range_m = msg->range;
  sample.min_range_m = msg->min_range;
  sample.max_range_m = msg->max_range;
  std::lock_guard<std::mutex> lock(mutex_);
  estimator_->addSonar(sample, inputClock(sample.stamp_s));
}

void EstimatorRos::onLed(const LedDetection::ConstPtr& msg) {
  est::LedDetectionSample sample;
  sample.stamp_s = msg->header.stamp.toSec();
  sample.found = msg->found;
  sample.u_px = msg->u;
  sample.v_px = msg->v;
  const bool stamp_usable = stampUsable(msg->header.stamp);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    estimator_->addLedDetection(sample, inputClock(sample.stamp_s));
    if (stamp_usable)
      last_led_stamp_ = std::max(last_led_stamp_, msg->header.stamp);
  }
  // A stamp from the future (rejected by the core above) must not close the tick gate.
  if (params_.publish_on_detections && stamp_usable)
    publishIfTickComplete(msg->header.stamp);
}

void EstimatorRos::onH(const HSignDetection::ConstPtr& msg) {
  est::HDetectionSample sample;
  sample.stamp_s = msg->header.stamp.toSec();
  sample.found = msg->found;
  sample.u_px = msg->u;
  sample.v_px = msg->v;
  sample.angle_rad = msg->angle;
  const bool stamp_usable = stampUsable(msg->header.stamp);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    estimator_->addHDetection(sample, inputClock(sample.stamp_s));
    if (stamp_usable)
      last_h_stamp_ = std::max(last_h_stamp_, msg->header.stamp);
  }
  if (params_.publish_on_detections && stamp_usable)
    publishIfTickComplete(msg->header.stamp);
}

void EstimatorRos::publishIfTickComplete(const ros::Time& stamp) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const bool led_done = led_sub_.getNumPublishers() == 0 || last_led_stamp_ >= stamp;
    const bool h_done = h_sub_.getNumPublishers() == 0 || last_h_stamp_ >= stamp;
    // One camera per tick: the detection that calls this is the tick's only one.
    const bool complete = params_.one_camera_per_tick || (led_done && h_done);
    if (ros_time::secondsBetween(last_published_tick_, stamp) >
        estimator_->params().clock_jump_tolerance_s) {
      // The clock went back (a simulator restart, a bag looped): the core resets on it, and the
      // gate must open again too.
      last_published_tick_ = last_led_stamp_ = last_h_stamp_ = ros::Time();
    }
    if (!complete || stamp <= last_published_tick_)
      return;
    last_published_tick_ = stamp;
  }
  // The core is asked at the clock its inputs were given (any time it is given counts as a clock
  // reading, and a reading ahead of that clock followed by the clock itself would look like a
  // backward jump and reset the filters); the message carries the tick's stamp when the frames
  // overtook /clock, so that a lockstep simulator takes it as the answer to that tick.
  double now_s;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    now_s = params_.clock_from_stamps ? filterClock() : ros::Time::now().toSec();
  }
  publishEstimate(now_s, std::max(stamp, ros_time::timeFromSeconds(now_s)));
}

void EstimatorRos::onFrontInfo(const sensor_msgs::CameraInfo::ConstPtr& msg) {
  std::lock_guard<std::mutex> lock(mutex_);
  geometry::FrontCameraModel camera;
  std::string why;
  if (!camera_info::toFrontCameraModel(*msg, estimator_->params().front_camera, &camera, &why)) {
    ROS_WARN_THROTTLE(30.0,
                      "estimator: front camera_info not usable (%s); keeping the configured "
                      "model",
                      why.c_str());
    return;
  }
  const geometry::FrontCameraModel& current = estimator_->params().front_camera;
  if (front_info_applied_ && current.width_px == camera.width_px &&
      current.height_px == camera.height_px && current.fov_u_rad == camera.fov_u_rad &&
      current.fov_v_rad == camera.fov_v_rad && current.u0_px == camera.u0_px &&
      current.v0_px == camera.v0_px) {
    return;
  }
  estimator_->setFrontCamera(camera);
  front_info_applied_ = true;
  ROS_INFO_THROTTLE(
      5.0,
      "estimator: front camera from camera_info: %dx%d, fov %.1f x %.1f deg, centre (%.1f, %.1f)",
      camera.width_px, camera.height_px, camera.fov_u_rad * 180.0 / M_PI,
      camera.fov_v_rad * 180.0 / M_PI, camera.u0_px, camera.v0_px);
}

void EstimatorRos::onBottomInfo(const sensor_msgs::CameraInfo::ConstPtr& msg) {
  const double fx = msg->K[0], fy = msg->K[4];
  geometry::BottomCameraModel camera;
  std::lock_guard<std::mutex> lock(mutex_);
  std::string why;
  if (!camera_info::toBottomCameraModel(*msg, &camera, &why)) {
    ROS_WARN_THROTTLE(30.0,
                      "estimator: bottom camera_info not usable (%s); keeping the configured "
                      "model",
                      why.c_str());
    return;
  }
  if (std::fabs(fx - fy) > 0.01 * fx) {
    ROS_WARN_THROTTLE(60.0,
                      "estimator: bottom camera fx %.1f != fy %.1f; the model (Eqs. 9-12) "
                      "uses one k/f, from fx",
                      fx, fy);
  }
  const geometry::BottomCameraModel& current = estimator_->params().bottom_camera;
  if (bottom_info_applied_ && current.width_px == camera.width_px &&
      current.height_px == camera.height_px && current.k_over_f == camera.k_over_f &&
      current.u0_px == camera.u0_px && current.v0_px == camera.v0_px) {
    return;
  }
  estimator_->setBottomCamera(camera);
  bottom_info_applied_ = true;
  ROS_INFO_THROTTLE(
      5.0, "estimator: bottom camera from camera_info: %dx%d, k/f %.5f, centre (%.1f, %.1f)",
      camera.width_px, camera.height_px, camera.k_over_f, camera.u0_px, camera.v0_px);
}

double EstimatorRos::inputClock(double stamp_s) {
  const double clock_s = ros::Time::now().toSec();
  if (!params_.clock_from_stamps)
    return clock_s;
  // Only a stamp within the tolerance of the time so far advances it: a wild stamp is still
  // rejected. It advances it before the input is given its time, so that an input is never given
  // a time before its own stamp. Nor may it lead this node's clock by more than max_clock_lead_s:
  // stamps creeping ahead a little at a time would otherwise drag it anywhere, and every valid
  // input after them would be too old.
  const bool within_lead = clock_s == 0.0 || stamp_s <= clock_s + params_.max_clock_lead_s;
  if (std::isfinite(stamp_s) && within_lead &&
      stamp_s <= std::max(clock_s, stamp_clock_s_) + future_tolerance_s_)
    stamp_clock_s_ = std::max(stamp_clock_s_, stamp_s);
  return filterClock();
}

double EstimatorRos::filterClock() const {
  // Publishing on detections, nothing here runs on ROS time: the stamps alone are the clock, so
  // that whether this process's /clock thread has taken a tick's /clock yet (a lockstep simulator
  // runs ahead over ticks without a frame) makes no difference, and a lockstep run is the same
  // every time. On the timer, ROS time also counts: it must not run ahead of what the filters saw.
  if (params_.publish_on_detections)
    return stamp_clock_s_;
  return std::max(ros::Time::now().toSec(), stamp_clock_s_);
}

void EstimatorRos::onTimer(const ros::TimerEvent&) {
  const ros::Time now = ros::Time::now();
  publishEstimate(now.toSec(), now);
}

void EstimatorRos::publishEstimate(double now_s, const ros::Time& stamp) {
  StateEstimate msg;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    msg = toMessage(estimator_->advanceTo(now_s), params_.frame_id);
  }
  msg.header.stamp = stamp;
  std::string why;
  if (!ros_checks::allFinite(msg)) {
    // The core never returns one; this is the last guard of the promise.
    ++non_finite_outputs_;
    ROS_ERROR_THROTTLE(5.0, "estimator: dropped a non-finite estimate (%lu so far)",
                       static_cast<unsigned long>(non_finite_outputs_));
  } else if (!ros_checks::plausible(msg, ros_checks::EstimateBounds(), &why)) {
    // Finite but impossible: inputs that passed every check still led the filters astray. What
    // they hold is worthless, so they start again from the next valid inputs.
    {
      std::lock_guard<std::mutex> lock(mutex_);
      estimator_->reset();
    }
    ++implausible_outputs_;
    publishCount(implausible_pub_, implausible_outputs_);
    ROS_ERROR_THROTTLE(
        5.0, "estimator: dropped an implausible estimate (%s); filters reset (%lu so far)",
        why.c_str(), static_cast<unsigned long>(implausible_outputs_));
  } else {
    // Shared: delivered in this process at once, in order (deck_sim's publish() says why).
    estimate_pub_.publish(boost::make_shared<StateEstimate>(msg));
  }
  const ros::WallTime now = ros::WallTime::now();
  if ((now - last_report_).toSec() >= 1.0) {
    last_report_ = now;
    reportRejections();
  }
}

void EstimatorRos::reportRejections() {
  est::RejectionCounters counts;
  std::uint64_t clock_resets;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    counts = estimator_->rejections();
    clock_resets = estimator_->clockResets();
  }
  const int sources = static_cast<int>(est::InputSource::kCount);
  const int reasons = static_cast<int>(est::RejectReason::kCount);
  // Malformed or implausible input is a warning; a reading the filter's own chi-square gate
  // rejects is routine (a touchdown's step, a reflection) and only information.
  RejectionNews faults, outliers;
  std_msgs::UInt64MultiArray table;
  table.layout.dim.resize(2);
  std::ostringstream source_label, reason_label;
  for (int s = 0; s < sources; ++s)
    source_label << (s ? "," : "source:") << est::inputSourceName(static_cast<est::InputSource>(s));
  for (int r = 0; r < reasons; ++r)
    reason_label << (r ? "," : "reason:")
                 << est::rejectReasonName(static_cast<est::RejectReason>(r));
  table.layout.dim[0].label = source_label.str();
  table.layout.dim[0].size = sources;
  table.layout.dim[0].stride = sources * reasons;
  table.layout.dim[1].label = reason_label.str();
  table.layout.dim[1].size = reasons;
  table.layout.dim[1].stride = reasons;
  for (int s = 0; s < sources; ++s) {
    for (int r = 0; r < reasons; ++r) {
      const auto source = static_cast<est::InputSource>(s);
      const auto reason = static_cast<est::RejectReason>(r);
      const std::uint64_t now = counts.count(source, reason);
      const std::uint64_t before = reported_.count(source, reason);
      table.data.push_back(now);
      if (now > before)
        (reason == est::RejectReason::kGated ? outliers : faults).add(source, reason, now - before);
    }
  }
  const bool first = !counters_published_;
  counters_published_ = true;
  // Called at most once a second: throttled summaries of everything rejected since the last.
  if (faults.total > 0) {
    ROS_WARN("estimator: rejected %lu inputs in the last second (%s); %lu in all",
             static_cast<unsigned long>(faults.total), faults.text.str().c_str(),
             static_cast<unsigned long>(counts.total()));
  }
  if (outliers.total > 0) {
    ROS_INFO("estimator: gated %lu outliers in the last second (%s); %lu rejections in all",
             static_cast<unsigned long>(outliers.total), outliers.text.str().c_str(),
             static_cast<unsigned long>(counts.total()));
  }
  if (faults.total + outliers.total > 0 || first)
    rejected_pub_.publish(table);
  reported_ = counts;
  if (clock_resets != reported_clock_resets_ || first) {
    if (clock_resets != reported_clock_resets_) {
      ROS_WARN("estimator: the clock went backward: filters reset (%lu resets so far)",
               static_cast<unsigned long>(clock_resets));
    }
    std_msgs::UInt64 msg;
    msg.data = clock_resets;
    clock_resets_pub_.publish(msg);
    reported_clock_resets_ = clock_resets;
  }
}

}  // namespace deck_landing
