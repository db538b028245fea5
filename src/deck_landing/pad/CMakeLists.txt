# The landing pad's one description (ROS-free) and the tool that writes data/h_reference.png.
deck_landing_core_library(deck_landing_pad_core landing_pad.cpp)
target_include_directories(deck_landing_pad_core SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
target_link_libraries(deck_landing_pad_core ${OpenCV_LIBS})
install(TARGETS deck_landing_pad_core
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})

add_executable(make_h_reference make_h_reference.cpp)
target_link_libraries(make_h_reference deck_landing_pad_core ${OpenCV_LIBS})
deck_landing_warnings(make_h_reference)
install(TARGETS make_h_reference RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

deck_landing_core_gtest(test_landing_pad ${PROJECT_SOURCE_DIR}/test/pad/test_landing_pad.cpp)
if(TARGET test_landing_pad)
  target_link_libraries(test_landing_pad deck_landing_pad_core ${OpenCV_LIBS})
  target_compile_definitions(test_landing_pad PRIVATE
    DECK_LANDING_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
endif()
