headscan_test(printable_test SOURCES printable_test.cpp
  DEPS headscan::engine_print headscan::engine_selection headscan::engine_io headscan::engine_subject headscan_test_scenes)
headscan_test(scaling_test SOURCES scaling_test.cpp DEPS headscan::engine_print)
headscan_test(upload_test SOURCES upload_test.cpp loopback_server.cpp DEPS headscan::engine_print Threads::Threads)
headscan_test(export_3mf_test SOURCES export_3mf_test.cpp DEPS headscan::engine_print)
