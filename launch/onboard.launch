<!-- The drone's side of the mission: what the AR.Drone itself provides (cameras, IMU, sonar, the
     inner loops that take AttitudeCommand). Here the simulator stands in for it; with a real drone
     this file would start its driver instead. Run it with ground.launch, on one machine or two
     (split_landing.launch). Arguments as sim.launch's, plus:
       machine   roslaunch <machine> to run on ("" = this one) -->
<launch>
  <arg name="scenario" default="$(find deck_landing)/config/scenarios/demo.yaml"/>
  <arg name="seed" default="-1"/>
  <arg name="rate" default="1.0"/>  <!-- real-time factor; 0 runs in lockstep -->
  <arg name="duration" default="0.0"/>
  <arg name="lockstep_timeout" default="1.0"/>
  <arg name="manager" default="deck_landing_drone_manager"/>
  <arg name="start_manager" default="true"/>
  <arg name="machine" default=""/>

  <param name="/use_sim_time" value="true"/>
  <node if="$(arg start_manager)" machine="$(arg machine)" pkg="nodelet" type="nodelet"
        name="$(arg manager)" args="manager" output="screen" required="true"/>
  <node machine="$(arg machine)" pkg="nodelet" type="nodelet" name="simulator"
        args="load deck_landing/Simulator $(arg manager)" output="screen" required="true">
    <rosparam command="load" file="$(find deck_landing)/config/sim.yaml"/>
    <param name="scenario" value="$(arg scenario)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="mode" value="$(eval 'lockstep' if float(arg('rate')) == 0.0 else 'paced')"/>
    <param name="real_time_factor" value="$(eval arg('rate') if float(arg('rate')) > 0.0 else 1.0)"/>
    <param name="duration_s" value="$(arg duration)"/>
    <param name="lockstep_timeout_s" value="$(arg lockstep_timeout)"/>
    <param name="hold_until_connected" value="true"/>
  </node>
</launch>
