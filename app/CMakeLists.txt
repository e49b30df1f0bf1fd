# The command line; each verb is one file that registers itself.
add_subdirectory(report)
add_executable(headscan
  cli/main.cpp
  cli/console.cpp
  cli/verb_mesh_info.cpp
  cli/verb_convert.cpp
  cli/verb_make_head.cpp
  cli/verb_compare.cpp
  cli/verb_session_info.cpp
  cli/verb_reconstruct.cpp
  cli/verb_simulate.cpp
  cli/verb_select.cpp
  cli/verb_prepare_print.cpp
  cli/verb_print.cpp
  cli/verb_run.cpp
  cli/verb_record.cpp
  cli/verb_devices.cpp
)
target_include_directories(headscan PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(headscan PRIVATE headscan::report headscan::engine headscan::devices CLI11::CLI11 nlohmann_json::nlohmann_json)
headscan_set_warnings(headscan)
# Start-up: the target above is every verb, linked with PCL, VTK, OpenNI...
# (about 140 shared libraries, 0.2 s to load before main). It is written as
# headscan-full; the `headscan` users run is the front below, which holds the
# verbs that need none of that and execs headscan-full for every other
# command line (main.cpp). --as-needed keeps out what the front's objects do
# not call; test_cli_compare checks that no PCL or VTK library is loaded.
set_target_properties(headscan PROPERTIES OUTPUT_NAME headscan-full)
add_executable(headscan_front cli/main.cpp cli/console.cpp cli/verb_compare.cpp)
set_target_properties(headscan_front PROPERTIES OUTPUT_NAME headscan)
target_compile_definitions(headscan_front PRIVATE HEADSCAN_CLI_FULL="headscan-full")
target_include_directories(headscan_front PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(headscan_front PRIVATE headscan::report headscan::engine_compare
                      headscan::engine_io CLI11::CLI11 nlohmann_json::nlohmann_json)
target_link_options(headscan_front PRIVATE -Wl,--as-needed)
headscan_set_warnings(headscan_front)
add_dependencies(headscan headscan_front)
if(HEADSCAN_BUILD_GUI)
  add_subdirectory(studio)
endif()
