<!-- Flight controllers: plugins of deck_landing::FlightController
     (include/deck_landing/control/flight_controller.h). The mission loads them by these names.
     Another package adds its own controllers by exporting its own file with
     <export><deck_landing plugin="${prefix}/my_controllers.xml"/></export>. -->
<class_libraries>
  <library path="lib/libdeck_landing_control_ros">
    <class name="deck_landing/PidApproachController" type="deck_landing::PidApproachController"
           base_class_type="deck_landing::FlightController">
      <description>Approach stage (paper Sec. 4.4.2): PID on the heading to the LEDs through the
        yaw rate, forward pitch only while the heading is within 5 degrees, descent while the LEDs
        near the image border but never below 1 m; finished when l &lt; 0.</description>
    </class>
    <class name="deck_landing/PidLandingController" type="deck_landing::PidLandingController"
           base_class_type="deck_landing::FlightController">
      <description>Hovering and landing stage (paper Sec. 5.3): PIDs on x_b, y_b and gamma, altitude
        planner z_d = c (hover) or c - q t (land); finished (land) at the commit height.</description>
    </class>
  </library>
</class_libraries>
