headscan_engine_stage(subject SOURCES procedural_bust.cpp DEPS headscan::engine_core PRIVATE_DEPS
                          headscan::engine_meshing TBB::tbb)
