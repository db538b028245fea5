cmake_minimum_required(VERSION 3.10)
project(deck_landing)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(catkin REQUIRED COMPONENTS
  roscpp std_msgs std_srvs sensor_msgs geometry_msgs nav_msgs visualization_msgs nodelet pluginlib
  tf2 tf2_ros tf2_eigen tf2_geometry_msgs image_transport dynamic_reconfigure
  message_generation)
find_package(Eigen3 REQUIRED)
find_package(Bullet REQUIRED)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(yaml-cpp REQUIRED)

# Every .msg in msg/ and every .cfg in cfg/ belongs to the package.
add_message_files(DIRECTORY msg)
generate_messages(DEPENDENCIES std_msgs)
file(GLOB DECK_LANDING_CFG_FILES RELATIVE ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/cfg/*.cfg)
if(DECK_LANDING_CFG_FILES)
  generate_dynamic_reconfigure_options(${DECK_LANDING_CFG_FILES})
endif()

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES deck_landing_geometry_core deck_landing_pad_core deck_sim_core deck_landing_control_core deck_landing_estimation_core
  CATKIN_DEPENDS roscpp std_msgs std_srvs sensor_msgs geometry_msgs nav_msgs nodelet pluginlib tf2 tf2_ros
    image_transport dynamic_reconfigure message_runtime
  DEPENDS EIGEN3)

# Warnings for the package's own targets only; no fast-math anywhere (it breaks NaN checks).
function(deck_landing_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
endfunction()

# A ROS-free core library: Eigen, OpenCV, Bullet and std only. The check at the end of this file
# fails the configure step if such a library links roscpp; test/test_core_is_ros_free.cpp checks
# that no ROS header reaches the library's sources, following their includes.
set(DECK_LANDING_CORE_LIBRARIES "" CACHE INTERNAL "")
function(deck_landing_core_library target)
  add_library(${target} ${ARGN})
  target_include_directories(${target} PUBLIC ${PROJECT_SOURCE_DIR}/include)
  target_include_directories(${target} SYSTEM PUBLIC ${EIGEN3_INCLUDE_DIRS})
  deck_landing_warnings(${target})
  set(DECK_LANDING_CORE_LIBRARIES ${DECK_LANDING_CORE_LIBRARIES} ${target} CACHE INTERNAL "")
endfunction()

# A ROS wrapper or nodelet library.
function(deck_landing_ros_library target)
  add_library(${target} ${ARGN})
  target_include_directories(${target} PUBLIC ${PROJECT_SOURCE_DIR}/include)
  target_include_directories(${target} SYSTEM PUBLIC ${catkin_INCLUDE_DIRS} ${EIGEN3_INCLUDE_DIRS})
  target_link_libraries(${target} ${catkin_LIBRARIES})
  add_dependencies(${target} ${PROJECT_NAME}_generate_messages_cpp ${catkin_EXPORTED_TARGETS})
  if(TARGET ${PROJECT_NAME}_gencfg)
    add_dependencies(${target} ${PROJECT_NAME}_gencfg)
  endif()
  deck_landing_warnings(${target})
  install(TARGETS ${target}
    ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
    LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
    RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
endfunction()

# A plain gtest on a core library (no roscore). Listed in DECK_LANDING_CORE_GTESTS: the part of
# the suite `make test SANITIZE=... SANITIZE_SCOPE=core` runs (scripts/run_tests).
set(DECK_LANDING_CORE_GTESTS "" CACHE INTERNAL "")
function(deck_landing_core_gtest target)
  if(CATKIN_ENABLE_TESTING)
    catkin_add_gtest(${target} ${ARGN})
    if(TARGET ${target})
      target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/include)
      target_link_libraries(${target} GTest::gtest_main)
      set(DECK_LANDING_CORE_GTESTS ${DECK_LANDING_CORE_GTESTS} ${target} CACHE INTERNAL "")
    endif()
  endif()
endfunction()

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
endif()

# The repository itself: the workspace's src/deck_landing is a folder of links to its entries
# (scripts/build), so data beside the repository (../shared) is found from the real path.
get_filename_component(DECK_LANDING_PACKAGE_XML "${PROJECT_SOURCE_DIR}/package.xml" REALPATH)
get_filename_component(DECK_LANDING_REPOSITORY_DIR "${DECK_LANDING_PACKAGE_XML}" DIRECTORY)

# The parts of the package. Each adds its libraries, nodelets, executables and tests.
add_subdirectory(src/deck_landing/geometry)
add_subdirectory(src/deck_landing/pad)
add_subdirectory(src/deck_landing/tf)
add_subdirectory(src/deck_sim)
add_subdirectory(src/deck_landing/vision)
add_subdirectory(src/deck_landing/control)
add_subdirectory(src/deck_landing/mission)
add_subdirectory(src/deck_landing/estimation)
add_subdirectory(src/deck_landing/tools)
add_subdirectory(src/deck_landing/bridge)
add_subdirectory(test/closed_loop)
if(CATKIN_ENABLE_TESTING)
  add_rostest(${PROJECT_SOURCE_DIR}/test/campaign/campaign.test)
  add_rostest(${PROJECT_SOURCE_DIR}/test/campaign/fault_matrix.test)
  # Hostile input at every input of the running mission (scripts/fuzz_inputs; `make fuzz` runs more).
  add_rostest(${PROJECT_SOURCE_DIR}/test/fuzz/fuzz.test)
  add_rostest(${PROJECT_SOURCE_DIR}/test/docs/doc_commands.test)
  add_rostest(${PROJECT_SOURCE_DIR}/test/docs/results_pages.test)
endif()

# The list of core gtests, for scripts/run_tests.
string(REPLACE ";" "\n" core_gtest_lines "${DECK_LANDING_CORE_GTESTS}")
file(WRITE ${CMAKE_BINARY_DIR}/core_gtests.txt "${core_gtest_lines}\n")

# The core must stay ROS-free: no core library may link roscpp.
foreach(core_target ${DECK_LANDING_CORE_LIBRARIES})
  get_target_property(core_links ${core_target} LINK_LIBRARIES)
  if(core_links)
    foreach(lib ${core_links})
      if(lib MATCHES "roscpp|rosconsole|roscpp_serialization")
        message(FATAL_ERROR "core library ${core_target} links ${lib}: the core must be ROS-free")
      endif()
    endforeach()
  endif()
endforeach()

if(CATKIN_ENABLE_TESTING)
  set(core_sources "")
  foreach(core_target ${DECK_LANDING_CORE_LIBRARIES})
    get_target_property(target_sources ${core_target} SOURCES)
    get_target_property(target_dir ${core_target} SOURCE_DIR)
    foreach(source ${target_sources})
      if(IS_ABSOLUTE ${source})
        list(APPEND core_sources ${source})
      else()
        list(APPEND core_sources ${target_dir}/${source})
      endif()
    endforeach()
  endforeach()
  string(REPLACE ";" "\n" core_sources_lines "${core_sources}")
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/core_sources.txt "${core_sources_lines}\n")
  deck_landing_core_gtest(test_core_is_ros_free test/test_core_is_ros_free.cpp)
  target_compile_definitions(test_core_is_ros_free PRIVATE
    DECK_LANDING_CORE_SOURCES_FILE="${CMAKE_CURRENT_BINARY_DIR}/core_sources.txt"
    DECK_LANDING_INCLUDE_ROOT="${PROJECT_SOURCE_DIR}/include")
endif()

catkin_install_python(PROGRAMS scripts/trial_recorder scripts/plot_trial.py scripts/bench_loop
  scripts/bench_campaign
  scripts/campaign
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(FILES scripts/deck_landing_metrics.py scripts/campaign_engine.py scripts/campaign_sweep.py
  scripts/trial_plots.py scripts/results_pages.py
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

install(DIRECTORY include/ DESTINATION ${CATKIN_GLOBAL_INCLUDE_DESTINATION})
install(FILES nodelet_plugins.xml controller_plugins.xml
  DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
foreach(share_dir launch config rviz data)
  if(EXISTS ${PROJECT_SOURCE_DIR}/${share_dir})
    install(DIRECTORY ${share_dir} DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
  endif()
endforeach()
