headscan_engine_stage(core
  SOURCES
    camera.cpp
    mesh.cpp
    progress.cpp
  DEPS Eigen3::Eigen Threads::Threads)
