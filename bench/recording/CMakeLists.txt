# Does the recorder keep a 30 Hz camera unblocked while every frame is fsync'd?
add_executable(bench_record record_bench.cpp)
target_link_libraries(bench_record PRIVATE headscan::devices_recording headscan::engine_session)
headscan_set_warnings(bench_record)
