# Devices: the simulator today, live cameras and the Arduino board later.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/sim/CMakeLists.txt)
  add_subdirectory(sim)
endif()
foreach(dir arduino emulated_board)  # the Arduino board's host side, then its pty emulation
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
foreach(dir usb cameras recording)  # USB list, live cameras, the recorder and the sim as live devices
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
add_library(headscan_devices INTERFACE)
add_library(headscan::devices ALIAS headscan_devices)
get_property(device_libs GLOBAL PROPERTY HEADSCAN_DEVICE_LIBS)
target_link_libraries(headscan_devices INTERFACE headscan::engine ${device_libs})
