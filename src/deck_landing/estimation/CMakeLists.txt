# The shared estimator: ROS-free core (approach filter, KF1, KF2, Estimator), its ROS wrapper and
# nodelet, and their tests.
deck_landing_core_library(deck_landing_estimation_core
  filters.cpp
  imu_history.cpp
  measurement_models.cpp
  estimator.cpp)
target_link_libraries(deck_landing_estimation_core deck_landing_geometry_core)
install(TARGETS deck_landing_estimation_core
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})

# Benchmark (built, not a test): the cost per input, as JSON lines for scripts/bench.
add_executable(bench_estimator bench_estimator.cpp)
target_link_libraries(bench_estimator deck_landing_estimation_core)
deck_landing_warnings(bench_estimator)
install(TARGETS bench_estimator RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

deck_landing_core_gtest(test_estimation_filters
  ${PROJECT_SOURCE_DIR}/test/estimation/test_filters.cpp)
if(TARGET test_estimation_filters)
  target_link_libraries(test_estimation_filters deck_landing_estimation_core)
endif()

deck_landing_core_gtest(test_estimation_models
  ${PROJECT_SOURCE_DIR}/test/estimation/test_imu_history.cpp
  ${PROJECT_SOURCE_DIR}/test/estimation/test_measurement_models.cpp)
if(TARGET test_estimation_models)
  target_link_libraries(test_estimation_models deck_landing_estimation_core)
endif()

deck_landing_core_gtest(test_estimator
  ${PROJECT_SOURCE_DIR}/test/estimation/test_estimator.cpp
  ${PROJECT_SOURCE_DIR}/test/estimation/synthetic.cpp)
if(TARGET test_estimator)
  target_link_libraries(test_estimator deck_landing_estimation_core)
endif()

# The ROS wrapper and its nodelet.
deck_landing_ros_library(deck_landing_estimation_ros
  estimator_ros.cpp
  estimator_nodelet.cpp)
target_link_libraries(deck_landing_estimation_ros deck_landing_estimation_core)

if(CATKIN_ENABLE_TESTING)
  # The field lists against config/estimator.yaml (no roscore: the wrapper's list is plain data).
  catkin_add_gtest(test_estimator_config ${PROJECT_SOURCE_DIR}/test/estimation/test_estimator_config.cpp)
  if(TARGET test_estimator_config)
    target_include_directories(test_estimator_config PRIVATE ${PROJECT_SOURCE_DIR}/include)
    target_include_directories(test_estimator_config SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
    add_dependencies(test_estimator_config ${PROJECT_NAME}_generate_messages_cpp)
    target_link_libraries(test_estimator_config deck_landing_estimation_ros deck_landing_estimation_core
      yaml-cpp GTest::gtest_main)
    target_compile_definitions(test_estimator_config PRIVATE
      DECK_LANDING_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")
  endif()

  # camera_info <-> the camera models (no roscore: the messages are plain structs).
  catkin_add_gtest(test_camera_info ${PROJECT_SOURCE_DIR}/test/estimation/test_camera_info.cpp)
  if(TARGET test_camera_info)
    target_include_directories(test_camera_info PRIVATE ${PROJECT_SOURCE_DIR}/include)
    target_include_directories(test_camera_info SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
    target_link_libraries(test_camera_info deck_landing_geometry_core GTest::gtest_main)
  endif()

  add_rostest_gtest(test_estimator_node
    ${PROJECT_SOURCE_DIR}/test/estimation/estimator.test
    ${PROJECT_SOURCE_DIR}/test/estimation/test_estimator_node.cpp)
  if(TARGET test_estimator_node)
    target_include_directories(test_estimator_node PRIVATE ${PROJECT_SOURCE_DIR}/include)
    target_include_directories(test_estimator_node SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
    add_dependencies(test_estimator_node ${PROJECT_NAME}_generate_messages_cpp
      deck_landing_estimation_ros deck_landing_tf_ros)
    target_link_libraries(test_estimator_node ${catkin_LIBRARIES} deck_landing_estimation_ros
      deck_landing_estimation_core)
  endif()
endif()
