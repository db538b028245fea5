<!-- The package's nodelets. Every part adds its own <library> entry. -->
<class_libraries>
  <library path="lib/libdeck_landing_tf_ros">
    <class name="deck_landing/FrameBroadcaster" type="deck_landing::FrameBroadcasterNodelet"
           base_class_type="nodelet::Nodelet">
      <description>Broadcasts the estimated tf N -> L -> B from deck_landing/StateEstimate.</description>
    </class>
  </library>
  <library path="lib/libdeck_sim_ros">
    <class name="deck_landing/Simulator" type="deck_sim::SimulatorNodelet" base_class_type="nodelet::Nodelet">
      <description>Bullet drone-and-deck simulator: cameras, IMU, sonar, ground truth, tf and /clock.</description>
    </class>
  </library>
  <library path="lib/libdeck_landing_vision_ros">
    <class name="deck_landing/HSignDetector" type="deck_landing::HSignDetectorNodelet"
           base_class_type="nodelet::Nodelet">
      <description>Finds the pad's 'H' in bottom_camera/image_raw; publishes h_detection.</description>
    </class>
    <class name="deck_landing/LedDetector" type="deck_landing::LedDetectorNodelet"
           base_class_type="nodelet::Nodelet">
      <description>Finds the pad's red LEDs in front_camera/image_raw; publishes led_detection.</description>
    </class>
  </library>
  <library path="lib/libdeck_landing_mission_ros">
    <class name="deck_landing/Mission" type="deck_landing::MissionNodelet"
           base_class_type="nodelet::Nodelet">
      <description>The mission state machine: takeoff, search, approach, hover, land, with the
        go-around and hold failure paths; loads the approach and landing controller plugins.</description>
    </class>
  </library>
  <library path="lib/libdeck_landing_estimation_ros">
    <class name="deck_landing/Estimator" type="deck_landing::EstimatorNodelet"
           base_class_type="nodelet::Nodelet">
      <description>The shared estimator (approach geometry, KF1, KF2): imu, sonar, led_detection,
        h_detection and camera_info in, deck_landing/StateEstimate out.</description>
    </class>
  </library>
  <library path="lib/libdeck_landing_bridge_ros">
    <class name="deck_landing/ArdroneBridge" type="deck_landing::ArdroneBridgeNodelet"
           base_class_type="nodelet::Nodelet">
      <description>Bridge to the ardrone_autonomy driver: AttitudeCommand to cmd_vel (scaled,
        clamped, the driver's signs), takeoff/land/reset, camera_channel to togglecam (tracked and
        retried), the driver's IMU, altitude and images to the estimator and the detectors, and a
        watchdog that commands the hover.</description>
    </class>
    <class name="deck_landing/BagReplay" type="deck_landing::BagReplayNodelet"
           base_class_type="nodelet::Nodelet">
      <description>Plays a bag of the ardrone_autonomy driver's topics to the ground side, in
        lockstep with its estimates (or paced), with /clock from the messages' stamps.</description>
    </class>
    <class name="deck_landing/BagRecord" type="deck_landing::BagRecordNodelet"
           base_class_type="nodelet::Nodelet">
      <description>Records topics to a bag from inside the nodelet manager, every message in the
        order this process delivers it (a lockstep run outpaces rosbag record).</description>
    </class>
  </library>
  <library path="lib/libdeck_sim_ardrone_driver_ros">
    <class name="deck_landing/ArdroneDriverSim" type="deck_sim::ArdroneDriverSimNodelet"
           base_class_type="nodelet::Nodelet">
      <description>The ardrone_autonomy driver's interface (cmd_vel, ardrone/takeoff, land, reset,
        togglecam, ardrone/imu, odometry, images) over the simulator's own topics.</description>
    </class>
  </library>
</class_libraries>
