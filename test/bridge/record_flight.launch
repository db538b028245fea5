<!-- A short flight through the simulated ardrone_autonomy driver, recorded to BAG: the driver's
     topics and the live state_estimate (test_replay.py replays it). -->
<launch>
  <arg name="bag"/>
  <arg name="duration" default="8.0"/>  <!-- simulated seconds recorded -->
  <include file="$(find deck_landing)/launch/sim_landing.launch">
    <arg name="scenario" value="$(find deck_landing)/config/scenarios/landing_stationary.yaml"/>
    <arg name="rviz" value="false"/>
    <arg name="rate" value="0"/>
    <arg name="interface" value="ardrone"/>
    <!-- the bridge and the recorder: the clock runs once both have subscribed -->
    <arg name="ardrone_hold_subscribers" value="2"/>
  </include>
  <node pkg="rosbag" type="record" name="flight_recorder" required="true"
        args="--duration=$(arg duration) -O $(arg bag) /ardrone/imu /ardrone/odometry
              /ardrone/front/image_raw /ardrone/front/camera_info /ardrone/bottom/image_raw
              /ardrone/bottom/camera_info /state_estimate"/>
</launch>
