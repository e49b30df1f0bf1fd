headscan_test(test_engine_core
  SOURCES camera_test.cpp mesh_test.cpp progress_test.cpp
  DEPS headscan::engine_core)
