# deck_sim: the Bullet drone-and-deck simulator. A ROS-free core (deck motion, drone dynamics,
# sensors, renderer, scenarios) and the deck_landing/Simulator nodelet around it.
deck_landing_core_library(deck_sim_core
  deck_motion.cpp
  world.cpp
  sensors.cpp
  renderer.cpp
  render_queue.cpp
  scenario.cpp
  scenario_fields.cpp
  simulation.cpp
  fault_injection.cpp
  wind.cpp
  sea_state.cpp
  lockstep.cpp
  jpeg_codec.cpp)
target_include_directories(deck_sim_core SYSTEM PUBLIC ${BULLET_INCLUDE_DIRS} ${OpenCV_INCLUDE_DIRS})
# calib3d: the real camera's lens distortion (cv::undistortPoints) and the tests' projections.
# libjpeg, not imgcodecs, for the video's artefacts (jpeg_codec.h): imgcodecs would load GDAL and
# about a hundred more libraries into the simulator's process.
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs calib3d)
find_package(JPEG REQUIRED)
target_link_libraries(deck_sim_core deck_landing_geometry_core deck_landing_pad_core ${BULLET_LIBRARIES}
  opencv_core opencv_imgproc opencv_calib3d JPEG::JPEG yaml-cpp)
install(TARGETS deck_sim_core
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})

deck_landing_core_gtest(test_deck_sim_core
  ${PROJECT_SOURCE_DIR}/test/deck_sim/test_deck_motion.cpp
  ${PROJECT_SOURCE_DIR}/test/deck_sim/test_drone.cpp
  ${PROJECT_SOURCE_DIR}/test/deck_sim/test_renderer.cpp
  ${PROJECT_SOURCE_DIR}/test/deck_sim/test_scenario.cpp
  ${PROJECT_SOURCE_DIR}/test/deck_sim/test_scenario_include.cpp
  ${PROJECT_SOURCE_DIR}/test/deck_sim/test_ardrone.cpp
  ${PROJECT_SOURCE_DIR}/test/deck_sim/test_wind.cpp
  ${PROJECT_SOURCE_DIR}/test/deck_sim/test_sensor_faults.cpp
  ${PROJECT_SOURCE_DIR}/test/deck_sim/test_fault_injection.cpp
  ${PROJECT_SOURCE_DIR}/test/deck_sim/test_camera_errors.cpp
  ${PROJECT_SOURCE_DIR}/test/deck_sim/test_sea_state.cpp
  ${PROJECT_SOURCE_DIR}/test/deck_sim/test_simulation.cpp
  ${PROJECT_SOURCE_DIR}/test/deck_sim/test_lockstep.cpp)
if(TARGET test_deck_sim_core)
  # imgcodecs: the JPEG codec checked against OpenCV's.
  target_link_libraries(test_deck_sim_core deck_sim_core opencv_imgcodecs)
  target_compile_definitions(test_deck_sim_core PRIVATE
    DECK_SIM_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/config/scenarios")
endif()

add_executable(render_samples tools/render_samples.cpp)
target_link_libraries(render_samples deck_sim_core opencv_imgcodecs)
deck_landing_warnings(render_samples)
install(TARGETS render_samples RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

# The ROS wrapper and the deck_landing/Simulator nodelet; simulator_node loads it standalone.
deck_landing_ros_library(deck_sim_ros simulator_ros.cpp simulator_nodelet.cpp)
target_include_directories(deck_sim_ros SYSTEM PUBLIC ${BULLET_INCLUDE_DIRS} ${OpenCV_INCLUDE_DIRS})
target_link_libraries(deck_sim_ros deck_sim_core)

add_executable(simulator_node simulator_node.cpp)
target_include_directories(simulator_node SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(simulator_node ${catkin_LIBRARIES})
deck_landing_warnings(simulator_node)
install(TARGETS simulator_node RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  add_rostest_gtest(test_simulator_node
    ${PROJECT_SOURCE_DIR}/test/deck_sim/simulator.test
    ${PROJECT_SOURCE_DIR}/test/deck_sim/test_simulator_node.cpp)
  if(TARGET test_simulator_node)
    target_include_directories(test_simulator_node PRIVATE ${PROJECT_SOURCE_DIR}/include)
    target_include_directories(test_simulator_node SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
    add_dependencies(test_simulator_node ${PROJECT_NAME}_generate_messages_cpp deck_sim_ros)
    target_link_libraries(test_simulator_node deck_sim_ros ${catkin_LIBRARIES})
  endif()
  # The wrapper's field list against config/sim.yaml (no roscore: the list is plain data).
  catkin_add_gtest(test_sim_config ${PROJECT_SOURCE_DIR}/test/deck_sim/test_sim_config.cpp)
  if(TARGET test_sim_config)
    target_include_directories(test_sim_config PRIVATE ${PROJECT_SOURCE_DIR}/include)
    target_include_directories(test_sim_config SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
    add_dependencies(test_sim_config ${PROJECT_NAME}_generate_messages_cpp)
    target_link_libraries(test_sim_config deck_sim_ros yaml-cpp GTest::gtest_main)
    target_compile_definitions(test_sim_config PRIVATE
      DECK_LANDING_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")
  endif()
endif()

add_executable(bench_sim bench/bench_sim.cpp)
target_link_libraries(bench_sim deck_sim_core)
target_compile_definitions(bench_sim PRIVATE DECK_SIM_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/config/scenarios")
deck_landing_warnings(bench_sim)
install(TARGETS bench_sim RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

if(CATKIN_ENABLE_TESTING AND TARGET test_simulator_node)
  add_rostest(${PROJECT_SOURCE_DIR}/test/deck_sim/simulator_paced.test DEPENDENCIES test_simulator_node)
  add_rostest(${PROJECT_SOURCE_DIR}/test/deck_sim/simulator_faults.test DEPENDENCIES test_simulator_node)
  add_rostest(${PROJECT_SOURCE_DIR}/test/deck_sim/simulator_lazy.test DEPENDENCIES test_simulator_node)
endif()

add_executable(check_scenario tools/check_scenario.cpp)
target_link_libraries(check_scenario deck_sim_core)
deck_landing_warnings(check_scenario)
install(TARGETS check_scenario RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
