# Mesh, point-cloud and PNG I/O. Own readers for PLY/OBJ/STL/OFF (assimp 5.2
# reads igea.ply's triangle strips as one triangle).
headscan_engine_stage(io
  SOURCES
    io_detail.cpp
    mesh_io.cpp
    point_cloud_io.cpp
    ply_reader.cpp
    ply_writer.cpp
    obj_io.cpp
    stl_io.cpp
    off_io.cpp
    mesh_stats.cpp
    png16.cpp
  DEPS headscan::engine_core
  PRIVATE_DEPS PNG::PNG)

# PCL (and the VTK/Qt/Boost flags its targets carry) is compiled into
# pcd_reader.cpp alone: a static library of its own, whose PCL dependency
# reaches headscan_engine_io as link-only (CMake wraps a static library's
# private dependencies in $<LINK_ONLY>), so no other file sees PCL's flags.
add_library(headscan_engine_io_pcd STATIC pcd_reader.cpp)
target_include_directories(headscan_engine_io_pcd PRIVATE ${PROJECT_SOURCE_DIR})
target_include_directories(headscan_engine_io_pcd SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_compile_definitions(headscan_engine_io_pcd PRIVATE ${PCL_DEFINITIONS})
target_link_libraries(headscan_engine_io_pcd PRIVATE headscan::engine_core ${PCL_LIBRARIES})
set_target_properties(headscan_engine_io_pcd PROPERTIES POSITION_INDEPENDENT_CODE ON)
headscan_set_warnings(headscan_engine_io_pcd)
target_link_libraries(headscan_engine_io PRIVATE headscan_engine_io_pcd)
