<!-- The ground computer's side of the mission (paper Sec. 2.1.1: the AR.Drone streams images and
     IMU data over Wi-Fi to a ground computer, which runs everything and streams commands back):
     both detectors, the estimator, the frame broadcaster and the mission in one nodelet manager.
     sim_landing.launch includes it beside the simulator; split_landing.launch runs it on another
     machine. Arguments:
       manager, start_manager  the nodelet manager to load into (started here by default)
       machine      roslaunch <machine> to run on ("" = this one)
       workers      the manager's worker threads (1 keeps a lockstep run deterministic)
       auto_start   start the mission at the first estimate (else: rosservice call /mission/start)
       land         false: hover over the H and never land
       camera_switching  one camera at a time, as the AR.Drone streams: front, then bottom (else both)
       imu_body_frame  the IMU driver's body axes: frd (the paper's B, the simulator) or flu (REP-103)
       floor_offset    how far the floor lies below the deck's surface at rest [m] (simulator: 0.15)
       container    true: the manager is a deck_landing nodelet_container, which loads the nodelets
                    listed in MANAGER/nodelets itself (one process, no `nodelet load` processes)
       interface    native: the drone speaks this package's topics (cmd, imu, sonar, the cameras);
                    ardrone: the ardrone_autonomy driver's, through deck_landing/ArdroneBridge
                    (docs/ardrone.md)
       video_latency  ardrone: how long the driver's images take to arrive [s]
       toggle_camera  ardrone: follow camera_channel with the driver's togglecam (false: a replay)
       velocity_hold  false: the mission's own commands fly level, as the paper's, instead of holding
                    the drone over the ground from the flow velocity (both gains 0), and the search
                    turns in place instead of covering an area (docs/control-and-mission.md) -->
<launch>
  <arg name="manager" default="deck_landing_ground_manager"/>
  <arg name="start_manager" default="true"/>
  <arg name="machine" default=""/>
  <arg name="workers" default="1"/>
  <arg name="auto_start" default="true"/>
  <arg name="land" default="true"/>
  <arg name="camera_switching" default="true"/>
  <arg name="imu_body_frame" default="frd"/>
  <arg name="floor_offset" default="0.15"/>
  <arg name="container" default="false"/>
  <arg name="interface" default="native"/>
  <arg name="video_latency" default="0.0"/>
  <arg name="toggle_camera" default="true"/>
  <arg name="velocity_hold" default="true"/>

  <!-- On one thread the detectors, the estimator and the mission see each tick's messages in the
       order they were published, which keeps a lockstep run deterministic. -->
  <param name="$(arg manager)/num_worker_threads" value="$(arg workers)"/>
  <group if="$(arg start_manager)">
    <node unless="$(arg container)" machine="$(arg machine)" pkg="nodelet" type="nodelet"
          name="$(arg manager)" args="manager" output="screen" required="true"/>
    <node if="$(arg container)" machine="$(arg machine)" pkg="deck_landing"
          type="nodelet_container" name="$(arg manager)" output="screen" required="true"/>
  </group>

  <node unless="$(arg container)" machine="$(arg machine)" pkg="nodelet" type="nodelet"
        name="h_sign_detector" args="load deck_landing/HSignDetector $(arg manager)" output="screen" required="true"/>
  <param if="$(arg container)" name="$(arg manager)/nodelets/h_sign_detector" value="deck_landing/HSignDetector"/>
  <group ns="h_sign_detector">
    <rosparam command="load" file="$(find deck_landing)/config/h_sign_detector.yaml"/>
  </group>
  <node unless="$(arg container)" machine="$(arg machine)" pkg="nodelet" type="nodelet"
        name="led_detector" args="load deck_landing/LedDetector $(arg manager)" output="screen" required="true"/>
  <param if="$(arg container)" name="$(arg manager)/nodelets/led_detector" value="deck_landing/LedDetector"/>
  <group ns="led_detector">
    <rosparam command="load" file="$(find deck_landing)/config/led_detector.yaml"/>
  </group>
  <node unless="$(arg container)" machine="$(arg machine)" pkg="nodelet" type="nodelet"
        name="estimator" args="load deck_landing/Estimator $(arg manager)" output="screen" required="true"/>
  <param if="$(arg container)" name="$(arg manager)/nodelets/estimator" value="deck_landing/Estimator"/>
  <group ns="estimator">
    <rosparam command="load" file="$(find deck_landing)/config/estimator.yaml"/>
    <param name="imu_body_frame" value="$(arg imu_body_frame)"/>
    <param name="imu_world_frame" value="enu"/>
    <!-- The sensors' stamps can run ahead of this process's clock: /clock is handled on the
         manager's main thread, the sensors on its worker, and on a loaded machine the clock falls
         behind by seconds (seen: hundreds of inputs a second rejected as "from the future", the
         altitude frozen). The stamps are the simulator's own time: the estimator keeps its clock
         from them (a wild stamp, beyond the tolerance, is still rejected). -->
    <param name="clock_from_stamps" value="true"/>
    <param name="future_tolerance_s" value="0.1"/>
    <!-- One estimate, hence one command, per camera tick: the lowest latency, and what a lockstep
         simulator waits for. -->
    <param name="publish_on_detections" value="true"/>
    <param name="one_camera_per_tick" value="$(arg camera_switching)"/>
    <param name="kf1/floor_offset_m" value="$(arg floor_offset)"/>
  </group>
  <node unless="$(arg container)" machine="$(arg machine)" pkg="nodelet" type="nodelet"
        name="frame_broadcaster" args="load deck_landing/FrameBroadcaster $(arg manager)" output="screen" required="true"/>
  <param if="$(arg container)" name="$(arg manager)/nodelets/frame_broadcaster" value="deck_landing/FrameBroadcaster"/>
  <group ns="frame_broadcaster">
    <rosparam command="load" file="$(find deck_landing)/config/frame_broadcaster.yaml"/>
  </group>
  <group if="$(eval interface == 'ardrone')">
    <node unless="$(arg container)" machine="$(arg machine)" pkg="nodelet" type="nodelet"
          name="ardrone_bridge" args="load deck_landing/ArdroneBridge $(arg manager)" output="screen" required="true"/>
    <param if="$(arg container)" name="$(arg manager)/nodelets/ardrone_bridge" value="deck_landing/ArdroneBridge"/>
    <group ns="ardrone_bridge">
      <rosparam command="load" file="$(find deck_landing)/config/ardrone_bridge.yaml"/>
      <param name="video_latency_s" type="double" value="$(arg video_latency)"/>
      <param name="toggle_camera" value="$(arg toggle_camera)"/>
    </group>
  </group>
  <node unless="$(arg container)" machine="$(arg machine)" pkg="nodelet" type="nodelet"
        name="mission" args="load deck_landing/Mission $(arg manager)" output="screen" required="true"/>
  <param if="$(arg container)" name="$(arg manager)/nodelets/mission" value="deck_landing/Mission"/>
  <group ns="mission">
    <rosparam command="load" file="$(find deck_landing)/config/mission.yaml"/>
    <rosparam command="load" file="$(find deck_landing)/config/controllers.yaml"/>
    <param name="auto_start" value="$(arg auto_start)"/>
    <param name="camera_switching" value="$(arg camera_switching)"/>
    <param unless="$(arg land)" name="hover_settle_s" type="double" value="1000000000.0"/>
    <param unless="$(arg velocity_hold)" name="velocity_hold_kp_rad_per_mps" type="double" value="0.0"/>
    <param unless="$(arg velocity_hold)" name="velocity_hold_ki_rad_per_m" type="double" value="0.0"/>
  </group>
</launch>
