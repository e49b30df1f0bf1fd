headscan_test(test_engine_io
  SOURCES
    heads_test.cpp
  DEPS headscan::engine_io)
