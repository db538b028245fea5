# The shared estimator: ROS-free core (approach filter, KF1, KF2, Estimator), its ROS wrapper and
# nodelet, and their tests.
deck_landing_core_library(deck_landing_estimation
  filters.cpp
  estimator.cpp)
target_link_libraries(deck_landing_estimation deck_landing_geometry)
install(TARGETS deck_landing_estimation
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})

deck_landing_core_gtest(test_estimation_filters
  ${PROJECT_SOURCE_DIR}/test/estimation/test_filters.cpp)
if(TARGET test_estimation_filters)
  target_link_libraries(test_estimation_filters deck_landing_estimation)
endif()

deck_landing_core_gtest(test_estimator
  ${PROJECT_SOURCE_DIR}/test/estimation/test_estimator.cpp
  ${PROJECT_SOURCE_DIR}/test/estimation/synthetic.cpp)
if(TARGET test_estimator)
  target_link_libraries(test_estimator deck_landing_estimation)
endif()
