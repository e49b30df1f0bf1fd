# Side-by-side with meshlabserver: make_pairs writes the derived meshes,
# vs_meshlab.sh runs both tools on them.
add_executable(compare_make_pairs make_pairs.cpp)
target_link_libraries(compare_make_pairs PRIVATE headscan::engine_io headscan::engine_meshing)
headscan_set_warnings(compare_make_pairs)
