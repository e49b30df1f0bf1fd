# bench_sim: simulated frames per second (ray casting + noise + 16-bit
# conversion) for both scenes; --preview DIR writes the docs' depth images.
if(TARGET headscan_devices_sim AND TARGET headscan::engine_subject)
  add_executable(bench_sim sim_bench.cpp)
  target_link_libraries(bench_sim PRIVATE headscan::devices headscan::engine)
  headscan_set_warnings(bench_sim)
endif()
