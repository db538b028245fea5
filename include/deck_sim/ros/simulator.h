// ROS wrapper of deck_sim::Simulation: owns the simulated clock (/clock), publishes the sensors,
// ground truth and tf, and takes ardrone_autonomy-like commands. See docs/simulator.md.
//
// Modes: lockstep (default) stops after each published camera frame (the sensor tick) until a
// `cmd` answering it has arrived (header.stamp >= the frame's capture stamp, or a zero stamp), or
// ~lockstep_timeout_s of wall time has passed, and does not wait when nobody publishes `cmd`;
// between ticks it runs as fast as it can, so one answered tick buys one control period (50 ms).
// The protocol itself is deck_sim::LockstepHandshake (deck_sim/lockstep.h, ROS-free, tested alone).
// Paced mode runs at ~real_time_factor times the wall clock.
//
// Lazy cameras: a camera is rendered only while its image_raw (any image_transport transport) has
// a subscriber, as ROS camera drivers and Gazebo's camera plugins do; its camera_info keeps its
// 20 Hz (stamped and numbered as the frame would have been) for whoever subscribes to it, e.g. the
// estimator, which takes the camera models from it. ~frames_rendered counts the rendered frames.
//
// Video channel: like the AR.Drone, which streams one camera at a time, the simulator renders and
// publishes the images of the camera selected on `camera_channel` (deck_landing/CameraChannel,
// e.g. by the mission) and of no other; ~camera_channel ("both", "front" or "bottom") is the
// channel before any selection, and ~active_camera (latched) says which is streaming
// (~rejected_camera_channels counts selections of neither camera, ignored). A switch
// takes effect at the next capture: frames already captured still come out after the latency.
#pragma once

#include <atomic>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <geometry_msgs/TransformStamped.h>
#include <image_transport/image_transport.h>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <std_msgs/Empty.h>
#include <std_msgs/Header.h>
#include <tf2_ros/static_transform_broadcaster.h>
#include <tf2_ros/transform_broadcaster.h>

#include "deck_landing/AttitudeCommand.h"
#include "deck_landing/CameraChannel.h"
#include "deck_landing/params/field_list.h"
#include "deck_landing/ros/callback_guard.h"
#include "deck_sim/lockstep.h"
#include "deck_sim/simulation.h"

namespace deck_sim {

/// The simulator's ~parameters with their defaults (config/sim.yaml documents the same). Two more
/// are read beside the field list: ~scenario (a path; "" for the built-in defaults) and
/// ~hold_until_subscribed (a list of this node's topics).
struct SimulatorRosParams {
  int seed = -1;                  ///< overrides the scenario's seed when >= 0
  std::string mode = "lockstep";  ///< "lockstep" or "paced"
  double real_time_factor = 1.0;  ///< paced: simulated seconds per wall second [-]
  double lockstep_timeout_s = 1.0;
  double frameless_rate_factor = 10.0;
  bool hold_until_connected = false;
  int opencv_threads = 1;               ///< cv::setNumThreads; <= 0: OpenCV's default
  std::string camera_channel = "both";  ///< "both", "front" or "bottom"
  double duration_s = 0.0;              ///< 0 runs forever [s]
  std::string inertial_frame = "N";
  std::string body_truth_frame = "B_truth";
  std::string body_frame = "B";
  std::string deck_frame = "deck";
  std::string front_camera_frame = "front_camera_optical";
  std::string bottom_camera_frame = "bottom_camera_optical";
  std::string sonar_frame = "sonar";
  bool body_from_truth = false;
};

/// The one list of SimulatorRosParams' fields: the ROS loading and the test of config/sim.yaml.
deck_landing::params::FieldList fieldList(SimulatorRosParams& params);

class SimulatorRos {
 public:
  /// Reads ~parameters (config/sim.yaml) and the scenario; throws std::invalid_argument naming a
  /// bad parameter or scenario key. Starts the simulation thread.
  SimulatorRos(ros::NodeHandle nh, ros::NodeHandle private_nh);
  ~SimulatorRos();
  SimulatorRos(const SimulatorRos&) = delete;
  SimulatorRos& operator=(const SimulatorRos&) = delete;

