# Command-line tests: each runs the built `headscan` (tests/support runCli).
headscan_test(test_cli_make_head
  SOURCES cli_make_head_test.cpp
  DEPS headscan::engine_io nlohmann_json::nlohmann_json)
headscan_test(test_cli_session
  SOURCES cli_session_test.cpp
  DEPS headscan::engine_session headscan::engine_io nlohmann_json::nlohmann_json)
headscan_test(test_cli_simulate
  SOURCES cli_simulate_test.cpp
  DEPS headscan::engine_session nlohmann_json::nlohmann_json)
headscan_test(test_cli_compare
  SOURCES cli_compare_test.cpp
  DEPS headscan::engine_io headscan::engine_meshing nlohmann_json::nlohmann_json)
headscan_test(test_cli_mesh
  SOURCES cli_mesh_test.cpp
  DEPS headscan::engine_io nlohmann_json::nlohmann_json)
headscan_test(test_cli_print
  SOURCES cli_print_test.cpp ../engine/print/loopback_server.cpp
  DEPS headscan::engine_session headscan::engine_io headscan_test_scenes nlohmann_json::nlohmann_json Threads::Threads)
headscan_test(test_cli_reconstruct
  SOURCES cli_reconstruct_test.cpp
  DEPS nlohmann_json::nlohmann_json)
headscan_test(test_cli_record
  SOURCES cli_record_test.cpp
  DEPS headscan::engine_session nlohmann_json::nlohmann_json)
if(TARGET headscan-emulated-board)  # --robot on a pty that speaks the board's protocol
  target_compile_definitions(test_cli_record PRIVATE
    HEADSCAN_EMULATED_BOARD_EXE="$<TARGET_FILE:headscan-emulated-board>")
  add_dependencies(test_cli_record headscan-emulated-board)
endif()
headscan_test(test_cli_run
  SOURCES cli_run_test.cpp
  DEPS headscan::engine_io nlohmann_json::nlohmann_json TIMEOUT 600)
