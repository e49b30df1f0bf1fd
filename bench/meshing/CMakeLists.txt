# Marching cubes and the procedural bust: wall-clock figures on this machine.
add_executable(bench_meshing meshing_bench.cpp)
target_link_libraries(bench_meshing PRIVATE headscan::engine_meshing)
if(TARGET headscan::engine_subject)
  target_link_libraries(bench_meshing PRIVATE headscan::engine_subject)
  target_compile_definitions(bench_meshing PRIVATE HEADSCAN_BENCH_SUBJECT=1)
endif()
headscan_set_warnings(bench_meshing)
