headscan_test(test_devices_arduino
  SOURCES protocol_test.cpp serial_robot_test.cpp
  DEPS headscan::devices_arduino headscan::devices_emulated_board headscan::engine_fusion
  TIMEOUT 60)
