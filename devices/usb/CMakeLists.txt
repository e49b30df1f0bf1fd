# USB enumeration (libusb) in plain std types, for `headscan devices` and the studio.
add_library(headscan_devices_usb STATIC usb_devices.cpp)
add_library(headscan::devices_usb ALIAS headscan_devices_usb)
target_include_directories(headscan_devices_usb PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(headscan_devices_usb PRIVATE PkgConfig::LIBUSB)
set_target_properties(headscan_devices_usb PROPERTIES POSITION_INDEPENDENT_CODE ON)
headscan_set_warnings(headscan_devices_usb)
set_property(GLOBAL APPEND PROPERTY HEADSCAN_DEVICE_LIBS headscan_devices_usb)
