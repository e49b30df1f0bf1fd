headscan_test(test_engine_session
  SOURCES
    session_roundtrip_test.cpp
    session_crash_test.cpp
    session_bad_input_test.cpp
    tum_reader_test.cpp
  DEPS headscan::engine_session headscan::engine_io)
