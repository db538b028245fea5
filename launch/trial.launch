<!-- One recorded trial: sim_landing.launch in lockstep without rviz, and the trial recorder, which
     ends the launch when the mission has landed, aborted or run out of time.
       roslaunch deck_landing trial.launch scenario:=FILE seed:=N out:=DIR -->
<launch>
  <arg name="scenario"/>
  <arg name="seed" default="-1"/>
  <arg name="out"/>
  <arg name="timeout" default="150.0"/>  <!-- simulated seconds -->
  <arg name="lockstep_timeout" default="1.0"/>

  <include file="$(find deck_landing)/launch/sim_landing.launch">
    <arg name="scenario" value="$(arg scenario)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="rviz" value="false"/>
    <arg name="rate" value="0"/>
    <arg name="lockstep_timeout" value="$(arg lockstep_timeout)"/>
  </include>
  <node pkg="deck_landing" type="trial_recorder" name="trial_recorder" required="true" output="screen">
    <param name="out" value="$(arg out)"/>
    <param name="timeout" value="$(arg timeout)"/>
    <param name="scenario" value="$(arg scenario)"/>
    <param name="seed" value="$(arg seed)"/>
  </node>
</launch>
