# Recording a scan from live devices as it goes, and the simulator as live devices.
add_library(headscan_devices_recording STATIC recorder.cpp sim_rig.cpp robots.cpp)
add_library(headscan::devices_recording ALIAS headscan_devices_recording)
target_include_directories(headscan_devices_recording PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(headscan_devices_recording
  PUBLIC headscan::devices_sim headscan::engine_session nlohmann_json::nlohmann_json
  PRIVATE Threads::Threads)
# The serial board driver (devices/arduino) once it has its RobotSource.
if(TARGET headscan_devices_arduino)
  get_target_property(arduino_sources headscan_devices_arduino SOURCES)
  if("serial_robot.cpp" IN_LIST arduino_sources)
    target_link_libraries(headscan_devices_recording PRIVATE headscan::devices_arduino)
    target_compile_definitions(headscan_devices_recording PRIVATE HEADSCAN_HAVE_SERIAL_ROBOT)
  endif()
endif()
set_target_properties(headscan_devices_recording PROPERTIES POSITION_INDEPENDENT_CODE ON)
headscan_set_warnings(headscan_devices_recording)
set_property(GLOBAL APPEND PROPERTY HEADSCAN_DEVICE_LIBS headscan_devices_recording)
