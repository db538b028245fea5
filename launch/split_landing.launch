<!-- The mission split the way the paper ran it: the drone (here the simulator) on one machine, the
     ground computer's detectors, estimator and mission on another; images, IMU and sonar travel to
     the ground and commands back over the network (TCPROS), not by pointer in one manager.
       roslaunch deck_landing split_landing.launch drone:=drone.local ground:=localhost
     Both addresses default to this machine (a loopback test of the split). A remote machine needs
     password-less ssh, this package built there, and an env-loader script that sources its
     workspace (env_loader; e.g. /home/me/ws/devel/env.sh). ROS_MASTER_URI and ROS_IP (or
     ROS_HOSTNAME) must name addresses the other machine can reach. -->
<launch>
  <arg name="drone" default="localhost"/>
  <arg name="ground" default="localhost"/>
  <arg name="env_loader" default="$(find deck_landing)/scripts/env_loader.sh"/>
  <arg name="scenario" default="$(find deck_landing)/config/scenarios/demo.yaml"/>
  <arg name="seed" default="-1"/>
  <arg name="rate" default="1.0"/>
  <arg name="land" default="true"/>
  <arg name="rviz" default="$(eval optenv('DISPLAY', '') != '')"/>

  <machine name="drone" address="$(arg drone)" env-loader="$(arg env_loader)"/>
  <machine name="ground" address="$(arg ground)" env-loader="$(arg env_loader)"/>

  <include file="$(find deck_landing)/launch/onboard.launch">
    <arg name="machine" value="drone"/>
    <arg name="scenario" value="$(arg scenario)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="rate" value="$(arg rate)"/>
  </include>
  <include file="$(find deck_landing)/launch/ground.launch">
    <arg name="machine" value="ground"/>
    <arg name="land" value="$(arg land)"/>
  </include>
  <!-- the pad and the drone drawn in the truth frames (rviz moves them with tf) -->
  <node if="$(arg rviz)" machine="ground" pkg="deck_landing" type="scene_markers" name="scene_markers"/>
  <node if="$(arg rviz)" machine="ground" pkg="rviz" type="rviz" name="rviz"
        args="-d $(find deck_landing)/rviz/deck_landing.rviz"/>
</launch>
