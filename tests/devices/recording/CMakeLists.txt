headscan_test(test_devices_recording
  SOURCES recorder_test.cpp cameras_test.cpp usb_devices_test.cpp session_gaps_test.cpp
  DEPS headscan::devices_recording headscan::devices_cameras headscan::devices_usb
       headscan::engine_session)
