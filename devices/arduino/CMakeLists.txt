# The robot's Arduino board on the host side: the wire protocol (no I/O, so
# it can be fuzzed), the termios serial port, board discovery and the serial
# RobotSource.
add_library(headscan_devices_arduino STATIC
  protocol.cpp
  serial_port.cpp
  serial_robot.cpp
)
add_library(headscan::devices_arduino ALIAS headscan_devices_arduino)
target_include_directories(headscan_devices_arduino PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(headscan_devices_arduino
  PUBLIC headscan::engine_session headscan::engine_robot nlohmann_json::nlohmann_json Threads::Threads)
set_target_properties(headscan_devices_arduino PROPERTIES POSITION_INDEPENDENT_CODE ON)
headscan_set_warnings(headscan_devices_arduino)
set_property(GLOBAL APPEND PROPERTY HEADSCAN_DEVICE_LIBS headscan_devices_arduino)
