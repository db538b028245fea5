#include "deck_sim/ros/simulator.h"

#include <algorithm>
#include <iterator>

#include <boost/make_shared.hpp>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <numeric>
#include <stdexcept>

#include <geometry_msgs/PointStamped.h>
#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/TransformStamped.h>
#include <geometry_msgs/TwistStamped.h>
#include <nav_msgs/Odometry.h>
#include <nodelet/NodeletLoad.h>
#include <nodelet/NodeletUnload.h>
#include <rosgraph_msgs/Clock.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/Range.h>
#include <sensor_msgs/image_encodings.h>
#include <std_msgs/Header.h>
#include <std_msgs/String.h>
#include <std_msgs/UInt64.h>

#include <ros/topic_manager.h>

#include "deck_landing/ros/camera_info.h"
#include "deck_landing/ros/field_loading_ros.h"
#include "deck_landing/ros/message_checks.h"

namespace deck_sim {

namespace {

geometry_msgs::Quaternion toMsg(const Eigen::Quaterniond& q) {
  geometry_msgs::Quaternion m;
  m.w = q.w();
  m.x = q.x();
  m.y = q.y();
  m.z = q.z();
  return m;
}

geometry_msgs::Transform toTransform(const Eigen::Isometry3d& pose) {
  geometry_msgs::Transform t;
  t.translation.x = pose.translation().x();
  t.translation.y = pose.translation().y();
  t.translation.z = pose.translation().z();
  t.rotation = toMsg(Eigen::Quaterniond(pose.linear()));
  return t;
}

geometry_msgs::Pose toPose(const Eigen::Isometry3d& pose) {
  geometry_msgs::Pose p;
  p.position.x = pose.translation().x();
  p.position.y = pose.translation().y();
  p.position.z = pose.translation().z();
  p.orientation = toMsg(Eigen::Quaterniond(pose.linear()));
  return p;
}

// Publisher queues of the topics a slow subscriber over TCP may read.
constexpr std::uint32_t kTcpQueue = 2000;

// The topics ~hold_until_subscribed may name.
const char* const kHoldableTopics[] = {"imu",
                                       "sonar",
                                       "ground_truth/drone",
                                       "ground_truth/deck",
                                       "front_camera/camera_info",
                                       "bottom_camera/camera_info"};

}  // namespace

namespace dp = deck_landing::params;

dp::FieldList fieldList(SimulatorRosParams& p) {
  const auto frame = [](const char* name, std::string& value) {
    return dp::text(name, value, "a tf frame the simulator publishes");
  };
  return {
      dp::integer("seed", p.seed, "-", dp::Bounds::finite(),
                  "overrides the scenario's seed when >= 0"),
      dp::choice<std::string>("mode", p.mode, {{"lockstep", "lockstep"}, {"paced", "paced"}},
                              "lockstep: one control period per answered tick; paced: real time"),
      dp::real("real_time_factor", p.real_time_factor, "-", dp::Bounds::aboveUpTo(0.0, 1000.0),
               "paced mode: simulated seconds per wall second"),
      dp::real("lockstep_timeout_s", p.lockstep_timeout_s, "s", dp::Bounds::positive(),
               "lockstep: step on after this much wall time without an answering cmd"),
      dp::real("frameless_rate_factor", p.frameless_rate_factor, "-",
               dp::Bounds::aboveUpTo(0.0, 1000.0),
               "lockstep without camera frames: simulated seconds per wall second"),
      dp::boolean("hold_until_connected", p.hold_until_connected,
                  "lockstep: hold the clock until cmd, the cameras, IMU and sonar connect"),
      dp::integer("opencv_threads", p.opencv_threads, "-", dp::Bounds::finite(),
                  "cv::setNumThreads for the process; <= 0: OpenCV's default"),
      dp::choice<std::string>("camera_channel", p.camera_channel,
                              {{"both", "both"}, {"front", "front"}, {"bottom", "bottom"}},
                              "video channel until camera_channel selects one"),
      dp::real("duration_s", p.duration_s, "s", dp::Bounds::nonNegative(),
               "stop stepping after this much simulated time; 0 runs forever"),
      frame("inertial_frame", p.inertial_frame),
      frame("body_truth_frame", p.body_truth_frame),
      frame("body_frame", p.body_frame),
      frame("deck_frame", p.deck_frame),
      frame("front_camera_frame", p.front_camera_frame),
      frame("bottom_camera_frame", p.bottom_camera_frame),
      frame("sonar_frame", p.sonar_frame),
      dp::boolean("body_from_truth", p.body_from_truth,
                  "also publish tf B_truth -> B (identity): only when no estimator publishes B"),
  };
}

SimulatorRos::SimulatorRos(ros::NodeHandle nh, ros::NodeHandle private_nh)
    : nh_(nh), private_nh_(private_nh), it_(nh) {
  std::string scenario_path;
  const Scenario scenario = loadParams(&scenario_path);
  handshake_ = std::make_unique<LockstepHandshake>(lockstep_timeout_s_);
  sim_ = std::make_unique<Simulation>(scenario);
  const int dividers[] = {
      sim_->stepsPerCameraFrame(),
      static_cast<int>(std::lround(scenario.physics_rate_hz / scenario.imu.rate_hz)),
      static_cast<int>(std::lround(scenario.physics_rate_hz / scenario.sonar.rate_hz))};
  chunk_steps_ = std::gcd(std::gcd(dividers[0], dividers[1]), dividers[2]);
  ROS_INFO(
      "simulator: scenario '%s', seed %llu, deck %s, %s mode%s; drone starts at (%.2f, %.2f, %.2f) "
      "m, "
      "yaw %.3f rad, %s",
      scenario_path.empty() ? "<defaults>" : scenario_path.c_str(),
      static_cast<unsigned long long>(scenario.seed), deckModelName(scenario.deck.model),
      lockstep_ ? "lockstep" : "paced",
      lockstep_ ? "" : (" x" + std::to_string(real_time_factor_)).c_str(),
      sim_->start().position_m.x(), sim_->start().position_m.y(), sim_->start().position_m.z(),
      sim_->start().yaw_rad, sim_->start().flying ? "flying" : "landed");
  ROS_DEBUG_STREAM("simulator: scenario in effect:\n" << scenarioToYaml(scenario));

  advertise(scenario);
  subscribe();
  publishStatic();
  std_msgs::UInt64 zero;
  rejected_pub_.publish(zero);
  timeouts_pub_.publish(zero);
  frames_rendered_pub_.publish(zero);
  rejected_channels_pub_.publish(zero);
  {
    std::lock_guard<std::mutex> lock(sim_mutex_);
    publishActiveCamera();
  }

  thread_ = std::thread(&SimulatorRos::loop, this);
}

Scenario SimulatorRos::loadParams(std::string* scenario_path) {
  SimulatorRosParams p;
  const dp::FieldList list = fieldList(p);
  // Read before anything is advertised: a start-up that throws leaves no topic behind.
  deck_landing::field_loading::loadFields(private_nh_, "simulator", {&list},
                                          {"scenario", "hold_until_subscribed"});
  XmlRpc::XmlRpcValue path;
  if (private_nh_.getParam("scenario", path)) {
    if (path.getType() != XmlRpc::XmlRpcValue::TypeString)
      throw std::invalid_argument("simulator: parameter ~scenario must be a string (a path)");
    *scenario_path = static_cast<std::string>(path);
  }
  loadHoldTopics();
  lockstep_ = p.mode == "lockstep";
  real_time_factor_ = p.real_time_factor;
  lockstep_timeout_s_ = p.lockstep_timeout_s;
  frameless_rate_factor_ = p.frameless_rate_factor;
  hold_until_connected_ = p.hold_until_connected;
  duration_s_ = p.duration_s;
  inertial_frame_ = p.inertial_frame;
  body_truth_frame_ = p.body_truth_frame;
  body_frame_ = p.body_frame;
  deck_frame_ = p.deck_frame;
  front_optical_frame_ = p.front_camera_frame;
  bottom_optical_frame_ = p.bottom_camera_frame;
  sonar_frame_ = p.sonar_frame;
  body_from_truth_ = p.body_from_truth;
  stream_front_ = p.camera_channel != "bottom";
  stream_bottom_ = p.camera_channel != "front";
  // OpenCV's threads, for the whole process: the simulator renders on a thread of its own beside
  // the detectors (rendering ahead), and OpenCV's pool splitting each warp and blur over the cores
  // as well only made the threads spin against each other (measured: loop_rtf 28 with the pool,
  // 31 without; two campaign trials side by side, 2.9 s against 2.65 s each).
  if (p.opencv_threads > 0)
    cv::setNumThreads(p.opencv_threads);

  Scenario scenario;
  if (!scenario_path->empty())
    scenario = loadScenario(*scenario_path);  // ScenarioError (std::invalid_argument) names the key
  if (p.seed >= 0)
    scenario.seed = static_cast<std::uint64_t>(p.seed);
  return scenario;
}

void SimulatorRos::loadHoldTopics() {
  // More of this node's topics that must have a subscriber before the clock runs (a recorder's).
  XmlRpc::XmlRpcValue extra;
  if (!private_nh_.getParam("hold_until_subscribed", extra))
    return;
  const std::string bad =
      "parameter ~hold_until_subscribed must be a list of topic names this node publishes";
  if (extra.getType() != XmlRpc::XmlRpcValue::TypeArray)
    throw std::invalid_argument(bad);
  for (int i = 0; i < extra.size(); ++i) {
    if (extra[i].getType() != XmlRpc::XmlRpcValue::TypeString)
      throw std::invalid_argument(bad);
    const std::string topic = static_cast<std::string>(extra[i]);
    const auto known = std::find(std::begin(kHoldableTopics), std::end(kHoldableTopics), topic);
    if (known == std::end(kHoldableTopics)) {
      std::string names;
      for (const char* name : kHoldableTopics)
        names += (names.empty() ? "" : ", ") + std::string(name);
      throw std::invalid_argument("parameter ~hold_until_subscribed: '" + topic +
                                  "' is not one of " + names);
    }
    hold_topics_.push_back(static_cast<std::size_t>(known - std::begin(kHoldableTopics)));
  }
}

void SimulatorRos::advertise(const Scenario& scenario) {
  front_image_pub_ = it_.advertise("front_camera/image_raw", 2);
  bottom_image_pub_ = it_.advertise("bottom_camera/image_raw", 2);
  front_info_pub_ = nh_.advertise<sensor_msgs::CameraInfo>("front_camera/camera_info", 2);
  bottom_info_pub_ = nh_.advertise<sensor_msgs::CameraInfo>("bottom_camera/camera_info", 2);
  front_info_ =
      deck_landing::camera_info::toCameraInfo(scenario.front_camera_model, front_optical_frame_);
  bottom_info_ =
      deck_landing::camera_info::toCameraInfo(scenario.bottom_camera_model, bottom_optical_frame_);
  frames_rendered_pub_ = private_nh_.advertise<std_msgs::UInt64>("frames_rendered", 1, true);
  // Deep queues: in lockstep the simulator outpaces a subscriber over TCP (a trial's Python
  // recorder, rosbag) by far, and a publisher drops what such a subscriber has not read yet (seen:
  // 7 simulated seconds of a trial's rows gone). In this process messages are handed over at once.
  imu_pub_ = nh_.advertise<sensor_msgs::Imu>("imu", kTcpQueue);
  sonar_pub_ = nh_.advertise<sensor_msgs::Range>("sonar", kTcpQueue);
  flow_pub_ = nh_.advertise<geometry_msgs::TwistStamped>("flow_velocity", kTcpQueue);
  odom_pub_ = nh_.advertise<nav_msgs::Odometry>("ground_truth/drone", kTcpQueue);
  deck_pub_ = nh_.advertise<geometry_msgs::PoseStamped>("ground_truth/deck", kTcpQueue);
  clock_pub_ = nh_.advertise<rosgraph_msgs::Clock>("/clock", 10);
  rejected_pub_ = private_nh_.advertise<std_msgs::UInt64>("rejected_commands", 1, true);
  mode_pub_ = private_nh_.advertise<std_msgs::String>("flight_mode", 1, true);
  contact_pub_ = private_nh_.advertise<std_msgs::Header>("contact", 20, true);
  land_requests_pub_ = private_nh_.advertise<geometry_msgs::PointStamped>("land_requests", 20);
  timeouts_pub_ = private_nh_.advertise<std_msgs::UInt64>("lockstep_timeouts", 1, true);
  active_camera_pub_ = private_nh_.advertise<std_msgs::String>("active_camera", 1, true);
  rejected_channels_pub_ =
      private_nh_.advertise<std_msgs::UInt64>("rejected_camera_channels", 1, true);
  // In the order of kHoldableTopics.
  const ros::Publisher* const holdable[] = {&imu_pub_,  &sonar_pub_,      &odom_pub_,
                                            &deck_pub_, &front_info_pub_, &bottom_info_pub_};
  static_assert(std::size(holdable) == std::size(kHoldableTopics), "one publisher per name");
  for (const std::size_t index : hold_topics_)
    hold_publishers_.push_back(holdable[index]);
}

void SimulatorRos::subscribe() {
  // Every input callback runs inside guard_: an exception is counted and logged, never the end of
  // the nodelet manager.
  cmd_sub_ = deck_landing::subscribeGuarded(nh_, guard_, "cmd", 10, &SimulatorRos::onCommand, this,
                                            ros::TransportHints().tcpNoDelay());
  takeoff_sub_ =
      deck_landing::subscribeGuarded(nh_, guard_, "takeoff", 5, &SimulatorRos::onTakeoff, this);
  land_sub_ = deck_landing::subscribeGuarded(nh_, guard_, "land", 5, &SimulatorRos::onLand, this);
  reset_sub_ =
      deck_landing::subscribeGuarded(nh_, guard_, "reset", 5, &SimulatorRos::onReset, this);
  // On the same (single-threaded) queue as cmd: a switch published before a command is in effect
  // when that command answers the tick, so a lockstep run does not depend on thread timing.
  channel_sub_ = deck_landing::subscribeGuarded(nh_, guard_, "camera_channel", 5,
                                                &SimulatorRos::onCameraChannel, this);
}

SimulatorRos::~SimulatorRos() {
  stop_ = true;
  if (handshake_)
    handshake_->stop();
  if (thread_.joinable())
    thread_.join();
}

void SimulatorRos::publishStatic() {
  std::vector<geometry_msgs::TransformStamped> transforms;
  const CameraView front =
      frontCameraView(sim_->scenario().front_camera_model, Eigen::Isometry3d::Identity(),
                      sim_->scenario().front_camera_lens_in_body_m);
  const CameraView bottom =
      bottomCameraView(sim_->scenario().bottom_camera_model, Eigen::Isometry3d::Identity());
  Eigen::Isometry3d sonar = Eigen::Isometry3d::Identity();
  // sensor_msgs/Range measures along x of its frame: the sonar's x is z_B.
  sonar.linear() = Eigen::AngleAxisd(-M_PI_2, Eigen::Vector3d::UnitY()).toRotationMatrix();
  const std::pair<std::string, Eigen::Isometry3d> children[] = {
      {front_optical_frame_, front.optical_in_n},
      {bottom_optical_frame_, bottom.optical_in_n},
      {sonar_frame_, sonar}};
  for (const auto& child : children) {
    geometry_msgs::TransformStamped t;
    t.header.frame_id = body_frame_;
    t.child_frame_id = child.first;
    t.transform = toTransform(child.second);
    transforms.push_back(t);
  }
  static_tf_.sendTransform(transforms);
}

void SimulatorRos::onCommand(const deck_landing::AttitudeCommand::ConstPtr& msg) {
  AttitudeSetpoint sp;
  sp.roll_rad = msg->roll;
  sp.pitch_rad = msg->pitch;
  sp.yaw_rate_radps = msg->yaw_rate;
  sp.vertical_speed_mps = msg->vertical_speed;
  CommandResult result;
  {
    std::lock_guard<std::mutex> lock(sim_mutex_);
    result = sim_->command(sp);
  }
  if (result == CommandResult::kRejected) {
    ++rejected_commands_;
    std_msgs::UInt64 count;
    count.data = rejected_commands_;
    rejected_pub_.publish(count);
    ROS_WARN_THROTTLE(
        1.0,
        "simulator: ignored a command with a NaN or inf channel (%llu so far); the drone "
        "hovers",
        static_cast<unsigned long long>(rejected_commands_));
  } else if (result == CommandResult::kClamped) {
    ++clamped_commands_;
    ROS_WARN_THROTTLE(
        1.0,
        "simulator: command (roll %.3f, pitch %.3f, yaw rate %.3f, vz %.3f) clamped to the "
        "drone's limits (%llu so far)",
        msg->roll, msg->pitch, msg->yaw_rate, msg->vertical_speed,
        static_cast<unsigned long long>(clamped_commands_));
  }
  // Lockstep: a command (valid or not) stamped at or after the last tick (or unstamped, 0)
  // answers it.
  handshake_->answer(msg->header.stamp.toSec());
}

void SimulatorRos::onTakeoff(const std_msgs::Empty::ConstPtr&) {
  std::lock_guard<std::mutex> lock(sim_mutex_);
  if (!sim_->takeoff()) {
    const FlightMode mode = sim_->flightMode();
    // The mission repeats takeoff until it sees the drone airborne: one that comes while the drone
    // is already taking off or flying is satisfied, not refused.
    if (mode == FlightMode::kTakingOff || mode == FlightMode::kFlying) {
      ROS_DEBUG_THROTTLE(1.0, "simulator: takeoff repeated in mode '%s'", flightModeName(mode));
    } else {
      ROS_WARN_THROTTLE(1.0, "simulator: takeoff ignored in mode '%s'", flightModeName(mode));
    }
  } else {
    ROS_INFO_THROTTLE(1.0, "simulator: takeoff");  // any sender can repeat it at any rate
  }
}

void SimulatorRos::onLand(const std_msgs::Empty::ConstPtr&) {
  std::lock_guard<std::mutex> lock(sim_mutex_);
  // Where the drone truly was, relative to the H centre, when the mission asked to land: what
  // the trial recorder's safety check needs, at the simulated time of the request.
  geometry_msgs::PointStamped request;
  request.header.stamp = stampAt(sim_->timeS());
  request.header.frame_id = inertial_frame_;
  const Eigen::Vector3d offset =
      sim_->droneTruth().pose.translation() - sim_->deckTruth().pose.translation();
  request.point.x = offset.x();
  request.point.y = offset.y();
  request.point.z = offset.z();
  land_requests_pub_.publish(request);
  if (!sim_->land()) {
    const FlightMode mode = sim_->flightMode();
    // Likewise land, repeated every land_repeat_s until touchdown.
    if (mode == FlightMode::kLanding || mode == FlightMode::kLanded) {
      ROS_DEBUG_THROTTLE(1.0, "simulator: land repeated in mode '%s'", flightModeName(mode));
    } else {
      ROS_WARN_THROTTLE(1.0, "simulator: land ignored in mode '%s'", flightModeName(mode));
    }
  } else {
    ROS_INFO_THROTTLE(1.0, "simulator: land");
  }
}

void SimulatorRos::onReset(const std_msgs::Empty::ConstPtr&) {
  std::lock_guard<std::mutex> lock(sim_mutex_);
  sim_->toggleEmergency();
  ROS_WARN_THROTTLE(1.0, "simulator: reset -> %s (the mode is on ~flight_mode)",
                    flightModeName(sim_->flightMode()));
}

void SimulatorRos::onCameraChannel(const deck_landing::CameraChannel::ConstPtr& msg) {
  using deck_landing::CameraChannel;
  if (msg->channel != CameraChannel::FRONT && msg->channel != CameraChannel::BOTTOM) {
    ++rejected_channels_;
    std_msgs::UInt64 count;
    count.data = rejected_channels_;
    rejected_channels_pub_.publish(count);
    ROS_WARN_THROTTLE(1.0,
                      "simulator: camera_channel %u is neither FRONT (0) nor BOTTOM (1); ignored "
                      "(%llu so far)",
                      static_cast<unsigned>(msg->channel),
                      static_cast<unsigned long long>(rejected_channels_));
    return;
  }
  std::lock_guard<std::mutex> lock(sim_mutex_);
  const bool front = msg->channel == CameraChannel::FRONT;
  if (stream_front_ == front && stream_bottom_ == !front)
    return;
  stream_front_ = front;
  stream_bottom_ = !front;
  ROS_INFO_THROTTLE(1.0, "simulator: streaming the %s camera", front ? "front" : "bottom");
  publishActiveCamera();
}

void SimulatorRos::publishActiveCamera() {
  std_msgs::String name;
  name.data = stream_front_ && stream_bottom_ ? "both" : (stream_front_ ? "front" : "bottom");
  active_camera_pub_.publish(name);
}

void SimulatorRos::loop() {
  SensorOutputs out;
  const ros::WallTime wall_start = ros::WallTime::now();
  FlightMode last_mode = FlightMode::kEmergency;
  bool announced_done = false;
  FramelessPacing frameless;
  while (!stop_ && ros::ok()) {
    double now_s;
    {
      std::lock_guard<std::mutex> lock(sim_mutex_);
      now_s = sim_->timeS();
    }
    if (durationReached(now_s, &announced_done)) {
      ros::WallDuration(0.05).sleep();
      continue;
    }
    if (lockstep_ && hold_until_connected_ && holdForConnections()) {
      ros::WallDuration(0.01).sleep();
      continue;
    }
    if (lockstep_) {
      awaitTickAnswer();
      paceWithoutFrames(now_s, &frameless);
    } else {
      paceToWallClock(now_s, wall_start);
    }
    if (stop_)
      break;

    const StepReport step = advance(&out);
    openTick(out, step.now_s, &frameless);
    restartNodes(step.now_s);
    publish(out, step.now_s);
    publishStatus(step, &last_mode);
  }
}

bool SimulatorRos::durationReached(double now_s, bool* announced) const {
  if (!(duration_s_ > 0.0 && now_s >= duration_s_ - 1e-9))
    return false;
  if (!*announced)
    ROS_INFO("simulator: reached ~duration_s = %.1f s of simulated time", duration_s_);
  *announced = true;
  return true;
}

bool SimulatorRos::holdForConnections() {
  // The IMU and the sonar too: an estimator that connects after the clock has started misses
  // the first readings, and the run then depends on the order the nodelets were loaded in.
  if (cmd_sub_.getNumPublishers() == 0 || front_image_pub_.getNumSubscribers() == 0 ||
      bottom_image_pub_.getNumSubscribers() == 0 || imu_pub_.getNumSubscribers() == 0 ||
      sonar_pub_.getNumSubscribers() == 0 ||
      std::any_of(hold_publishers_.begin(), hold_publishers_.end(),
                  [](const ros::Publisher* p) { return p->getNumSubscribers() == 0; })) {
    ROS_INFO_THROTTLE(5.0,
                      "simulator: holding the clock until cmd, both cameras, the IMU and the "
                      "sonar connect");
    return true;
  }
  hold_until_connected_ = false;
  ROS_INFO("simulator: cmd, both cameras, the IMU and the sonar connected; the clock runs");
  return false;
}

void SimulatorRos::awaitTickAnswer() {
  // Wait for the answer to the last tick, unless nobody commands the drone.
  const bool commanded = cmd_sub_.getNumPublishers() > 0;
  if (handshake_->awaitAnswer(commanded) != LockstepHandshake::Wait::kTimedOut)
    return;
  const std::uint64_t timeouts = handshake_->timeouts();
  std_msgs::UInt64 count;
  count.data = timeouts;
  timeouts_pub_.publish(count);
  ROS_WARN_THROTTLE(5.0,
                    "simulator: no command answered the tick at %.3f s within %.2f s (wall); "
                    "stepping on (%llu timeouts)",
                    handshake_->lastTickS(), lockstep_timeout_s_,
                    static_cast<unsigned long long>(timeouts));
}

void SimulatorRos::paceToWallClock(double now_s, const ros::WallTime& wall_start) const {
  // Paced: simulated time runs at real_time_factor times the wall clock (from 0 s simulated).
  const double due_wall = now_s / real_time_factor_;
  const double ahead = due_wall - (ros::WallTime::now() - wall_start).toSec();
  if (ahead > 0.0)
    ros::WallDuration(ahead).sleep();
}

SimulatorRos::StepReport SimulatorRos::advance(SensorOutputs* out) {
  out->clear();
  StepReport step;
  std::lock_guard<std::mutex> lock(sim_mutex_);
  // Lazy cameras: an image nobody subscribes to, or off the video channel, is not rendered
  // (camera_info goes on).
  sim_->setCameraEnabled(Camera::kFront, stream_front_ && front_image_pub_.getNumSubscribers() > 0);
  sim_->setCameraEnabled(Camera::kBottom,
                         stream_bottom_ && bottom_image_pub_.getNumSubscribers() > 0);
  sim_->advanceSteps(chunk_steps_, out);
  step.now_s = sim_->timeS();
  step.mode = sim_->flightMode();
  step.frames_rendered = sim_->counters().frames_rendered;
  return step;
}

void SimulatorRos::openTick(const SensorOutputs& out, double now_s, FramelessPacing* frameless) {
  // The sensor tick a controller answers is a published camera frame, stamped with its capture
  // time: with latency the frame comes out later than it was taken, and a dropped frame is no
  // tick at all (nobody would answer it).
  double newest_frame_s = -1.0;
  for (const CameraFrame& f : out.frames)
    newest_frame_s = std::max(newest_frame_s, f.stamp_s);
  if (newest_frame_s < 0.0)
    return;
  frameless->last_frame_s = now_s;
  handshake_->openTick(stampAt(newest_frame_s).toSec());  // as stamped, clock jumps included
}

void SimulatorRos::publishStatus(const StepReport& step, FlightMode* last_mode) {
  if (step.frames_rendered != frames_rendered_) {
    frames_rendered_ = step.frames_rendered;
    std_msgs::UInt64 count;
    count.data = step.frames_rendered;
    frames_rendered_pub_.publish(count);
  }
  if (step.mode != *last_mode) {
    std_msgs::String name;
    name.data = flightModeName(step.mode);
    mode_pub_.publish(name);
    *last_mode = step.mode;
  }
}

void SimulatorRos::paceWithoutFrames(double now_s, FramelessPacing* pacing) const {
  // With no frame there is no tick to wait for, and the clock would run as fast as the CPU
  // allows: the ground's timers (the mission's watchdog) would then see it at whatever moments
  // the scheduler gives them, and a link cut would play out differently each run. A gap longer
  // than a few frame periods (a working camera streams every 50 ms) is paced instead.
  constexpr double kFramelessAfterS = 0.2;
  if (now_s - pacing->last_frame_s <= kFramelessAfterS) {
    pacing->active = false;
    return;
  }
  const ros::WallTime wall_now = ros::WallTime::now();
  if (!pacing->active) {
    pacing->active = true;
    pacing->start_s = now_s;
    pacing->wall_start = wall_now;
  }
  const double due_wall = (now_s - pacing->start_s) / frameless_rate_factor_;
  const double ahead = due_wall - (wall_now - pacing->wall_start).toSec();
  if (ahead > 0.0)
    ros::WallDuration(ahead).sleep();
}

ros::Time SimulatorRos::stampAt(double time_s) const {
  // faults.clock_jumps: every stamp and /clock step together; ros::Time has no negative times.
  return ros::Time(std::max(0.0, time_s + sim_->clockOffsetS(time_s)));
}

namespace {

// The topics this process advertises, with their subscriber connections (in-process and remote).
std::map<std::string, std::size_t> subscriberCounts() {
  ros::V_string topics;
  ros::TopicManager::instance()->getAdvertisedTopics(topics);
  std::map<std::string, std::size_t> counts;
  for (const std::string& topic : topics)
    counts[topic] = ros::TopicManager::instance()->getNumSubscribers(topic);
  return counts;
}

}  // namespace

void SimulatorRos::restartNodes(double now_s) {
  const std::vector<NodeRestart>& restarts = sim_->scenario().faults.node_restarts;
  restarts_.resize(restarts.size());
  for (std::size_t i = 0; i < restarts.size(); ++i) {
    const NodeRestart& r = restarts[i];
    RestartState& state = restarts_[i];
    if (state.stage == 0 && now_s >= r.at_s) {
      state.stage = 1;
      const std::map<std::string, std::size_t> before = subscriberCounts();
      nodelet::NodeletUnload unload;
      unload.request.name = nh_.resolveName(r.node);
      const bool ok =
          ros::service::call(manager_ + "/unload_nodelet", unload) && unload.response.success;
      // The topics that went with it, and how many subscribers each had.
      const std::map<std::string, std::size_t> after = subscriberCounts();
      for (const auto& [topic, count] : before) {
        if (!after.count(topic))
          state.subscribers[topic] = count;
      }
      ROS_WARN("simulator: faults.node_restarts[%zu]: %s %s at %.2f s, for %.2f s", i,
               ok ? "killed" : "could not kill", unload.request.name.c_str(), now_s, r.down_s);
    } else if (state.stage == 1 && now_s >= r.at_s + r.down_s) {
      state.stage = 2;
      nodelet::NodeletLoad load;
      load.request.name = nh_.resolveName(r.node);
      // The type the container loaded it as (launch/ground.launch, container:=true).
      if (!ros::param::get(manager_ + "/nodelets/" + r.node, load.request.type)) {
        ROS_ERROR(
            "simulator: faults.node_restarts[%zu]: no %s/nodelets/%s (node restarts need "
            "container:=true)",
            i, manager_.c_str(), r.node.c_str());
        continue;
      }
      const bool ok = ros::service::call(manager_ + "/load_nodelet", load) && load.response.success;
      ROS_WARN("simulator: faults.node_restarts[%zu]: %s %s at %.2f s", i,
               ok ? "respawned" : "could not respawn", load.request.name.c_str(), now_s);
      if (ok && lockstep_)
        holdUntilResubscribed(state.subscribers);
    }
  }
}

void SimulatorRos::holdUntilResubscribed(const std::map<std::string, std::size_t>& subscribers) {
  // In lockstep the clock outruns a subscriber in another process reconnecting to the respawned
  // node's topics (seen: a recorder without estimates for 6 simulated seconds, a few hundred
  // wall milliseconds): hold it until every topic has its subscribers back, as at start-up.
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(5.0);
  auto resubscribed = [&] {
    for (const auto& [topic, count] : subscribers) {
      if (ros::TopicManager::instance()->getNumSubscribers(topic) < count)
        return false;
    }
    return true;
  };
  while (!resubscribed() && !stop_ && ros::ok()) {
    if (ros::WallTime::now() > deadline) {
      ROS_WARN("simulator: a respawned node's subscribers did not all reconnect within 5 s");
      return;
    }
    ros::WallDuration(0.005).sleep();
  }
}

void SimulatorRos::publish(const SensorOutputs& out, double now_s) {
  // Every message of the loop goes out as a shared pointer: roscpp hands one to a subscriber in
  // this process at once, in publish order, while a message published by value waits in the poll
  // thread's publish queue, where the image published after it overtook it (the estimator saw a
  // frame's detection before the IMU of its tick, and a lockstep run depended on thread timing).
  // The clock first, so that a node receiving a message stamped now_s already has that time.
  rosgraph_msgs::Clock clock;
  clock.clock = stampAt(now_s);
  clock_pub_.publish(boost::make_shared<rosgraph_msgs::Clock>(clock));
  publishTruth(out.truth);
  publishImu(out.imu);
  publishSonar(out.sonar);
  publishFlow(out.flow);
  // camera_info for every tick, rendered or idle; the image only for a rendered frame.
  for (const std::vector<CameraFrame>* frames : {&out.frames, &out.idle_frames}) {
    for (const CameraFrame& f : *frames)
      publishCameraFrame(f);
  }
}

void SimulatorRos::publishTruth(const std::vector<TruthSample>& samples) {
  std::vector<geometry_msgs::TransformStamped> transforms;
  for (const TruthSample& truth : samples) {
    nav_msgs::Odometry odom;
    odom.header.stamp = stampAt(truth.stamp_s);
    odom.header.frame_id = inertial_frame_;
    odom.child_frame_id = body_truth_frame_;
    odom.pose.pose = toPose(truth.drone.pose);
    // nav_msgs/Odometry's twist is in the child frame.
    const Eigen::Vector3d v_body = truth.drone.pose.linear().transpose() * truth.drone.velocity_mps;
    odom.twist.twist.linear.x = v_body.x();
    odom.twist.twist.linear.y = v_body.y();
    odom.twist.twist.linear.z = v_body.z();
    odom.twist.twist.angular.x = truth.drone.angular_velocity_body_radps.x();
    odom.twist.twist.angular.y = truth.drone.angular_velocity_body_radps.y();
    odom.twist.twist.angular.z = truth.drone.angular_velocity_body_radps.z();
    odom_pub_.publish(boost::make_shared<nav_msgs::Odometry>(odom));

    geometry_msgs::PoseStamped deck;
    deck.header = odom.header;
    deck.pose = toPose(truth.deck.pose);
    deck_pub_.publish(boost::make_shared<geometry_msgs::PoseStamped>(deck));

    publishContact(truth.contact, odom.header.stamp);
    appendTruthTransforms(truth, odom.header, &transforms);
  }
  if (!transforms.empty())
    tf_.sendTransform(transforms);
}

void SimulatorRos::publishContact(Surface contact, const ros::Time& stamp) {
  if (static_cast<int>(contact) == last_contact_)
    return;
  // What the drone touches from this truth sample on: a stamped event (frame_id: the surface).
  last_contact_ = static_cast<int>(contact);
  static const char* const kSurfaces[] = {"none", "floor", "deck"};
  std_msgs::Header event;
  event.stamp = stamp;
  event.frame_id = kSurfaces[last_contact_];
  contact_pub_.publish(event);
}

void SimulatorRos::appendTruthTransforms(const TruthSample& truth, const std_msgs::Header& header,
                                         std::vector<geometry_msgs::TransformStamped>* out) const {
  geometry_msgs::TransformStamped t;
  t.header = header;
  t.child_frame_id = body_truth_frame_;
  t.transform = toTransform(truth.drone.pose);
  out->push_back(t);
  t.child_frame_id = deck_frame_;
  t.transform = toTransform(truth.deck.pose);
  out->push_back(t);
  if (body_from_truth_) {
    // Without an estimator: B is the truth, so the cameras hang off N in rviz.
    t.header.frame_id = body_truth_frame_;
    t.child_frame_id = body_frame_;
    t.transform = toTransform(Eigen::Isometry3d::Identity());
    out->push_back(t);
  }
}

void SimulatorRos::publishImu(const std::vector<ImuSample>& samples) {
  const ImuParams& params = sim_->scenario().imu;
  const double rp = std::max(1e-6, std::pow(params.roll_pitch_noise_std_rad, 2));
  const double g2 = std::max(1e-8, std::pow(params.gyro_noise_std_radps, 2));
  const double a2 = std::max(1e-6, std::pow(params.accel_noise_std_mps2, 2));
  for (const ImuSample& s : samples) {
    sensor_msgs::Imu imu;
    imu.header.stamp = stampAt(s.stamp_s);
    imu.header.frame_id = body_frame_;
    imu.orientation = toMsg(s.orientation_body_to_inertial);
    imu.orientation_covariance = {rp, 0, 0, 0, rp, 0, 0, 0, std::pow(0.1, 2)};  // the yaw drifts
    imu.angular_velocity.x = s.angular_velocity_radps.x();
    imu.angular_velocity.y = s.angular_velocity_radps.y();
    imu.angular_velocity.z = s.angular_velocity_radps.z();
    imu.angular_velocity_covariance = {g2, 0, 0, 0, g2, 0, 0, 0, g2};
    imu.linear_acceleration.x = s.linear_acceleration_mps2.x();
    imu.linear_acceleration.y = s.linear_acceleration_mps2.y();
    imu.linear_acceleration.z = s.linear_acceleration_mps2.z();
    imu.linear_acceleration_covariance = {a2, 0, 0, 0, a2, 0, 0, 0, a2};
    imu_pub_.publish(boost::make_shared<sensor_msgs::Imu>(imu));
  }
}

void SimulatorRos::publishSonar(const std::vector<SonarSample>& samples) {
  const SonarParams& params = sim_->scenario().sonar;
  for (const SonarSample& s : samples) {
    sensor_msgs::Range range;
    range.header.stamp = stampAt(s.stamp_s);
    range.header.frame_id = sonar_frame_;
    range.radiation_type = sensor_msgs::Range::ULTRASOUND;
    range.field_of_view = params.field_of_view_rad;
    range.min_range = params.min_range_m;
    range.max_range = params.max_range_m;
    range.range = static_cast<float>(s.range_m);  // +-inf out of range (REP 117)
    sonar_pub_.publish(boost::make_shared<sensor_msgs::Range>(range));
  }
}

void SimulatorRos::publishFlow(const std::vector<FlowSample>& samples) {
  for (const FlowSample& s : samples) {
    // The firmware's flow velocity, as navdata's vx, vy: axes of the level body frame.
    geometry_msgs::TwistStamped flow;
    flow.header.stamp = stampAt(s.stamp_s);
    flow.header.frame_id = body_frame_;
    flow.twist.linear.x = s.velocity_mps.x();
    flow.twist.linear.y = s.velocity_mps.y();
    flow_pub_.publish(boost::make_shared<geometry_msgs::TwistStamped>(flow));
  }
}

void SimulatorRos::publishCameraFrame(const CameraFrame& f) {
  const bool front = f.camera == Camera::kFront;
  std_msgs::Header header;
  header.stamp = stampAt(f.stamp_s);
  header.seq = static_cast<std::uint32_t>(f.sequence);
  header.frame_id = front ? front_optical_frame_ : bottom_optical_frame_;
  // camera_info first: a node taking the camera model from it (the estimator) then has it
  // before the detection of the same frame, whichever thread runs the detector.
  ros::Publisher& info_pub = front ? front_info_pub_ : bottom_info_pub_;
  if (info_pub.getNumSubscribers() > 0) {
    sensor_msgs::CameraInfoPtr info =
        boost::make_shared<sensor_msgs::CameraInfo>(front ? front_info_ : bottom_info_);
    info->header = header;
    info_pub.publish(info);
  }
  if (f.image.empty())
    return;
  image_transport::Publisher& pub = front ? front_image_pub_ : bottom_image_pub_;
  if (pub.getNumSubscribers() > 0) {
    sensor_msgs::ImagePtr image = imageMessage(f);
    image->header = header;
    pub.publish(image);
  }
}

sensor_msgs::ImagePtr SimulatorRos::imageMessage(const CameraFrame& f) {
  std::vector<sensor_msgs::ImagePtr>& pool =
      f.camera == Camera::kFront ? front_images_ : bottom_images_;
  const auto free = std::find_if(pool.begin(), pool.end(),
                                 [](const sensor_msgs::ImagePtr& m) { return m.use_count() == 1; });
  sensor_msgs::ImagePtr image;
  if (free != pool.end()) {
    image = *free;
  } else {
    image = boost::make_shared<sensor_msgs::Image>();
    if (pool.size() < 8)  // beyond, subscribers hold on to frames: let them go with them
      pool.push_back(image);
  }
  image->height = f.image.rows;
  image->width = f.image.cols;
  image->encoding = sensor_msgs::image_encodings::BGR8;
  image->is_bigendian = 0;
  image->step = static_cast<std::uint32_t>(f.image.cols * f.image.elemSize());
  image->data.resize(static_cast<size_t>(image->step) * image->height);
  // The renderer's buffers are continuous: one copy of the whole frame.
  f.image.copyTo(
      cv::Mat(f.image.rows, f.image.cols, f.image.type(), image->data.data(), image->step));
  return image;
}

}  // namespace deck_sim
