<!-- The ground side on a recorded flight: a bag of the ardrone_autonomy driver's topics
     (ardrone/imu, ardrone/odometry, ardrone/front/* and ardrone/bottom/* image_raw and
     camera_info) is played by deck_landing/BagReplay into ground.launch's nodelet manager
     (interface:=ardrone, togglecam off), and the estimate and the commands the mission would have
     sent are written to OUT, with plots (docs/ardrone.md).
       roslaunch deck_landing replay.launch bag:=flight.bag out:=results/replay
     Record such a bag from a real drone (or from sim_landing.launch interface:=ardrone) with
       rosbag record -O flight.bag /ardrone/imu /ardrone/odometry /ardrone/front/image_raw \
         /ardrone/front/camera_info /ardrone/bottom/image_raw /ardrone/bottom/camera_info
     Arguments:
       bag      the bag to play                       out   where to write ("": nothing written)
       mode     lockstep (each image waits for its estimate; the same estimates every run) or paced
       rate     paced: recorded seconds per wall second
       video_latency  the images' delay taken off their stamps [s] (as when the bag was flown)
       land     false: the mission hovers over the H (its commands are written either way)
       answer_timeout  lockstep: wall seconds an image waits for its estimate before the replay
                goes on (then the estimates depend on the machine's speed) -->
<launch>
  <arg name="bag"/>
  <arg name="out" default=""/>
  <arg name="mode" default="lockstep"/>
  <arg name="rate" default="1.0"/>
  <arg name="video_latency" default="0.1"/>
  <arg name="land" default="true"/>
  <arg name="answer_timeout" default="2.0"/>
  <arg name="manager" default="deck_landing_replay_manager"/>

  <param name="/use_sim_time" value="true"/>
  <include file="$(find deck_landing)/launch/ground.launch">
    <arg name="manager" value="$(arg manager)"/>
    <arg name="interface" value="ardrone"/>
    <arg name="toggle_camera" value="false"/>
    <arg name="video_latency" value="$(arg video_latency)"/>
    <arg name="land" value="$(arg land)"/>
  </include>
  <node pkg="nodelet" type="nodelet" name="bag_replay"
        args="load deck_landing/BagReplay $(arg manager)" output="screen" required="true">
    <rosparam command="load" file="$(find deck_landing)/config/bag_replay.yaml"/>
    <param name="bag" value="$(arg bag)"/>
    <param name="mode" value="$(arg mode)"/>
    <param name="rate" value="$(arg rate)"/>
    <param name="answer_timeout_s" value="$(arg answer_timeout)"/>
    <param name="wait_for_listeners" value="$(eval 1 if out else 0)"/>
  </node>
  <node if="$(eval out != '')" pkg="deck_landing" type="replay_recorder" name="replay_recorder"
        output="screen" required="true">
    <param name="out" value="$(arg out)"/>
  </node>
</launch>
