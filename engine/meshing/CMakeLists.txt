headscan_engine_stage(meshing SOURCES hole_filling.cpp marching_cubes.cpp marching_cubes_table.cpp primitives.cpp DEPS
                          headscan::engine_core PRIVATE_DEPS TBB::tbb)
