# Mission: the ROS-free state machine and the deck_landing/Mission nodelet around it.
deck_landing_core_library(deck_landing_mission_core
  area_search.cpp
  deck_pursuit.cpp
  deck_velocity.cpp
  state_machine.cpp)
target_link_libraries(deck_landing_mission_core deck_landing_control_core)
install(TARGETS deck_landing_mission_core
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})

deck_landing_ros_library(deck_landing_mission_ros
  mission_ros.cpp
  mission_nodelet.cpp)
target_link_libraries(deck_landing_mission_ros deck_landing_mission_core)

deck_landing_core_gtest(test_mission_core
  ${PROJECT_SOURCE_DIR}/test/mission/test_state_machine.cpp
  ${PROJECT_SOURCE_DIR}/test/mission/test_area_search.cpp
  ${PROJECT_SOURCE_DIR}/test/mission/test_deck_velocity.cpp
  ${PROJECT_SOURCE_DIR}/test/mission/test_deck_pursuit.cpp)
if(TARGET test_mission_core)
  target_link_libraries(test_mission_core deck_landing_mission_core)
endif()

if(CATKIN_ENABLE_TESTING)
  # The field lists against config/mission.yaml (no roscore: the wrapper's list is plain data).
  catkin_add_gtest(test_mission_config ${PROJECT_SOURCE_DIR}/test/mission/test_mission_config.cpp)
  if(TARGET test_mission_config)
    target_include_directories(test_mission_config PRIVATE ${PROJECT_SOURCE_DIR}/include)
    target_include_directories(test_mission_config SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
    add_dependencies(test_mission_config ${PROJECT_NAME}_generate_messages_cpp)
    target_link_libraries(test_mission_config deck_landing_mission_ros deck_landing_mission_core
      yaml-cpp GTest::gtest_main)
    target_compile_definitions(test_mission_config PRIVATE
      DECK_LANDING_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")
  endif()

  # The nodelet through a whole scripted mission.
  add_rostest_gtest(test_mission_node
    ${PROJECT_SOURCE_DIR}/test/mission/mission.test
    ${PROJECT_SOURCE_DIR}/test/mission/test_mission.cpp)
  # Start-up: parameters and controller names, the Mission class built in the test process.
  add_rostest_gtest(test_mission_startup_node
    ${PROJECT_SOURCE_DIR}/test/mission/mission_startup.test
    ${PROJECT_SOURCE_DIR}/test/mission/test_mission_startup.cpp)
  foreach(test_target test_mission_node test_mission_startup_node)
    if(TARGET ${test_target})
      target_include_directories(${test_target} PRIVATE ${PROJECT_SOURCE_DIR}/include)
      target_include_directories(${test_target} SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
      add_dependencies(${test_target} ${PROJECT_NAME}_generate_messages_cpp
        deck_landing_mission_ros deck_landing_control_ros)
      target_link_libraries(${test_target} ${catkin_LIBRARIES})
    endif()
  endforeach()
  if(TARGET test_mission_startup_node)
    target_link_libraries(test_mission_startup_node deck_landing_mission_ros)
  endif()
endif()
