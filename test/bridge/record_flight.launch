<!-- A short flight through the simulated ardrone_autonomy driver, recorded to BAG by
     deck_landing/BagRecord in the nodelet manager (lossless at lockstep speed): the driver's
     topics and the live state_estimate (test_replay.py replays it). The bag appears once
     DURATION simulated seconds are recorded; the launch then keeps running until stopped. -->
<launch>
  <arg name="bag"/>
  <arg name="duration" default="8.0"/>
  <include file="$(find deck_landing)/launch/sim_landing.launch">
    <arg name="scenario" value="$(find deck_landing)/config/scenarios/landing_stationary.yaml"/>
    <arg name="rviz" value="false"/>
    <arg name="rate" value="0"/>
    <arg name="interface" value="ardrone"/>
    <!-- strictly in lockstep however loaded the machine: the replay is compared with this run -->
    <arg name="lockstep_timeout" value="60.0"/>
    <!-- the clock runs once the recorder and the bridge have subscribed (each then advertises a
         topic: in one process the driver's subscriber counts cannot tell the two apart) -->
    <arg name="ardrone_hold_until_advertised" value="[flight_recorder/done, ardrone_bridge/driver_connected]"/>
  </include>
  <node pkg="nodelet" type="nodelet" name="flight_recorder"
        args="load deck_landing/BagRecord deck_landing_manager" output="screen" required="true">
    <param name="bag" value="$(arg bag)"/>
    <param name="duration_s" value="$(arg duration)"/>
    <rosparam param="topics">
      [[ardrone/imu, sensor_msgs/Imu], [ardrone/odometry, nav_msgs/Odometry],
       [ardrone/front/image_raw, sensor_msgs/Image], [ardrone/front/camera_info, sensor_msgs/CameraInfo],
       [ardrone/bottom/image_raw, sensor_msgs/Image], [ardrone/bottom/camera_info, sensor_msgs/CameraInfo],
       [state_estimate, deck_landing/StateEstimate]]
    </rosparam>
  </node>
</launch>
