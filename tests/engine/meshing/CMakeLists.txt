headscan_test(
    test_engine_meshing SOURCES hole_filling_test.cpp marching_cubes_test.cpp primitives_test.cpp DEPS headscan::engine_meshing TBB::tbb)
