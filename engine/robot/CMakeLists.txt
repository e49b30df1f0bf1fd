headscan_engine_stage(robot
  SOURCES
    differential_drive.cpp
  DEPS headscan::engine_core Eigen3::Eigen nlohmann_json::nlohmann_json)
