# nodelet_container: a nodelet manager that loads the nodelets of its ~nodelets parameter itself.
add_executable(nodelet_container nodelet_container.cpp)
target_include_directories(nodelet_container SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(nodelet_container ${catkin_LIBRARIES})
deck_landing_warnings(nodelet_container)
install(TARGETS nodelet_container RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  add_rostest_gtest(test_nodelet_container_node
    ${PROJECT_SOURCE_DIR}/test/tools/nodelet_container.test
    ${PROJECT_SOURCE_DIR}/test/tools/test_nodelet_container.cpp)
  if(TARGET test_nodelet_container_node)
    target_include_directories(test_nodelet_container_node PRIVATE ${PROJECT_SOURCE_DIR}/include)
    target_include_directories(test_nodelet_container_node SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
    add_dependencies(test_nodelet_container_node ${PROJECT_NAME}_generate_messages_cpp
      nodelet_container deck_landing_tf_ros)
    target_link_libraries(test_nodelet_container_node ${catkin_LIBRARIES})
    target_compile_definitions(test_nodelet_container_node PRIVATE
      NODELET_CONTAINER_PATH="$<TARGET_FILE:nodelet_container>")
  endif()
endif()

# fuzz_core: the seeded fuzzing harness of the ROS-free cores (`make fuzz`; a short run in the tests).
add_executable(fuzz_core fuzz_core.cpp)
target_link_libraries(fuzz_core deck_landing_estimation_core deck_landing_vision_core deck_sim_core)
deck_landing_warnings(fuzz_core)
if(CATKIN_ENABLE_TESTING)
  deck_landing_core_gtest(test_fuzz_core ${PROJECT_SOURCE_DIR}/test/tools/test_fuzz_core.cpp)
  if(TARGET test_fuzz_core)
    add_dependencies(test_fuzz_core fuzz_core)
    target_compile_definitions(test_fuzz_core PRIVATE
      FUZZ_CORE_PATH="$<TARGET_FILE:fuzz_core>"
      DECK_LANDING_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  endif()
endif()

# scene_markers: the pad and the drone drawn for rviz, in the truth frames.
deck_landing_ros_library(deck_landing_tools_ros scene_markers.cpp)
target_link_libraries(deck_landing_tools_ros deck_landing_pad_core)
add_executable(scene_markers scene_markers_node.cpp)
target_link_libraries(scene_markers deck_landing_tools_ros)
deck_landing_warnings(scene_markers)
install(TARGETS scene_markers RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_scene_markers ${PROJECT_SOURCE_DIR}/test/tools/test_scene_markers.cpp)
  if(TARGET test_scene_markers)
    target_link_libraries(test_scene_markers deck_landing_tools_ros GTest::gtest_main)
  endif()
endif()
