# bench_fusion: our reconstruction (per stage) beside OpenCV's KinectFusion
# parts and Open3D, on the same simulated frames and volume.
if(TARGET headscan::engine_fusion AND TARGET headscan_devices_sim)
  add_executable(bench_fusion bench_fusion.cpp)
  target_link_libraries(bench_fusion PRIVATE headscan::engine headscan::devices ${OpenCV_LIBS})
  target_include_directories(bench_fusion SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
  target_compile_definitions(bench_fusion PRIVATE
    HEADSCAN_BENCH_BUILD_DIR="${CMAKE_CURRENT_BINARY_DIR}"
    HEADSCAN_BENCH_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
    HEADSCAN_DATA_DIR="${HEADSCAN_DATA_DIR}")
  headscan_set_warnings(bench_fusion)
  # GCC 12 at -O3 warns falsely on std::string concatenation (GCC bug 105329).
  target_compile_options(bench_fusion PRIVATE -Wno-restrict)
endif()
