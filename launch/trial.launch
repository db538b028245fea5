<!-- One recorded trial: sim_landing.launch in lockstep without rviz, and the trial recorder, which
     ends the launch when the mission has landed, aborted or run out of time.
       roslaunch deck_landing trial.launch scenario:=FILE seed:=N out:=DIR -->
<launch>
  <arg name="scenario"/>
  <arg name="seed" default="-1"/>
  <arg name="out"/>
  <arg name="timeout" default="150.0"/>  <!-- simulated seconds -->
  <arg name="lockstep_timeout" default="1.0"/>
  <arg name="land" default="true"/>      <!-- false: hover over the H (the hover experiments) -->
  <arg name="hover_s" default="0.0"/>    <!-- > 0: end after this long in the hover phase [sim s] -->
  <arg name="bag" default="false"/>      <!-- record the sensor inputs and the mission's outputs to
                                              OUT/trial.bag (the truth and estimate: trial.csv) -->
  <!-- every nodelet in one nodelet_container process: no `nodelet load` process of its own, each
       registering with the master and following /clock -->
  <arg name="container" default="true"/>
  <!-- > 0: the simulator's clock stops at this simulated time and the trial hangs (what
       scripts/run_trial's clock watchdog is tested on) [s] -->
  <arg name="duration" default="0.0"/>
  <!-- false: no velocity hold, the search turns in place (ground.launch) -->
  <arg name="velocity_hold" default="true"/>

  <include file="$(find deck_landing)/launch/sim_landing.launch">
    <arg name="scenario" value="$(arg scenario)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="rviz" value="false"/>
    <arg name="rate" value="0"/>
    <arg name="lockstep_timeout" value="$(arg lockstep_timeout)"/>
    <arg name="land" value="$(arg land)"/>
    <arg name="container" value="$(arg container)"/>
    <arg name="duration" value="$(arg duration)"/>
    <arg name="velocity_hold" value="$(arg velocity_hold)"/>
    <!-- The recorder's truth, over TCP from a process of its own: an approach can be over before
         its subscription connects if the clock does not wait for it. -->
    <arg name="hold_until_subscribed" value="[ground_truth/drone, ground_truth/deck]"/>
  </include>
  <node pkg="deck_landing" type="trial_recorder" name="trial_recorder" required="true" output="screen">
    <param name="out" value="$(arg out)"/>
    <param name="timeout" value="$(arg timeout)"/>
    <param name="hover_s" value="$(arg hover_s)"/>
    <param name="scenario" value="$(arg scenario)"/>
    <param name="seed" value="$(arg seed)"/>
  </node>
  <node if="$(arg bag)" pkg="rosbag" type="record" name="trial_bag"
        args="-O $(arg out)/trial.bag /mission_status /cmd /camera_channel /led_detection
              /h_detection /imu /sonar"/>
</launch>
