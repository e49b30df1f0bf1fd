headscan_test(test_devices_sim
  SOURCES depth_renderer_test.cpp robot_sim_test.cpp imu_sim_test.cpp simulator_test.cpp hair_test.cpp
  DEPS headscan::devices_sim)
add_subdirectory(arduino)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/recording/CMakeLists.txt)
  add_subdirectory(recording)
endif()
