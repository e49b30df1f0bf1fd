# The scan simulator: scenes, Embree ray casting with the Kinect v2 noise
# model, the robot and the composite sensor, recorded as a session.
add_library(headscan_devices_sim STATIC
  kinect_noise.cpp
  scene.cpp
  hair.cpp
  depth_renderer.cpp
  robot_sim.cpp
  imu_sim.cpp
  simulator.cpp
  subject_loader.cpp
)
add_library(headscan::devices_sim ALIAS headscan_devices_sim)
target_include_directories(headscan_devices_sim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(headscan_devices_sim
  PUBLIC headscan::engine nlohmann_json::nlohmann_json
  PRIVATE embree TBB::tbb)
set_target_properties(headscan_devices_sim PROPERTIES POSITION_INDEPENDENT_CODE ON)
headscan_set_warnings(headscan_devices_sim)
set_property(GLOBAL APPEND PROPERTY HEADSCAN_DEVICE_LIBS headscan_devices_sim)
