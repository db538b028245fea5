# Control: the ROS-free PID and the approach and landing laws, and their FlightController plugins.
deck_landing_core_library(deck_landing_control_core
  pid.cpp
  approach_law.cpp
  landing_law.cpp
  velocity_hold.cpp)
target_link_libraries(deck_landing_control_core deck_landing_geometry_core)
install(TARGETS deck_landing_control_core
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})

# The plugins deck_landing/PidApproachController and deck_landing/PidLandingController
# (controller_plugins.xml).
deck_landing_ros_library(deck_landing_control_ros
  pid_approach_controller.cpp
  pid_landing_controller.cpp)
target_link_libraries(deck_landing_control_ros deck_landing_control_core)

deck_landing_core_gtest(test_control
  ${PROJECT_SOURCE_DIR}/test/control/test_pid.cpp
  ${PROJECT_SOURCE_DIR}/test/control/test_approach_law.cpp
  ${PROJECT_SOURCE_DIR}/test/control/test_landing_law.cpp
  ${PROJECT_SOURCE_DIR}/test/control/test_controllers_config.cpp
  ${PROJECT_SOURCE_DIR}/test/control/test_toy_closed_loop.cpp
  ${PROJECT_SOURCE_DIR}/test/control/test_velocity_hold.cpp)
if(TARGET test_control)
  target_link_libraries(test_control deck_landing_control_core yaml-cpp)
  target_compile_definitions(test_control PRIVATE
    DECK_LANDING_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")
endif()

if(CATKIN_ENABLE_TESTING)
  add_rostest_gtest(test_controller_plugins_node
    ${PROJECT_SOURCE_DIR}/test/control/controller_plugins.test
    ${PROJECT_SOURCE_DIR}/test/control/test_controller_plugins.cpp)
  if(TARGET test_controller_plugins_node)
    target_include_directories(test_controller_plugins_node PRIVATE ${PROJECT_SOURCE_DIR}/include)
    target_include_directories(test_controller_plugins_node SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
    add_dependencies(test_controller_plugins_node ${PROJECT_NAME}_generate_messages_cpp
      ${PROJECT_NAME}_gencfg deck_landing_control_ros)
    target_link_libraries(test_controller_plugins_node ${catkin_LIBRARIES} deck_landing_control_core)
  endif()
endif()
