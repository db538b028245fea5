<!-- The Bullet drone-and-deck simulator (deck_landing/Simulator) in a nodelet manager. It owns the
     simulated clock: every node of the run uses /use_sim_time.
     roslaunch deck_landing sim.launch scenario:=$(rospack find deck_landing)/config/scenarios/hover_moving.yaml
     roslaunch deck_landing sim.launch rviz:=true mode:=paced rate:=1.0
     interface:=ardrone puts the simulator's own topics under sim/ and offers the ardrone_autonomy
     driver's interface beside it (deck_landing/ArdroneDriverSim, docs/ardrone.md). -->
<launch>
  <arg name="scenario" default="$(find deck_landing)/config/scenarios/hover_stationary.yaml"/>
  <arg name="seed" default="-1"/>                 <!-- >= 0 overrides the scenario's seed -->
  <arg name="rviz" default="false"/>
  <arg name="mode" default="lockstep"/>           <!-- lockstep | paced -->
  <arg name="rate" default="1.0"/>                <!-- paced mode's real-time factor -->
  <arg name="duration" default="0.0"/>            <!-- simulated seconds to run; 0 forever -->
  <arg name="lockstep_timeout" default="1.0"/>    <!-- wall seconds to wait for an answering cmd -->
  <arg name="body_from_truth" default="$(arg rviz)"/>  <!-- tf B_truth -> B when no estimator runs -->
  <arg name="hold_until_connected" default="false"/>  <!-- lockstep: clock held until cmd, cameras, IMU and sonar connect -->
  <arg name="hold_until_subscribed" default="[]"/>  <!-- and until these of its topics have subscribers -->
  <arg name="camera_channel" default="both"/>     <!-- streaming before camera_channel selects: both | front | bottom -->
  <arg name="manager" default="deck_landing_manager"/>
  <arg name="start_manager" default="true"/>
  <!-- true: the manager is a deck_landing nodelet_container, which loads the simulator (and any
       nodelet listed in MANAGER/nodelets) itself, in one process: no `nodelet load` process -->
  <arg name="container" default="false"/>
  <!-- native: the simulator's topics (cmd, imu, sonar, the cameras) in this namespace; ardrone:
       the ardrone_autonomy driver's (cmd_vel, ardrone/*), the simulator's under sim/ -->
  <arg name="interface" default="native"/>
  <arg name="ardrone_hold_subscribers" default="1"/>  <!-- ardrone: 2 with rosbag record of its topics -->
  <arg name="ardrone_hold_until_advertised" default="[]"/>  <!-- ardrone: and these topics advertised -->
  <arg name="ardrone_lost_toggles" default="0"/>      <!-- ardrone: the first N togglecam calls lost -->
  <arg name="ardrone" value="$(eval interface == 'ardrone')"/>

  <param name="/use_sim_time" value="true"/>
  <group if="$(arg start_manager)">
    <node unless="$(arg container)" pkg="nodelet" type="nodelet" name="$(arg manager)"
          args="manager" output="screen"/>
    <node if="$(arg container)" pkg="deck_landing" type="nodelet_container" name="$(arg manager)"
          output="screen" required="true"/>
  </group>
  <group unless="$(arg ardrone)">
    <node unless="$(arg container)" pkg="nodelet" type="nodelet" name="simulator"
          args="load deck_landing/Simulator $(arg manager)" output="screen" required="true"/>
    <param if="$(arg container)" name="$(arg manager)/nodelets/simulator" value="deck_landing/Simulator"/>
  </group>
  <!-- ardrone: loaded with `nodelet load` into either kind of manager (a container's list has no
       namespaces) -->
  <group if="$(arg ardrone)">
    <node ns="sim" pkg="nodelet" type="nodelet" name="simulator"
          args="load deck_landing/Simulator /$(arg manager)" output="screen" required="true"/>
    <node pkg="nodelet" type="nodelet" name="ardrone_driver"
          args="load deck_landing/ArdroneDriverSim $(arg manager)" output="screen" required="true">
      <rosparam command="load" file="$(find deck_landing)/config/ardrone_driver_sim.yaml"/>
      <param name="hold_subscribers" value="$(arg ardrone_hold_subscribers)"/>
      <rosparam param="hold_until_advertised" subst_value="true">$(arg ardrone_hold_until_advertised)</rosparam>
      <param name="lost_toggles" value="$(arg ardrone_lost_toggles)"/>
      <param name="video_channel" value="$(eval 1 if camera_channel == 'bottom' else 0)"/>
    </node>
  </group>
  <!-- The simulator's private parameters, the same with either way of loading it. -->
  <group ns="$(eval 'sim/simulator' if ardrone else 'simulator')">
    <rosparam command="load" file="$(find deck_landing)/config/sim.yaml"/>
    <param name="scenario" value="$(arg scenario)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="mode" value="$(arg mode)"/>
    <param name="real_time_factor" value="$(arg rate)"/>
    <param name="duration_s" value="$(arg duration)"/>
    <param name="lockstep_timeout_s" value="$(arg lockstep_timeout)"/>
    <param name="hold_until_connected" value="$(arg hold_until_connected)"/>
    <param name="body_from_truth" value="$(arg body_from_truth)"/>
    <param name="camera_channel" value="$(arg camera_channel)"/>
    <rosparam param="hold_until_subscribed" subst_value="true">$(arg hold_until_subscribed)</rosparam>
  </group>
  <!-- the pad and the drone drawn in the truth frames (rviz moves them with tf) -->
  <node if="$(arg rviz)" pkg="deck_landing" type="scene_markers" name="scene_markers"/>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(find deck_landing)/rviz/sim.rviz"/>
</launch>
