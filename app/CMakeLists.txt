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
)
target_include_directories(headscan PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(headscan PRIVATE headscan::report headscan::engine headscan::devices CLI11::CLI11 nlohmann_json::nlohmann_json)
headscan_set_warnings(headscan)
if(HEADSCAN_BUILD_GUI)
  add_subdirectory(studio)
endif()
