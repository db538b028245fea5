# Bridge: the ardrone_autonomy driver's conventions, the watchdog and the video channel tracker
# (ROS-free), the deck_landing/ArdroneBridge nodelet around them, and the deck_landing/BagReplay
# nodelet that plays a recorded flight of the driver's topics to the ground side.
deck_landing_core_library(deck_landing_bridge_core
  ardrone_conventions.cpp
  link_monitor.cpp)
target_link_libraries(deck_landing_bridge_core deck_landing_geometry_core)
install(TARGETS deck_landing_bridge_core
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})

deck_landing_core_gtest(test_bridge_core
  ${PROJECT_SOURCE_DIR}/test/bridge/test_ardrone_conventions.cpp
  ${PROJECT_SOURCE_DIR}/test/bridge/test_link_monitor.cpp)
if(TARGET test_bridge_core)
  target_link_libraries(test_bridge_core deck_landing_bridge_core)
endif()

# The deck_landing/ArdroneBridge and deck_landing/BagReplay nodelets.
find_package(rosbag REQUIRED)
deck_landing_ros_library(deck_landing_bridge_ros
  ardrone_bridge_ros.cpp
  ardrone_bridge_nodelet.cpp
  bag_replay.cpp
  bag_record.cpp)
target_include_directories(deck_landing_bridge_ros SYSTEM PUBLIC ${rosbag_INCLUDE_DIRS})
target_link_libraries(deck_landing_bridge_ros deck_landing_bridge_core ${rosbag_LIBRARIES})

# The simulated driver (deck_landing/ArdroneDriverSim) belongs to the simulator's side; it is
# built here, beside the conventions it shares with the bridge.
deck_landing_ros_library(deck_sim_ardrone_driver_ros
  ${PROJECT_SOURCE_DIR}/src/deck_sim/ardrone_driver_sim.cpp
  ${PROJECT_SOURCE_DIR}/src/deck_sim/ardrone_driver_sim_nodelet.cpp)
target_include_directories(deck_sim_ardrone_driver_ros SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
target_link_libraries(deck_sim_ardrone_driver_ros deck_landing_bridge_core ${OpenCV_LIBS})

catkin_install_python(PROGRAMS ${PROJECT_SOURCE_DIR}/scripts/replay_recorder
  ${PROJECT_SOURCE_DIR}/scripts/replay_plots.py
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  # Through the bridge on the simulated driver: a landing, and a recorded flight replayed.
  add_rostest(${PROJECT_SOURCE_DIR}/test/bridge/landing_ardrone.test
    DEPENDENCIES test_closed_loop_node deck_landing_bridge_ros deck_sim_ardrone_driver_ros)
  add_rostest(${PROJECT_SOURCE_DIR}/test/bridge/replay.test
    DEPENDENCIES deck_landing_bridge_ros deck_sim_ardrone_driver_ros)
endif()

if(CATKIN_ENABLE_TESTING)
  # The field list against config/ardrone_bridge.yaml (no roscore: the list is plain data).
  catkin_add_gtest(test_bridge_config ${PROJECT_SOURCE_DIR}/test/bridge/test_bridge_config.cpp)
  if(TARGET test_bridge_config)
    target_include_directories(test_bridge_config PRIVATE ${PROJECT_SOURCE_DIR}/include)
    target_include_directories(test_bridge_config SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
    add_dependencies(test_bridge_config ${PROJECT_NAME}_generate_messages_cpp)
    target_link_libraries(test_bridge_config deck_landing_bridge_ros yaml-cpp GTest::gtest_main)
    target_compile_definitions(test_bridge_config PRIVATE
      DECK_LANDING_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")
  endif()

  add_rostest_gtest(test_bridge_node
    ${PROJECT_SOURCE_DIR}/test/bridge/bridge_startup.test
    ${PROJECT_SOURCE_DIR}/test/bridge/test_bridge_node.cpp)
  if(TARGET test_bridge_node)
    target_include_directories(test_bridge_node PRIVATE ${PROJECT_SOURCE_DIR}/include)
    target_include_directories(test_bridge_node SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
    add_dependencies(test_bridge_node ${PROJECT_NAME}_generate_messages_cpp)
    target_link_libraries(test_bridge_node deck_landing_bridge_ros ${catkin_LIBRARIES})
  endif()
endif()
