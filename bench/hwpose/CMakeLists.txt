# bench_hwpose: accuracy of the hardware (IMU + odometry) pose on simulated
# scans, several seeds, both scenes, without rendering a frame.
if(TARGET headscan_devices_sim AND TARGET headscan::engine_subject AND TARGET headscan::engine_fusion)
  add_executable(bench_hwpose hwpose_bench.cpp)
  target_link_libraries(bench_hwpose PRIVATE headscan::devices headscan::engine)
  headscan_set_warnings(bench_hwpose)
endif()
