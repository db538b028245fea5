# The FrameBroadcaster: estimated tf N -> L -> B.
deck_landing_ros_library(deck_landing_tf_ros
  frame_broadcaster_ros.cpp
  frame_broadcaster_nodelet.cpp)
target_link_libraries(deck_landing_tf_ros deck_landing_geometry_core)

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_message_checks ${PROJECT_SOURCE_DIR}/test/tf/test_message_checks.cpp)
  if(TARGET test_message_checks)
    target_include_directories(test_message_checks PRIVATE ${PROJECT_SOURCE_DIR}/include)
    target_include_directories(test_message_checks SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
    add_dependencies(test_message_checks ${PROJECT_NAME}_generate_messages_cpp)
    target_link_libraries(test_message_checks ${catkin_LIBRARIES} GTest::gtest_main)
  endif()

  add_rostest_gtest(test_frame_broadcaster_node
    ${PROJECT_SOURCE_DIR}/test/tf/frame_broadcaster.test
    ${PROJECT_SOURCE_DIR}/test/tf/test_frame_broadcaster.cpp)
  if(TARGET test_frame_broadcaster_node)
    target_include_directories(test_frame_broadcaster_node PRIVATE ${PROJECT_SOURCE_DIR}/include)
    target_include_directories(test_frame_broadcaster_node SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
    add_dependencies(test_frame_broadcaster_node ${PROJECT_NAME}_generate_messages_cpp
      deck_landing_tf_ros)
    target_link_libraries(test_frame_broadcaster_node ${catkin_LIBRARIES} deck_landing_geometry_core
      deck_landing_tf_ros)
  endif()
endif()
