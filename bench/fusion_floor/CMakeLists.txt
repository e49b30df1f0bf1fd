# bench_fusion_floor: the reconstruction's error floor (every frame fused at
# its ground-truth pose) per session, and where its worst points lie.
if(TARGET headscan::engine_fusion)
  add_executable(bench_fusion_floor bench_fusion_floor.cpp)
  target_link_libraries(bench_fusion_floor PRIVATE headscan::engine)
  headscan_set_warnings(bench_fusion_floor)
  target_compile_options(bench_fusion_floor PRIVATE -Wno-restrict)
endif()
