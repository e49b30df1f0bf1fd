headscan_test(test_engine_compare
  SOURCES sampling_test.cpp distance_test.cpp hausdorff_test.cpp alignment_test.cpp colormap_test.cpp
  DEPS headscan::engine_compare headscan::engine_io headscan::engine_meshing)
