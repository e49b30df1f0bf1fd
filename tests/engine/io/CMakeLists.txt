# One test file per format and algorithm; the broken-file corpus is generated
# by bad_input_test.cpp into the build tree's scratch directory.
headscan_test(test_engine_io
  SOURCES
    heads_test.cpp
    ply_test.cpp
    obj_test.cpp
    stl_test.cpp
    off_test.cpp
    pcd_test.cpp
    mesh_stats_test.cpp
    png16_test.cpp
    bad_input_test.cpp
  DEPS headscan::engine_io assimp::assimp)
