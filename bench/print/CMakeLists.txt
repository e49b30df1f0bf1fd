add_executable(bench_print bench_print.cpp)
target_link_libraries(bench_print PRIVATE headscan::engine_print headscan::engine_io headscan::engine_subject)
headscan_set_warnings(bench_print)
