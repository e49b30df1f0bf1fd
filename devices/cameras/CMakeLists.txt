# Live depth cameras behind DepthSource: OpenNI2 (required, Debian
# libopenni2-dev) and the Kinect v2 through libfreenect2 when CMake found it
# (optional: HEADSCAN_HAVE_FREENECT2; docs/recording.md says how to install it).
set(camera_sources depth_conversion.cpp cameras.cpp openni2_source.cpp)
if(HEADSCAN_HAVE_FREENECT2)
  list(APPEND camera_sources kinect2_source.cpp)
else()
  list(APPEND camera_sources kinect2_unavailable.cpp)
endif()
add_library(headscan_devices_cameras STATIC ${camera_sources})
add_library(headscan::devices_cameras ALIAS headscan_devices_cameras)
target_include_directories(headscan_devices_cameras PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(headscan_devices_cameras
  PUBLIC headscan::engine_core
  PRIVATE PkgConfig::HEADSCAN_OPENNI2)
if(HEADSCAN_HAVE_FREENECT2)
  target_include_directories(headscan_devices_cameras SYSTEM PRIVATE ${freenect2_INCLUDE_DIRS})
  target_link_libraries(headscan_devices_cameras PRIVATE ${freenect2_LIBRARIES})
endif()
set_target_properties(headscan_devices_cameras PROPERTIES POSITION_INDEPENDENT_CODE ON)
headscan_set_warnings(headscan_devices_cameras)
set_property(GLOBAL APPEND PROPERTY HEADSCAN_DEVICE_LIBS headscan_devices_cameras)
