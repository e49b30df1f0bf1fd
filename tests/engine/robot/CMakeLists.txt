headscan_test(test_engine_robot
  SOURCES differential_drive_test.cpp
  DEPS headscan::engine_robot)
