<!-- The package's nodelets. Every part adds its own <library> entry. -->
<class_libraries>
  <library path="lib/libdeck_landing_frame_broadcaster">
    <class name="deck_landing/FrameBroadcaster" type="deck_landing::FrameBroadcasterNodelet"
           base_class_type="nodelet::Nodelet">
      <description>Broadcasts the estimated tf N -> L -> B from deck_landing/StateEstimate.</description>
    </class>
  </library>
  <library path="lib/libdeck_landing_estimator">
    <class name="deck_landing/Estimator" type="deck_landing::EstimatorNodelet"
           base_class_type="nodelet::Nodelet">
      <description>The shared estimator (approach geometry, KF1, KF2): imu, sonar, led_detection,
        h_detection and camera_info in, deck_landing/StateEstimate out.</description>
    </class>
  </library>
</class_libraries>
