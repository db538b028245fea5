# Frame geometry shared by the simulator, the detectors and the estimator (ROS-free).
deck_landing_core_library(deck_landing_geometry_core
  frames.cpp
  bottom_camera.cpp
  front_camera.cpp)

install(TARGETS deck_landing_geometry_core
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})

deck_landing_core_gtest(test_geometry
  ${PROJECT_SOURCE_DIR}/test/geometry/test_frames.cpp
  ${PROJECT_SOURCE_DIR}/test/geometry/test_bottom_camera.cpp
  ${PROJECT_SOURCE_DIR}/test/geometry/test_front_camera.cpp)
if(TARGET test_geometry)
  target_link_libraries(test_geometry deck_landing_geometry_core)
endif()
