set(fusion_test_sources
  fusion_params_test.cpp
  depth_pyramid_test.cpp
  icp_test.cpp
  pose_blend_test.cpp
  tsdf_volume_test.cpp
  kinect_fusion_test.cpp
)
if(TARGET headscan::engine_meshing)
  list(APPEND fusion_test_sources measured_fill_test.cpp tsdf_mesh_test.cpp surface_accuracy_test.cpp)
endif()
if(TARGET headscan::engine_session AND EXISTS ${PROJECT_SOURCE_DIR}/engine/robot/CMakeLists.txt)
  list(APPEND fusion_test_sources hardware_pose_test.cpp support_plane_test.cpp)
endif()
headscan_test(test_engine_fusion
  SOURCES ${fusion_test_sources}
  DEPS headscan::engine_fusion)
# The hardware pose on the simulator's robot and IMU (no rendering).
if(TARGET headscan_devices_sim AND EXISTS ${PROJECT_SOURCE_DIR}/engine/robot/CMakeLists.txt)
  headscan_test(test_engine_fusion_hardware_sim
    SOURCES hardware_pose_sim_test.cpp hardware_pose_stream_test.cpp
    DEPS headscan::engine_fusion headscan::devices)
endif()
