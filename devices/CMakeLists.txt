# Devices: the simulator today, live cameras and the Arduino board later.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/sim/CMakeLists.txt)
  add_subdirectory(sim)
endif()
add_library(headscan_devices INTERFACE)
add_library(headscan::devices ALIAS headscan_devices)
get_property(device_libs GLOBAL PROPERTY HEADSCAN_DEVICE_LIBS)
target_link_libraries(headscan_devices INTERFACE headscan::engine ${device_libs})
