# Closed-loop rostests: the whole mission in the simulator, judged by its ground truth.
if(CATKIN_ENABLE_TESTING)
  add_executable(test_closed_loop_node EXCLUDE_FROM_ALL test_closed_loop.cpp)
  target_include_directories(test_closed_loop_node PRIVATE ${PROJECT_SOURCE_DIR}/include)
  target_include_directories(test_closed_loop_node SYSTEM PRIVATE ${catkin_INCLUDE_DIRS}
    ${EIGEN3_INCLUDE_DIRS})
  target_link_libraries(test_closed_loop_node ${catkin_LIBRARIES} deck_landing_geometry_core
    yaml-cpp GTest::gtest)
  target_compile_definitions(test_closed_loop_node PRIVATE
    DECK_LANDING_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")
  add_dependencies(test_closed_loop_node ${PROJECT_NAME}_generate_messages_cpp)
  add_dependencies(tests test_closed_loop_node)
  foreach(trial approach_landing_moving landing_stationary hover_stationary hover_moving
      split_landing approach_leds_hidden landing_h_hidden landing_breeze approach_far
      search_area_exhausted deck_underway)
    add_rostest(${CMAKE_CURRENT_SOURCE_DIR}/${trial}.test DEPENDENCIES test_closed_loop_node)
  endforeach()
  add_rostest(${CMAKE_CURRENT_SOURCE_DIR}/landing_under_way.test)
endif()