 private:
  /// ~parameters through the field list (strict: an unknown ~key fails) into the members; returns
  /// the scenario, ~seed applied, and sets `scenario_path` to ~scenario.
  Scenario loadParams(std::string* scenario_path);
  /// ~hold_until_subscribed into hold_topics_.
  void loadHoldTopics();
  void advertise(const Scenario& scenario);
  void subscribe();
  /// Where the lockstep clock stands in a stretch without camera frames (paceWithoutFrames).
  struct FramelessPacing {
    double last_frame_s = 0.0;  ///< simulated time of the last published frame [s]
    bool active = false;        ///< pacing since start_s / wall_start
    double start_s = 0.0;
    ros::WallTime wall_start;
  };
  /// Lockstep: past a few frame periods without a frame, hold simulated time to
  /// ~frameless_rate_factor x wall time.
  void paceWithoutFrames(double now_s, FramelessPacing* pacing) const;
  /// The simulation thread: until stopped, wait (the hold, the tick's answer or the wall clock),
  /// advance one chunk, publish what fell due.
  void loop();
  /// Past ~duration_s (logged once through `announced`): the loop idles.
  bool durationReached(double now_s, bool* announced) const;
  /// ~hold_until_connected: true while cmd, the cameras, the IMU, the sonar or a
  /// ~hold_until_subscribed topic still lacks its peer; clears the hold once all have one.
  bool holdForConnections();
  /// Lockstep: waits (handshake_: wall time, at most ~lockstep_timeout_s) for the `cmd` answering
  /// the last tick; publishes and logs a timeout.
  void awaitTickAnswer();
  /// Paced: sleeps until simulated `now_s` is due at ~real_time_factor from `wall_start`.
  void paceToWallClock(double now_s, const ros::WallTime& wall_start) const;
  /// What one advance() left behind for the loop's bookkeeping.
  struct StepReport {
    double now_s = 0.0;  ///< simulated time after the chunk [s]
    FlightMode mode = FlightMode::kEmergency;
    std::uint64_t frames_rendered = 0;
  };
  /// One chunk of physics steps (the cameras enabled as their subscribers and the video channel
  /// ask) into `out`.
  StepReport advance(SensorOutputs* out);
  /// A published camera frame in `out` opens a tick (stamped at its newest capture).
  void openTick(const SensorOutputs& out, double now_s, FramelessPacing* frameless);
  /// ~frames_rendered and ~flight_mode, when they changed.
  void publishStatus(const StepReport& step, FlightMode* last_mode);
  /// /clock, then every sample in `out` (truth and tf, IMU, sonar, flow, camera_info and images).
  void publish(const SensorOutputs& out, double now_s);
  void publishTruth(const std::vector<TruthSample>& samples);
  /// ~contact when what the drone touches changed.
  void publishContact(Surface contact, const ros::Time& stamp);
  /// N -> B_truth, N -> deck (and B_truth -> B with ~body_from_truth) for one truth sample.
  void appendTruthTransforms(const TruthSample& truth, const std_msgs::Header& header,
                             std::vector<geometry_msgs::TransformStamped>* out) const;
  void publishImu(const std::vector<ImuSample>& samples);
  void publishSonar(const std::vector<SonarSample>& samples);
  void publishFlow(const std::vector<FlowSample>& samples);
  /// camera_info (to its subscribers), then the image when the frame was rendered.
  void publishCameraFrame(const CameraFrame& frame);
  /// A simulated time as published: faults.clock_jumps added.
  ros::Time stampAt(double time_s) const;
  /// faults.node_restarts: unloads and reloads the ground nodelets that fall due by `now_s`,
  /// through the nodelet manager's services (this process's: the simulator runs in it).
  void restartNodes(double now_s);
  /// Lockstep: waits (wall time, at most 5 s) until each topic has as many subscribers as given.
  void holdUntilResubscribed(const std::map<std::string, std::size_t>& subscribers);
  /// A message for `frame`'s pixels: one of the camera's pool that nobody holds any more (no
  /// in-process subscriber still has it), else a new one.
  sensor_msgs::ImagePtr imageMessage(const CameraFrame& frame);
  void publishStatic();
  void onCommand(const deck_landing::AttitudeCommand::ConstPtr& msg);
  void onTakeoff(const std_msgs::Empty::ConstPtr&);
  void onLand(const std_msgs::Empty::ConstPtr&);
  void onReset(const std_msgs::Empty::ConstPtr&);
  void onCameraChannel(const deck_landing::CameraChannel::ConstPtr& msg);
  /// Publishes ~active_camera: "both", "front" or "bottom". Call with sim_mutex_ held.
  void publishActiveCamera();

