headscan_test(test_devices_arduino
  SOURCES protocol_test.cpp serial_robot_test.cpp
  DEPS headscan::devices_arduino headscan::devices_emulated_board headscan::engine_fusion
  TIMEOUT 60)
target_compile_definitions(test_devices_arduino PRIVATE
  HEADSCAN_EMULATED_BOARD_EXE="$<TARGET_FILE:headscan-emulated-board>")
add_dependencies(test_devices_arduino headscan-emulated-board)
