# Vision (paper Secs. 4.2 and 5.1): the H-sign detector and the red-LED detector.
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs calib3d)

deck_landing_core_library(deck_landing_vision h_sign_detector.cpp led_detector.cpp)
target_include_directories(deck_landing_vision SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
target_link_libraries(deck_landing_vision deck_landing_pad deck_landing_geometry ${OpenCV_LIBS})
install(TARGETS deck_landing_vision
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})

# Test support (also used by bench_vision): frames of the pad with known ground truth.
add_library(deck_landing_vision_render STATIC ${PROJECT_SOURCE_DIR}/test/vision/pad_renderer.cpp)
target_include_directories(deck_landing_vision_render PUBLIC ${PROJECT_SOURCE_DIR}/test/vision)
target_link_libraries(deck_landing_vision_render deck_landing_pad deck_landing_geometry
  ${OpenCV_LIBS})
deck_landing_warnings(deck_landing_vision_render)

deck_landing_core_gtest(test_h_sign_detector ${PROJECT_SOURCE_DIR}/test/vision/test_h_sign_detector.cpp)
if(TARGET test_h_sign_detector)
  target_link_libraries(test_h_sign_detector deck_landing_vision deck_landing_vision_render)
  target_compile_definitions(test_h_sign_detector PRIVATE
    DECK_LANDING_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
endif()

deck_landing_core_gtest(test_led_detector ${PROJECT_SOURCE_DIR}/test/vision/test_led_detector.cpp)
if(TARGET test_led_detector)
  target_link_libraries(test_led_detector deck_landing_vision deck_landing_vision_render)
endif()
