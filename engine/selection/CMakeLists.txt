# Cutting the subject out of the reconstruction (paper's Algorithms 1 and 2).
# PCL stays in selection_pcl.cpp only.
headscan_engine_stage(selection
  SOURCES
    selection.cpp
    selection_pcl.cpp
    selection_score.cpp
  DEPS headscan::engine_core headscan::engine_session nlohmann_json::nlohmann_json
  PRIVATE_DEPS ${PCL_LIBRARIES} headscan::engine_compare)
target_include_directories(headscan_engine_selection SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_compile_definitions(headscan_engine_selection PRIVATE ${PCL_DEFINITIONS})
