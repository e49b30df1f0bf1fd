# Mesh I/O speed: our readers/writers against assimp on the same files.
add_executable(bench_mesh_io bench_mesh_io.cpp)
target_link_libraries(bench_mesh_io PRIVATE headscan::engine_io assimp::assimp)
target_compile_definitions(bench_mesh_io PRIVATE HEADSCAN_BENCH_DATA_DIR="${HEADSCAN_DATA_DIR}")
headscan_set_warnings(bench_mesh_io)
