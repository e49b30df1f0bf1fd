# Reconstruction: KinectFusion with IMU and odometry pose fusion.
# The session and meshing stages are built by others in parallel; until their
# libraries exist, the parts that need them are left out (never a broken build).
set(fusion_sources
  fusion_params.cpp
  depth_pyramid.cpp
  icp.cpp
  pose_blend.cpp
  tsdf_volume.cpp
  kinect_fusion.cpp
)
set(fusion_deps headscan::engine_core nlohmann_json::nlohmann_json)
set(fusion_private_deps TBB::tbb)
if(TARGET headscan::engine_session)
  list(APPEND fusion_deps headscan::engine_session)
  # engine/robot is configured after this folder: test for its folder, not its target.
  if(EXISTS ${PROJECT_SOURCE_DIR}/engine/robot/CMakeLists.txt)
    list(APPEND fusion_sources hardware_pose.cpp hardware_pose_stream.cpp support_plane.cpp)
    list(APPEND fusion_deps headscan::engine_robot)
    if(TARGET headscan::engine_meshing AND TARGET headscan::engine_compare)
      list(APPEND fusion_sources reconstruction.cpp)
      list(APPEND fusion_private_deps headscan::engine_compare)
    endif()
  endif()
endif()
if(TARGET headscan::engine_meshing)
  list(APPEND fusion_sources measured_fill.cpp tsdf_mesh.cpp)
  list(APPEND fusion_private_deps headscan::engine_meshing)
endif()
headscan_engine_stage(fusion
  SOURCES ${fusion_sources}
  DEPS ${fusion_deps}
  PRIVATE_DEPS ${fusion_private_deps})
