# Vision (paper Secs. 4.2 and 5.1): the H-sign detector and the red-LED detector.
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs calib3d)

# No imgcodecs in what the nodelets load: it brings GDAL and about a hundred more libraries, 38 MB
# of memory and 0.1 s of start-up per process (docs/building-and-testing.md, "Memory"). The
# reference H is read with libpng.
find_package(PNG REQUIRED)
deck_landing_core_library(deck_landing_vision_core h_shape.cpp h_sign_detector.cpp led_detector.cpp)
target_include_directories(deck_landing_vision_core SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
target_link_libraries(deck_landing_vision_core deck_landing_pad_core deck_landing_geometry_core
  opencv_core opencv_imgproc opencv_calib3d PNG::PNG)
# The detectors' evaluation on labelled image files (eval_detector and the tests): imgcodecs.
deck_landing_core_library(deck_landing_vision_eval detector_eval.cpp)
target_link_libraries(deck_landing_vision_eval deck_landing_vision_core opencv_imgcodecs)
install(TARGETS deck_landing_vision_core deck_landing_vision_eval
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})

# Test support (also used by bench_vision): frames of the pad with known ground truth.
add_library(deck_landing_vision_test_renderer STATIC ${PROJECT_SOURCE_DIR}/test/vision/pad_renderer.cpp)
target_include_directories(deck_landing_vision_test_renderer PUBLIC ${PROJECT_SOURCE_DIR}/test/vision)
target_link_libraries(deck_landing_vision_test_renderer deck_landing_pad_core deck_landing_geometry_core
  ${OpenCV_LIBS})
deck_landing_warnings(deck_landing_vision_test_renderer)

