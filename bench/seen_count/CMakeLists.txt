# seen_count (experiment): how often each face of a simulated subject was
# measured, and the accuracy metric under stricter "seen" rules.
if(TARGET headscan_devices_sim AND TARGET headscan::engine_fusion)
  add_executable(seen_count seen_count.cpp)
  target_link_libraries(seen_count PRIVATE headscan::devices headscan::engine)
  headscan_set_warnings(seen_count)
endif()
