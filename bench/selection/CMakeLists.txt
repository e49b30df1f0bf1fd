add_executable(bench_selection bench_selection.cpp)
target_link_libraries(bench_selection PRIVATE headscan::engine_selection headscan::engine_io
  headscan::engine_fusion headscan::engine_session
  nlohmann_json::nlohmann_json)
target_compile_definitions(bench_selection PRIVATE
  HEADSCAN_BENCH_CLI="$<TARGET_FILE:headscan>"
  HEADSCAN_BENCH_DATA_DIR="${HEADSCAN_DATA_DIR}")
add_dependencies(bench_selection headscan)
headscan_set_warnings(bench_selection)
