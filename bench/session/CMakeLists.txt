# Session writing and reading speed: can the crash-safe writer keep up with
# a 30 Hz Kinect v2 stream on this machine's disk?
add_executable(bench_session session_bench.cpp)
target_link_libraries(bench_session PRIVATE headscan::engine_session)
headscan_set_warnings(bench_session)