  ros::NodeHandle nh_, private_nh_;
  std::unique_ptr<Simulation> sim_;
  std::mutex sim_mutex_;  // guards sim_ between the loop and the callbacks

  // Parameters.
  bool lockstep_ = true;
  double real_time_factor_ = 1.0;
  double lockstep_timeout_s_ = 1.0;
  /// Lockstep without frames (a link cut, a camera off): simulated seconds per wall second.
  double frameless_rate_factor_ = 10.0;
  /// Lockstep: hold the clock at its start until `cmd` has a publisher and both cameras, the IMU
  /// and the sonar have a subscriber, so that a whole pipeline starts from the same simulated
  /// instant every run.
  bool hold_until_connected_ = false;
  /// ~hold_until_subscribed: more topics of this node the hold waits for (e.g. a recorder's
  /// ground_truth/drone), and their publishers.
  std::vector<std::size_t> hold_topics_;  // indices into the holdable topics
  std::vector<const ros::Publisher*> hold_publishers_;
  double duration_s_ = 0.0;
  bool body_from_truth_ = false;
  std::string inertial_frame_, body_truth_frame_, body_frame_, deck_frame_;
  std::string front_optical_frame_, bottom_optical_frame_, sonar_frame_;

  /// Lockstep: the tick a controller answers (made once ~lockstep_timeout_s is known).
  std::unique_ptr<LockstepHandshake> handshake_;
  std::string manager_ = ros::this_node::getName();  // the nodelet manager this runs in
  struct RestartState {
    int stage = 0;                                   // 0 pending, 1 unloaded, 2 loaded again
    std::map<std::string, std::size_t> subscribers;  // its topics' subscribers before the kill
  };
  std::vector<RestartState> restarts_;  // per faults.node_restarts
  // ~contact (std_msgs/Header): at each change of what the drone touches, stamped, frame_id
  // "none", "floor" or "deck"; latched.
  ros::Publisher contact_pub_;
  ros::Publisher land_requests_pub_;  // ~land_requests: the drone relative to the H at each land
  int last_contact_ = -1;             // the Surface last published on ~contact

  // The video channel (guarded by sim_mutex_): which cameras may stream.
  bool stream_front_ = true, stream_bottom_ = true;
  std::uint64_t rejected_channels_ = 0;

  std::uint64_t rejected_commands_ = 0;
  std::uint64_t clamped_commands_ = 0;

  image_transport::ImageTransport it_;
  image_transport::Publisher front_image_pub_, bottom_image_pub_;
  ros::Publisher front_info_pub_, bottom_info_pub_;
  sensor_msgs::CameraInfo front_info_, bottom_info_;                 // all but the header
  std::vector<sensor_msgs::ImagePtr> front_images_, bottom_images_;  // reused messages
  ros::Publisher frames_rendered_pub_;
  std::uint64_t frames_rendered_ = 0;
  ros::Publisher imu_pub_, sonar_pub_, flow_pub_, odom_pub_, deck_pub_, clock_pub_, rejected_pub_,
      mode_pub_, timeouts_pub_, active_camera_pub_, rejected_channels_pub_;
  deck_landing::CallbackGuard guard_{"simulator"};
  ros::Subscriber cmd_sub_, takeoff_sub_, land_sub_, reset_sub_, channel_sub_;
  tf2_ros::TransformBroadcaster tf_;
  tf2_ros::StaticTransformBroadcaster static_tf_;
  int chunk_steps_ = 1;

  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace deck_sim
