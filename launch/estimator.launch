<!-- The shared estimator and the FrameBroadcaster (tf N -> L -> B from its state_estimate), in a
     nodelet manager. Use manager:=NAME start_manager:=false to load them into an existing one. -->
<launch>
  <arg name="manager" default="deck_landing_manager"/>
  <arg name="start_manager" default="true"/>
  <arg name="approach_model" default="exact"/>   <!-- exact or paper (Eqs. 14-18) -->
  <arg name="tf" default="true"/>                <!-- also start the FrameBroadcaster -->
  <arg name="h_centre_in_inertial" default="[0.0, 0.0, 0.0]"/>  <!-- H centre in N [m] -->

  <node if="$(arg start_manager)" pkg="nodelet" type="nodelet" name="$(arg manager)"
        args="manager" output="screen"/>
  <node pkg="nodelet" type="nodelet" name="estimator"
        args="load deck_landing/Estimator $(arg manager)" output="screen">
    <rosparam command="load" file="$(find deck_landing)/config/estimator.yaml"/>
    <param name="approach_model" value="$(arg approach_model)"/>
  </node>
  <node if="$(arg tf)" pkg="nodelet" type="nodelet" name="frame_broadcaster"
        args="load deck_landing/FrameBroadcaster $(arg manager)" output="screen">
    <rosparam command="load" file="$(find deck_landing)/config/frame_broadcaster.yaml"/>
    <rosparam param="h_centre_in_inertial" subst_value="true">$(arg h_centre_in_inertial)</rosparam>
  </node>
</launch>
