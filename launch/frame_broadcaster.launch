<!-- The estimated frames N -> L -> B from deck_landing/StateEstimate, in a nodelet manager.
     Use manager:=NAME to load it into an existing manager instead of starting one. -->
<launch>
  <arg name="manager" default="deck_landing_manager"/>
  <arg name="start_manager" default="true"/>
  <arg name="state_estimate" default="state_estimate"/>

  <node if="$(arg start_manager)" pkg="nodelet" type="nodelet" name="$(arg manager)"
        args="manager" output="screen"/>
  <node pkg="nodelet" type="nodelet" name="frame_broadcaster"
        args="load deck_landing/FrameBroadcaster $(arg manager)" output="screen">
    <rosparam command="load" file="$(find deck_landing)/config/frame_broadcaster.yaml"/>
    <remap from="state_estimate" to="$(arg state_estimate)"/>
  </node>
</launch>