deck_landing_core_gtest(test_h_sign_detector ${PROJECT_SOURCE_DIR}/test/vision/test_h_sign_detector.cpp)
if(TARGET test_h_sign_detector)
  target_link_libraries(test_h_sign_detector deck_landing_vision_core deck_landing_vision_test_renderer)
  target_compile_definitions(test_h_sign_detector PRIVATE
    DECK_LANDING_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
endif()

deck_landing_core_gtest(test_h_tracking ${PROJECT_SOURCE_DIR}/test/vision/test_h_tracking.cpp)
if(TARGET test_h_tracking)
  target_link_libraries(test_h_tracking deck_landing_vision_core deck_landing_vision_test_renderer)
  target_compile_definitions(test_h_tracking PRIVATE
    DECK_LANDING_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
endif()

deck_landing_core_gtest(test_led_tracking ${PROJECT_SOURCE_DIR}/test/vision/test_led_tracking.cpp)
if(TARGET test_led_tracking)
  target_link_libraries(test_led_tracking deck_landing_vision_core deck_landing_vision_test_renderer)
endif()

deck_landing_core_gtest(test_h_shape ${PROJECT_SOURCE_DIR}/test/vision/test_h_shape.cpp)
deck_landing_core_gtest(test_frozen_frame ${PROJECT_SOURCE_DIR}/test/vision/test_frozen_frame.cpp)
if(TARGET test_h_shape)
  target_link_libraries(test_h_shape deck_landing_vision_core)
endif()

deck_landing_core_gtest(test_detector_eval ${PROJECT_SOURCE_DIR}/test/vision/test_detector_eval.cpp)
if(TARGET test_detector_eval)
  target_link_libraries(test_detector_eval deck_landing_vision_eval)
endif()

# The real photographs of ../shared/data/real-h-dev (beside the repository; skipped when absent).
deck_landing_core_gtest(test_h_real_dev ${PROJECT_SOURCE_DIR}/test/vision/test_h_real_dev.cpp)
if(TARGET test_h_real_dev)
  target_link_libraries(test_h_real_dev deck_landing_vision_eval)
  target_compile_definitions(test_h_real_dev PRIVATE
    DECK_LANDING_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
    DECK_LANDING_REAL_H_DEV_DIR="${DECK_LANDING_REPOSITORY_DIR}/../shared/data/real-h-dev")
endif()

# The hard synthetic set, drawn by a generator of its own (test/vision/h_scene_generator.h).
deck_landing_core_gtest(test_h_synthetic ${PROJECT_SOURCE_DIR}/test/vision/test_h_synthetic.cpp
  ${PROJECT_SOURCE_DIR}/test/vision/h_scene_generator.cpp)
if(TARGET test_h_synthetic)
  target_include_directories(test_h_synthetic PRIVATE ${PROJECT_SOURCE_DIR}/test/vision)
  target_link_libraries(test_h_synthetic deck_landing_vision_eval ${OpenCV_LIBS})
  target_compile_definitions(test_h_synthetic PRIVATE
    DECK_LANDING_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
endif()

deck_landing_core_gtest(test_led_detector ${PROJECT_SOURCE_DIR}/test/vision/test_led_detector.cpp)
if(TARGET test_led_detector)
  target_link_libraries(test_led_detector deck_landing_vision_core deck_landing_vision_test_renderer)
endif()

# ROS wrappers and their nodelet shells (one library, exported in nodelet_plugins.xml).
find_package(roslib REQUIRED)
deck_landing_ros_library(deck_landing_vision_ros
  ros_image.cpp
  h_sign_detector_ros.cpp
  led_detector_ros.cpp
  detector_nodelets.cpp)
target_include_directories(deck_landing_vision_ros SYSTEM PUBLIC ${roslib_INCLUDE_DIRS})
target_link_libraries(deck_landing_vision_ros deck_landing_vision_core ${roslib_LIBRARIES})

if(CATKIN_ENABLE_TESTING)
  add_rostest_gtest(test_vision_nodelets
    ${PROJECT_SOURCE_DIR}/test/vision/vision_nodelets.test
    ${PROJECT_SOURCE_DIR}/test/vision/test_vision_nodelets.cpp)
  if(TARGET test_vision_nodelets)
    target_include_directories(test_vision_nodelets PRIVATE ${PROJECT_SOURCE_DIR}/include)
    target_include_directories(test_vision_nodelets SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
    add_dependencies(test_vision_nodelets ${PROJECT_NAME}_generate_messages_cpp
      deck_landing_vision_ros)
    # deck_landing_vision_ros: the start-up tests build the wrappers in the test's process.
    target_link_libraries(test_vision_nodelets ${catkin_LIBRARIES} deck_landing_vision_test_renderer
      deck_landing_vision_ros)
  endif()
endif()

# Command-line tool: a detector on image files, one JSON line per image.
add_executable(detect_image detect_image.cpp)
target_link_libraries(detect_image deck_landing_vision_core ${OpenCV_LIBS})
target_compile_definitions(detect_image PRIVATE
  DECK_LANDING_SOURCE_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
  DECK_LANDING_INSTALL_DATA_DIR="${CMAKE_INSTALL_PREFIX}/${CATKIN_PACKAGE_SHARE_DESTINATION}/data")
deck_landing_warnings(detect_image)
install(TARGETS detect_image RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

# Command-line tool: the H detector's recall, precision and centre errors on labelled images.
add_executable(eval_detector eval_detector.cpp)
target_link_libraries(eval_detector deck_landing_vision_eval ${OpenCV_LIBS})
target_compile_definitions(eval_detector PRIVATE
  DECK_LANDING_SOURCE_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
  DECK_LANDING_INSTALL_DATA_DIR="${CMAKE_INSTALL_PREFIX}/${CATKIN_PACKAGE_SHARE_DESTINATION}/data")
deck_landing_warnings(eval_detector)
install(TARGETS eval_detector RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

deck_landing_core_gtest(test_detect_image ${PROJECT_SOURCE_DIR}/test/vision/test_detect_image.cpp)
if(TARGET test_detect_image)
  target_link_libraries(test_detect_image deck_landing_vision_test_renderer)
  target_compile_definitions(test_detect_image PRIVATE DETECT_IMAGE_PATH="$<TARGET_FILE:detect_image>")
  add_dependencies(test_detect_image detect_image)
endif()

# bench_vision: detector times against AprilTag and ArUco on the same frames (not a test).
find_package(OpenCV 4 QUIET COMPONENTS core imgproc aruco)
find_library(APRILTAG_LIBRARY apriltag)
find_library(APRILTAG_UTILS_LIBRARY apriltag-utils)  # image_u8_* of the tag bitmaps
find_path(APRILTAG_INCLUDE_DIR apriltag/apriltag.h)
if(OpenCV_aruco_FOUND AND APRILTAG_LIBRARY AND APRILTAG_UTILS_LIBRARY AND APRILTAG_INCLUDE_DIR)
  add_executable(bench_vision bench_vision.cpp)
  target_include_directories(bench_vision SYSTEM PRIVATE ${APRILTAG_INCLUDE_DIR} ${OpenCV_INCLUDE_DIRS})
  target_link_libraries(bench_vision deck_landing_vision_core deck_landing_vision_test_renderer
    ${APRILTAG_LIBRARY} ${APRILTAG_UTILS_LIBRARY} ${OpenCV_LIBS})
  target_compile_definitions(bench_vision PRIVATE DECK_LANDING_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
  deck_landing_warnings(bench_vision)
  install(TARGETS bench_vision RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
else()
  message(WARNING "bench_vision not built: needs libapriltag-dev and libopencv-contrib-dev (aruco)")
endif()

deck_landing_core_gtest(test_vision_config ${PROJECT_SOURCE_DIR}/test/vision/test_vision_config.cpp)
if(TARGET test_vision_config)
  target_link_libraries(test_vision_config deck_landing_vision_core yaml-cpp)
  target_compile_definitions(test_vision_config PRIVATE
    DECK_LANDING_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")
endif()
