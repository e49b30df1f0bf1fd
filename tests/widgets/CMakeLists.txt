# GUI tests of headscan studio (QTest); only in builds with the GUI.
if(NOT TARGET headscan::widgets)
  return()
endif()
# They need a display: scripts/test runs
# ctest under xvfb-run. Each test saves screenshots to <build>/screenshots.
function(headscan_gui_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  set_target_properties(${name} PROPERTIES AUTOMOC ON)
  target_link_libraries(${name} PRIVATE headscan::widgets headscan_test_support Qt5::Test ${VTK_LIBRARIES} ${ARG_DEPS})
  headscan_set_warnings(${name})
  vtk_module_autoinit(TARGETS ${name} MODULES ${VTK_LIBRARIES})
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES TIMEOUT 600 LABELS gui
    ENVIRONMENT "HEADSCAN_TRANSLATIONS_DIR=${PROJECT_BINARY_DIR}/translations")
endfunction()

headscan_gui_test(studio_main_window_test SOURCES main_window_test.cpp)
headscan_gui_test(studio_hausdorff_wizard_test SOURCES hausdorff_wizard_test.cpp DEPS nlohmann_json::nlohmann_json)
headscan_gui_test(studio_head_crop_wizard_test SOURCES head_crop_wizard_test.cpp)
headscan_gui_test(studio_scale_wizard_test SOURCES scale_wizard_test.cpp)
headscan_gui_test(studio_live_scan_wizard_test SOURCES live_scan_wizard_test.cpp)
headscan_gui_test(studio_device_robot_wizard_test SOURCES device_robot_wizard_test.cpp DEPS headscan::devices_emulated_board)
