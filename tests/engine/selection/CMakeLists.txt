add_library(headscan_test_scenes STATIC test_scenes.cpp)
target_include_directories(headscan_test_scenes PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(headscan_test_scenes PUBLIC headscan::engine_core PRIVATE headscan::engine_subject)
headscan_set_warnings(headscan_test_scenes)

set(selection_test_deps headscan::engine_selection headscan::engine_io headscan_test_scenes)
if(TARGET headscan::devices_sim)
  list(APPEND selection_test_deps headscan::devices_sim headscan::engine_subject)
endif()
headscan_test(selection_test SOURCES selection_test.cpp DEPS ${selection_test_deps})
if(TARGET headscan::devices_sim)
  target_compile_definitions(selection_test PRIVATE HEADSCAN_HAVE_SIM=1)
endif()
# Simulate, reconstruct, select through the CLI, scored against ground truth.
headscan_test(reconstructed_selection_test SOURCES reconstructed_selection_test.cpp
  DEPS headscan::engine_selection headscan::engine_io TIMEOUT 600)
