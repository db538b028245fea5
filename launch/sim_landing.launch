<!-- The whole mission in the simulator: simulator, both detectors, estimator, frame broadcaster and
     mission in one nodelet manager, so images pass between them by pointer.
       roslaunch deck_landing sim_landing.launch                       # the paper's moving-deck run, rviz if a display exists
       roslaunch deck_landing sim_landing.launch scenario:=$(rospack find deck_landing)/config/scenarios/landing_stationary.yaml seed:=3 rviz:=false
     Arguments:
       scenario  scenario YAML (config/scenarios/)       seed   >= 0 overrides the scenario's seed
       rviz      start rviz (default: when DISPLAY is set) rate  real-time factor; 0 runs in lockstep as fast as it can
       auto_start  start the mission at once (else: rosservice call /mission/start)
       land      false: hover over the H and never land (the paper's hover experiments)
       duration  simulated seconds the simulator runs (0: until stopped) -->
<launch>
  <arg name="scenario" default="$(find deck_landing)/config/scenarios/approach_paper_start.yaml"/>
  <arg name="seed" default="-1"/>
  <arg name="rviz" default="$(eval optenv('DISPLAY', '') != '')"/>
  <arg name="rate" default="1.0"/>
  <arg name="auto_start" default="true"/>
  <arg name="land" default="true"/>  <!-- false: hover over the H until stopped (Tables 1-2) -->
  <arg name="duration" default="0.0"/>
  <arg name="lockstep_timeout" default="1.0"/>
  <arg name="manager" default="deck_landing_manager"/>
  <arg name="workers" default="1"/>  <!-- the nodelet manager's worker threads -->
  <arg name="mode" value="$(eval 'lockstep' if float(rate) == 0.0 else 'paced')"/>

  <!-- The manager's callbacks on one thread: the detectors, the estimator and the mission then see
       each tick's messages in the order they were published, which keeps a lockstep run
       deterministic (the simulator renders and steps on a thread of its own). -->
  <param name="$(arg manager)/num_worker_threads" value="$(arg workers)"/>
  <include file="$(find deck_landing)/launch/sim.launch">
    <arg name="scenario" value="$(arg scenario)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="rviz" value="false"/>
    <arg name="mode" value="$(arg mode)"/>
    <arg name="rate" value="$(eval arg('rate') if float(arg('rate')) > 0.0 else 1.0)"/>
    <arg name="duration" value="$(arg duration)"/>
    <arg name="lockstep_timeout" value="$(arg lockstep_timeout)"/>
    <arg name="hold_until_connected" value="true"/>
    <arg name="manager" value="$(arg manager)"/>
  </include>

  <node pkg="nodelet" type="nodelet" name="h_sign_detector"
        args="load deck_landing/HSignDetector $(arg manager)" output="screen" required="true">
    <rosparam command="load" file="$(find deck_landing)/config/h_sign_detector.yaml"/>
  </node>
  <node pkg="nodelet" type="nodelet" name="led_detector"
        args="load deck_landing/LedDetector $(arg manager)" output="screen" required="true">
    <rosparam command="load" file="$(find deck_landing)/config/led_detector.yaml"/>
  </node>
  <node pkg="nodelet" type="nodelet" name="estimator"
        args="load deck_landing/Estimator $(arg manager)" output="screen" required="true">
    <rosparam command="load" file="$(find deck_landing)/config/estimator.yaml"/>
    <!-- The simulator's IMU reports B (x forward, y right, z down) in N. -->
    <param name="imu_body_frame" value="frd"/>
    <param name="imu_world_frame" value="enu"/>
    <!-- Under lockstep the sensor messages of a step can arrive before /clock reaches their stamp. -->
    <param name="future_tolerance_s" value="0.1"/>
    <!-- One estimate, hence one command, per camera tick: what lockstep waits for. -->
    <param name="publish_on_detections" value="true"/>
    <!-- The simulator's floor is 15 cm below the deck at rest. -->
    <param name="kf1/floor_offset_m" value="0.15"/>
  </node>
  <node pkg="nodelet" type="nodelet" name="frame_broadcaster"
        args="load deck_landing/FrameBroadcaster $(arg manager)" output="screen" required="true">
    <rosparam command="load" file="$(find deck_landing)/config/frame_broadcaster.yaml"/>
  </node>
  <node pkg="nodelet" type="nodelet" name="mission"
        args="load deck_landing/Mission $(arg manager)" output="screen" required="true">
    <rosparam command="load" file="$(find deck_landing)/config/mission.yaml"/>
    <rosparam command="load" file="$(find deck_landing)/config/controllers.yaml"/>
    <param name="auto_start" value="$(arg auto_start)"/>
    <param unless="$(arg land)" name="hover_settle_s" type="double" value="1000000000.0"/>
  </node>

  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz"
        args="-d $(find deck_landing)/rviz/deck_landing.rviz"/>
</launch>
