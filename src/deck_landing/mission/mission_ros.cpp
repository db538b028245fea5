#include "deck_landing/mission/mission_ros.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include <geometry_msgs/PointStamped.h>
#include <std_msgs/Empty.h>
#include <std_msgs/UInt64.h>
#include <visualization_msgs/Marker.h>
#include <boost/make_shared.hpp>

#include "deck_landing/AttitudeCommand.h"
#include "deck_landing/ros/field_loading_ros.h"
#include "deck_landing/ros/message_checks.h"
#include "deck_landing/ros/safe_time.h"

namespace deck_landing {

using ros_time::secondsBetween;

namespace {
std::string join(const std::vector<std::string>& items) {
  std::ostringstream out;
  for (size_t i = 0; i < items.size(); ++i)
    out << (i ? ", " : "") << items[i];
  return out.str();
}

ros::Time stampOr(const ros::Time& stamp, const ros::Time& fallback) {
  return stamp.isZero() ? fallback : stamp;
}
}  // namespace

params::FieldList fieldList(MissionRosParams& r) {
  using params::Bounds;
  using params::real;
  return {
      params::text("approach_controller", r.approach_controller,
                   "the approach's FlightController plugin"),
      params::text("landing_controller", r.landing_controller,
                   "the hover's and landing's FlightController plugin"),
      params::boolean("auto_start", r.auto_start, "start the mission at once"),
      params::boolean("camera_switching", r.camera_switching, "select the phase's camera"),
      real("status_rate_hz", r.status_rate_hz, "Hz", Bounds::positive(), "mission_status rate"),
      real("watchdog_rate_hz", r.watchdog_rate_hz, "Hz", Bounds::positive(), "watchdog rate"),
      real("max_clock_lead_s", r.max_clock_lead_s, "s", Bounds::positive(),
           "stamps ahead of the clock by more are from the future"),
  };
}

mission::MissionParams loadMissionParams(const ros::NodeHandle& nh, MissionRosParams* wrapper) {
  mission::MissionParams p;
  const params::FieldList core = mission::fieldList(p);
  const params::FieldList own = fieldList(*wrapper);
  // The controllers' namespaces: each controller checks its own keys.
  field_loading::loadFields(nh, "mission", {&core, &own}, {"approach", "landing"});
  std::string why;
  if (!p.isValid(&why))  // the checks that relate fields
    field_loading::failOnProblem(nh, "mission", why);
  return p;
}

MissionRos::MissionRos(ros::NodeHandle nh, ros::NodeHandle private_nh)
    : nh_(nh),
      private_nh_(private_nh),
      loader_("deck_landing", "deck_landing::FlightController"),
      machine_(loadMissionParams(private_nh, &wrapper_params_)),
      guard_("mission") {
  approach_ =
      loadController("approach_controller", wrapper_params_.approach_controller, "approach");
  landing_ = loadController("landing_controller", wrapper_params_.landing_controller, "landing");
  auto_start_ = wrapper_params_.auto_start;
  const mission::MissionParams& p = machine_.params();
  ROS_INFO(
      "mission: approach %s, landing %s; search at %.2f m, hover at %.2f m, commit at "
      "%.2f m, %d go-around(s) then %s; auto_start %s; camera switching %s",
      wrapper_params_.approach_controller.c_str(), wrapper_params_.landing_controller.c_str(),
      p.search_altitude_m, p.hover_altitude_m, p.commit_height_m, p.max_go_arounds,
      p.safe_end == mission::SafeEnd::kHover ? "hover" : "land in place",
      auto_start_ ? "on" : "off", wrapper_params_.camera_switching ? "on" : "off");

  // Deep queues: a lockstep run outpaces a subscriber over TCP (a trial's recorder, rosbag), and a
  // publisher drops what such a subscriber has not read yet.
  cmd_pub_ = nh_.advertise<AttitudeCommand>("cmd", 2000);
  takeoff_pub_ = nh_.advertise<std_msgs::Empty>("takeoff", 1);
  land_pub_ = nh_.advertise<std_msgs::Empty>("land", 1);
  status_pub_ = nh_.advertise<MissionStatus>("mission_status", 2000, true);
  if (wrapper_params_.camera_switching)
    camera_pub_ = nh_.advertise<CameraChannel>("camera_channel", 1, true);
  phase_marker_pub_ = private_nh_.advertise<visualization_msgs::Marker>("phase_marker", 1);
  rejected_pub_ = private_nh_.advertise<std_msgs::UInt64>("rejected_estimates", 1, true);
  rejected_flow_pub_ = private_nh_.advertise<std_msgs::UInt64>("rejected_flow", 1, true);
  exceptions_pub_ = private_nh_.advertise<std_msgs::UInt64>("callback_exceptions", 1, true);
  setpoint_pub_ = private_nh_.advertise<geometry_msgs::PointStamped>("altitude_setpoint", 2000);
  // Every callback runs inside guard_: an exception is counted and reported, never the end of
  // the nodelet manager.
  start_srv_ = private_nh_.advertiseService(
      "start", &MissionRos::guardedService<&MissionRos::onStart>, this);
  abort_srv_ = private_nh_.advertiseService(
      "abort", &MissionRos::guardedService<&MissionRos::onAbort>, this);
  reset_srv_ = private_nh_.advertiseService(
      "reset", &MissionRos::guardedService<&MissionRos::onReset>, this);
  const auto countException = [this] { publishExceptionCount(); };
  estimate_sub_ = subscribeGuarded(nh_, guard_, "state_estimate", 10, &MissionRos::onEstimate, this,
                                   ros::TransportHints(), countException);
  leds_sub_ = subscribeGuarded(nh_, guard_, "led_detection", 10, &MissionRos::onLeds, this,
                               ros::TransportHints(), countException);
  h_sub_ = subscribeGuarded(nh_, guard_, "h_detection", 10, &MissionRos::onH, this,
                            ros::TransportHints(), countException);
  flow_sub_ = subscribeGuarded(nh_, guard_, "flow_velocity", 10, &MissionRos::onFlow, this,
                               ros::TransportHints(), countException);
  watchdog_timer_ = nh_.createTimer(
      ros::Duration(1.0 / wrapper_params_.watchdog_rate_hz),
      [this](const ros::TimerEvent& e) { guarded("watchdog", [&] { onWatchdog(e); }); });
  status_timer_ = nh_.createTimer(
      ros::Duration(1.0 / wrapper_params_.status_rate_hz),
      [this](const ros::TimerEvent& e) { guarded("status timer", [&] { onStatusTimer(e); }); });
  publishExceptionCount();
  last_step_time_ = ros::Time::now();
  publishCamera(last_step_time_);
  publishStatus(last_step_time_);
}

pluginlib::UniquePtr<FlightController> MissionRos::loadController(const std::string& type_param,
                                                                  const std::string& type,
                                                                  const std::string& name) {
  pluginlib::UniquePtr<FlightController> controller;
  try {
    controller = loader_.createUniqueInstance(type);
  } catch (const pluginlib::PluginlibException& error) {
    throw std::invalid_argument(
        "parameter " + private_nh_.resolveName(type_param) + ": cannot load the controller '" +
        type + "' (declared: " + join(loader_.getDeclaredClasses()) + "): " + error.what());
  }
  controller->initialize(name, private_nh_);
  return controller;
}

template <typename Callback>
void MissionRos::guarded(const char* where, Callback&& callback) {
  if (!guard_.run(where, callback))
    publishExceptionCount();
}

template <bool (MissionRos::*Handler)(std_srvs::Trigger::Request&, std_srvs::Trigger::Response&)>
bool MissionRos::guardedService(std_srvs::Trigger::Request& request,
                                std_srvs::Trigger::Response& response) {
  bool handled = false;
  guarded("service", [&] { handled = (this->*Handler)(request, response); });
  return handled;
}

void MissionRos::publishExceptionCount() {
  std_msgs::UInt64 count;
  count.data = guard_.count();
  exceptions_pub_.publish(count);
}

bool MissionRos::estimateStale(const ros::Time& now) const {
  return !has_estimate_ || secondsBetween(now, estimate_stamp_) > machine_.params().stale_timeout_s;
}

void MissionRos::rejectEstimate(const char* why, const ros::Time& now) {
  ++rejected_count_;
  std_msgs::UInt64 count;
  count.data = rejected_count_;
  rejected_pub_.publish(count);
  ROS_WARN_THROTTLE(1.0, "mission: rejected a state estimate (%s): hover command (%lu so far)", why,
                    static_cast<unsigned long>(rejected_count_));
  // Stamped at this node's clock: a hostile stamp never reaches a command.
  publishHover(now);
}

void MissionRos::onEstimate(const StateEstimate::ConstPtr& estimate) {
  const ros::Time now = ros::Time::now();
  const ros::Time stamp = stampOr(estimate->header.stamp, now);
  std::string why;
  if (!ros_checks::allFinite(*estimate)) {
    rejectEstimate("a NaN or inf field", now);
    return;
  }
  if (!ros_checks::plausible(*estimate, ros_checks::EstimateBounds(), &why)) {
    rejectEstimate(why.c_str(), now);
    return;
  }
  // The estimate's stamp drives the steps (below); one from the future would freeze them there.
  if (ros_time::checkStamp(stamp, now, wrapper_params_.max_clock_lead_s, INFINITY) ==
      ros_time::StampCheck::kFromFuture) {
    rejectEstimate("stamped ahead of this node's clock", now);
    return;
  }
  estimate_ = *estimate;
  estimate_stamp_ = stamp;
  has_estimate_ = true;
  // Step at the estimate's own time (never backward): the clock of this process follows /clock
  // on a thread of its own, so its reading here would make the transitions of a lockstep run
  // depend on thread timing.
  const ros::Time step_time = std::max(stamp, last_step_time_);
  if (auto_start_ && machine_.phase() == mission::Phase::kIdle) {
    auto_start_ = false;  // once: a reset mission waits for ~start
    machine_.requestStart(step_time.toSec());
  }
  step(step_time, true, stamp);
}

bool MissionRos::detectionStampUsable(const ros::Time& stamp, const ros::Time& now) {
  if (ros_time::checkStamp(stamp, now, wrapper_params_.max_clock_lead_s, INFINITY) !=
      ros_time::StampCheck::kFromFuture)
    return true;
  ++rejected_detections_;
  ROS_WARN_THROTTLE(1.0, "mission: ignored a detection stamped %.3f s ahead (%lu so far)",
                    secondsBetween(stamp, now), static_cast<unsigned long>(rejected_detections_));
  return false;
}

void MissionRos::onLeds(const LedDetection::ConstPtr& detection) {
  const ros::Time now = ros::Time::now();
  if (!detectionStampUsable(detection->header.stamp, now))
    return;
  leds_.stamp_s = stampOr(detection->header.stamp, now).toSec();
  leds_.found = detection->found && std::isfinite(detection->u) && std::isfinite(detection->v);
  if (leds_.found)
    led_u_px_ = detection->u;
}

void MissionRos::onH(const HSignDetection::ConstPtr& detection) {
  const ros::Time now = ros::Time::now();
  if (!detectionStampUsable(detection->header.stamp, now))
    return;
  h_.stamp_s = stampOr(detection->header.stamp, now).toSec();
  h_.found = detection->found && std::isfinite(detection->u) && std::isfinite(detection->v);
}

void MissionRos::onFlow(const geometry_msgs::TwistStamped::ConstPtr& flow) {
  const ros::Time now = ros::Time::now();
  // Faster than any AR.Drone flies: a wrong message, not a velocity [m/s].
  constexpr double kMaxPlausibleSpeedMps = 20.0;
  const double forward = flow->twist.linear.x;
  const double right = flow->twist.linear.y;
  if (!std::isfinite(forward) || !std::isfinite(right) ||
      std::hypot(forward, right) > kMaxPlausibleSpeedMps ||
      ros_time::checkStamp(flow->header.stamp, now, wrapper_params_.max_clock_lead_s, INFINITY) ==
          ros_time::StampCheck::kFromFuture) {
    ++rejected_flow_;
    std_msgs::UInt64 count;
    count.data = rejected_flow_;
    rejected_flow_pub_.publish(count);
    ROS_WARN_THROTTLE(1.0,
                      "mission: ignored a flow velocity (NaN, inf, faster than %.0f m/s or "
                      "stamped ahead; %lu so far)",
                      kMaxPlausibleSpeedMps, static_cast<unsigned long>(rejected_flow_));
    return;
  }
  flow_.stamp_s = stampOr(flow->header.stamp, now).toSec();
  flow_.forward_mps = forward;
  flow_.right_mps = right;
}

void MissionRos::onWatchdog(const ros::TimerEvent&) {
  const ros::Time now = ros::Time::now();
  const mission::Phase phase = machine_.phase();
  if (phase == mission::Phase::kIdle || phase == mission::Phase::kLanded)
    return;
  // Estimates drive the mission; without them the watchdog steps it (hover command, timeouts).
  if (estimateStale(now))
    step(now, false, now);
}

void MissionRos::onStatusTimer(const ros::TimerEvent&) {
  publishStatus(ros::Time::now());
}

mission::MissionInput MissionRos::makeInput(const ros::Time& now) const {
  mission::MissionInput in;
  in.time_s = now.toSec();
  if (has_estimate_) {
    in.estimate.stamp_s = estimate_stamp_.toSec();
    in.estimate.altitude_valid = estimate_.altitude_valid;
    in.estimate.altitude_m = estimate_.z_l;
    in.estimate.approach_valid = estimate_.approach_valid;
    in.estimate.position_valid = estimate_.position_valid;
    in.estimate.horizontal_offset_m = std::hypot(estimate_.x_l, estimate_.y_l);
    in.estimate.attitude_valid = estimate_.attitude_valid;
    in.estimate.approach_stage = estimate_.stage == StateEstimate::STAGE_APPROACH;
    in.estimate.approach_distance_m = estimate_.approach_distance;
    in.estimate.approach_heading_rad = estimate_.approach_heading;
    in.estimate.relative_velocity_north_mps = estimate_.vx_l;
    in.estimate.relative_velocity_east_mps = estimate_.vy_l;
    in.estimate.roll_rad = estimate_.roll;
    in.estimate.pitch_rad = estimate_.pitch;
    in.estimate.yaw_rad = estimate_.yaw;
  }
  in.leds = leds_;
  in.h = h_;
  in.flow = flow_;
  return in;
}

namespace {
AttitudeCommand toMessage(const control::AttitudeSetpoint& setpoint, const ros::Time& stamp) {
  AttitudeCommand cmd;
  cmd.header.stamp = stamp;
  cmd.header.frame_id = "B";
  cmd.roll = setpoint.roll_rad;
  cmd.pitch = setpoint.pitch_rad;
  cmd.yaw_rate = setpoint.yaw_rate_radps;
  cmd.vertical_speed = setpoint.vertical_speed_mps;
  return cmd;
}

control::AttitudeSetpoint fromMessage(const AttitudeCommand& cmd) {
  control::AttitudeSetpoint setpoint;
  setpoint.roll_rad = cmd.roll;
  setpoint.pitch_rad = cmd.pitch;
  setpoint.yaw_rate_radps = cmd.yaw_rate;
  setpoint.vertical_speed_mps = cmd.vertical_speed;
  return setpoint;
}
}  // namespace

// The approach or landing plugin's command for this step, within the platform's limits, with its
// altitude setpoint (for the setpoint topic) and whether it reports its stage done.
AttitudeCommand MissionRos::controllerCommand(const mission::MissionOutput& out,
                                              const ros::Time& now, const ros::Time& cmd_stamp,
                                              double* altitude_setpoint_m, bool* finished) {
  FlightController& controller =
      out.source == mission::CommandSource::kApproach ? *approach_ : *landing_;
  ros::Duration dt(0.0);
  if (out.reset_controller || out.source != last_source_) {
    // Engaged afresh (or resumed after a hover command): no stale integral, no dt across a gap.
    controller.reset();
  } else if (cmd_stamp > last_control_stamp_) {
    // Estimates are stale beyond stale_timeout_s: a longer step is a gap, not a dt.
    dt.fromSec(std::min(secondsBetween(cmd_stamp, last_control_stamp_), 1.0));
  }
  ControlTarget target;
  target.descend = out.descend;
  target.hover_altitude_m = out.hover_altitude_m;
  target.commit_height_m = out.commit_height_m;
  target.leds_found =
      leds_.found && now.toSec() - leds_.stamp_s <= machine_.params().detection_timeout_s;
  target.led_u_px = led_u_px_;
  AttitudeCommand cmd = controller.update(cmd_stamp, dt, estimate_, target);
  // The platform's limits bound whatever the plugin asks for.
  // On top of the lean the last velocity hold settled on against the wind and of the lean that
  // keeps pace with the deck (state_machine.h).
  control::AttitudeSetpoint asked = fromMessage(cmd);
  const control::AttitudeSetpoint wind = machine_.windFeedforward();
  const control::AttitudeSetpoint deck = machine_.deckFeedforward();
  asked.roll_rad += wind.roll_rad + deck.roll_rad;
  asked.pitch_rad += wind.pitch_rad + deck.pitch_rad;
  const control::AttitudeSetpoint bounded = control::saturate(asked, machine_.params().limits);
  if (bounded.roll_rad != asked.roll_rad || bounded.pitch_rad != asked.pitch_rad ||
      bounded.yaw_rate_radps != asked.yaw_rate_radps ||
      bounded.vertical_speed_mps != asked.vertical_speed_mps) {
    ROS_WARN_THROTTLE(5.0, "mission: the %s controller's command exceeded the limits; saturated",
                      controller.name().c_str());
  }
  const std_msgs::Header header = cmd.header;
  cmd = toMessage(bounded, header.stamp);
  cmd.header = header;
  last_control_stamp_ = cmd_stamp;
  *finished = controller.status().finished;
  *altitude_setpoint_m = controller.status().altitude_setpoint_m;
  return cmd;
}

void MissionRos::step(const ros::Time& now, bool publish_cmd, const ros::Time& cmd_stamp) {
  const mission::MissionInput in = makeInput(now);
  const mission::MissionOutput out = machine_.step(in);
  last_step_time_ = now;
  if (out.send_takeoff)
    takeoff_pub_.publish(boost::make_shared<std_msgs::Empty>());
  if (out.send_land)
    land_pub_.publish(boost::make_shared<std_msgs::Empty>());

  double altitude_setpoint_m = out.altitude_target_m;
  bool finished = false;
  const AttitudeCommand cmd =
      out.source == mission::CommandSource::kMission
          ? toMessage(out.command, cmd_stamp)
          : controllerCommand(out, now, cmd_stamp, &altitude_setpoint_m, &finished);
  last_source_ = out.source;
  // The controller's report acts now (the camera switch below goes out with this step).
  const bool finished_changed = finished && machine_.controllerFinished(out.source, in);
  if (out.estimate_stale) {
    ROS_WARN_THROTTLE(1.0, "mission: state estimate stale (older than %.2f s): hover command",
                      machine_.params().stale_timeout_s);
  }
  // The switch first: a lockstep simulator takes it before the command that answers its tick.
  // Both go out as shared pointers, delivered in this process at once and in order (a message
  // published by value waits in the poll thread's queue, where another topic's can overtake it).
  publishCamera(cmd_stamp);
  if (publish_cmd || out.estimate_stale)
    cmd_pub_.publish(boost::make_shared<AttitudeCommand>(cmd));
  if (publish_cmd && std::isfinite(altitude_setpoint_m) && setpoint_pub_.getNumSubscribers() > 0) {
    geometry_msgs::PointStamped setpoint;  // lazy: for plots of altitude against its reference
    setpoint.header.stamp = cmd_stamp;
    setpoint.header.frame_id = "L";
    setpoint.point.z = altitude_setpoint_m;
    setpoint_pub_.publish(setpoint);
  }

  if (out.changed) {
    ROS_INFO("mission: %s (%s), go-arounds %u", mission::phaseName(out.phase), out.reason.c_str(),
             out.go_arounds);
  }
  last_output_ = out;
  if (finished_changed) {
    ROS_INFO("mission: %s (%s), go-arounds %u", mission::phaseName(machine_.phase()),
             machine_.reason().c_str(), machine_.goArounds());
  }
  if (out.changed || finished_changed)
    publishStatus(now);
}

void MissionRos::publishHover(const ros::Time& stamp) {
  AttitudeCommand cmd;  // zero attitude and vertical speed: the inner loops hold
  cmd.header.stamp = stamp;
  cmd.header.frame_id = "B";
  cmd_pub_.publish(boost::make_shared<AttitudeCommand>(cmd));
}

void MissionRos::publishCamera(const ros::Time& stamp) {
  if (!wrapper_params_.camera_switching ||
      (camera_published_ && machine_.camera() == published_camera_))
    return;
  CameraChannel channel;
  channel.header.stamp = stamp;
  channel.channel = static_cast<std::uint8_t>(machine_.camera());
  camera_pub_.publish(boost::make_shared<CameraChannel>(channel));
  camera_published_ = true;
  published_camera_ = machine_.camera();
  ROS_INFO("mission: looking through the %s camera", mission::cameraName(published_camera_));
}

void MissionRos::publishStatus(const ros::Time& now) {
  MissionStatus status;
  status.header.stamp = now;
  status.phase = static_cast<std::uint8_t>(machine_.phase());
  status.phase_name = mission::phaseName(machine_.phase());
  status.time_in_phase =
      last_output_.phase == machine_.phase()
          ? last_output_.time_in_phase_s + std::max(secondsBetween(now, last_step_time_), 0.0)
          : 0.0;
  switch (last_output_.source) {
    case mission::CommandSource::kApproach:
      status.active_controller = wrapper_params_.approach_controller;
      break;
    case mission::CommandSource::kLanding:
      status.active_controller = wrapper_params_.landing_controller;
      break;
    default:
      break;
  }
  if (last_output_.phase != machine_.phase())
    status.active_controller.clear();
  status.reason = machine_.reason();
  status.go_arounds = machine_.goArounds();
  status_pub_.publish(status);

  if (phase_marker_pub_.getNumSubscribers() > 0) {
    // For rviz: the phase as text 30 cm above the drone (z of L points down).
    visualization_msgs::Marker marker;
    marker.header.stamp = now;
    marker.header.frame_id = "L";
    marker.ns = "mission_phase";
    marker.type = visualization_msgs::Marker::TEXT_VIEW_FACING;
    marker.action = visualization_msgs::Marker::ADD;
    marker.pose.position.z = -0.3;
    marker.pose.orientation.w = 1.0;
    marker.scale.z = 0.15;
    marker.color.r = marker.color.g = 1.0;
    marker.color.b = 0.3;
    marker.color.a = 1.0;
    marker.text = status.phase_name + (status.reason.empty() ? "" : " (" + status.reason + ")");
    phase_marker_pub_.publish(marker);
  }
}

bool MissionRos::onStart(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& response) {
  const ros::Time now = ros::Time::now();
  std::string why;
  response.success = machine_.requestStart(now.toSec(), &why);
  response.message = response.success ? "mission started" : why;
  step(now, false, now);
  return true;
}

bool MissionRos::onAbort(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& response) {
  const ros::Time now = ros::Time::now();
  std::string why;
  response.success = machine_.requestAbort(now.toSec(), &why);
  response.message = response.success ? "mission aborted: hovering" : why;
  step(now, false, now);
  return true;
}

bool MissionRos::onReset(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& response) {
  const ros::Time now = ros::Time::now();
  machine_.requestReset(now.toSec());
  approach_->reset();
  landing_->reset();
  response.success = true;
  response.message = "mission reset: idle";
  step(now, false, now);
  return true;
}

}  // namespace deck_landing
