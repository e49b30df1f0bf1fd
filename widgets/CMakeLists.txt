# Qt/VTK views and panels of headscan studio. No algorithms here: every
# computation is an engine call; these files draw, ask and wire.
#
# Qt 5.15 today (Debian's VTK-Qt is built for it); QT_VERSION_MAJOR keeps the
# target names ready for Qt 6 (find Qt6 in cmake/HeadscanDependencies.cmake
# and set QT_VERSION_MAJOR=6).
set(QT_VERSION_MAJOR 5 CACHE STRING "Qt major version of the studio (5; 6 when VTK-Qt6 is available)")

set(HEADSCAN_WIDGETS_SOURCES
  document.cpp
  undo_commands.cpp
  task_runner.cpp
  task_status.cpp
  view3d.cpp
  lod_proxy.cpp
  layer_panel.cpp
  properties_panel.cpp
  log_widget.cpp
  studio_settings.cpp
  file_formats.cpp
  main_window.cpp
  translations.cpp
  session_layer.cpp
  colour_bar.cpp
  histogram_widget.cpp
  path_plot.cpp
  usb_devices.cpp
  wizards/wizards.cpp
  # One wizard per engine stage it drives; a page per file.
  wizards/hausdorff_wizard.cpp
  wizards/hausdorff_pick_page.cpp
  wizards/hausdorff_align_page.cpp
  wizards/hausdorff_result_page.cpp
  wizards/head_crop_wizard.cpp
  wizards/head_crop_source_page.cpp
  wizards/head_crop_edit_page.cpp
  wizards/scale_wizard.cpp
  wizards/scale_setup_page.cpp
  wizards/scale_export_page.cpp
  wizards/live_scan_wizard.cpp
  wizards/live_scan_setup_page.cpp
  wizards/live_scan_run_page.cpp
  wizards/device_check_wizard.cpp
  wizards/device_list_page.cpp
  wizards/device_test_page.cpp
  wizards/robot_loop_wizard.cpp
  wizards/robot_loop_setup_page.cpp
  wizards/robot_loop_run_page.cpp
)

add_library(headscan_widgets STATIC ${HEADSCAN_WIDGETS_SOURCES}
  ${PROJECT_SOURCE_DIR}/resources/icons/icons.qrc)
add_library(headscan::widgets ALIAS headscan_widgets)
set_target_properties(headscan_widgets PROPERTIES AUTOMOC ON AUTORCC ON)
target_include_directories(headscan_widgets PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(headscan_widgets
  PRIVATE HEADSCAN_STUDIO_BUILD_TRANSLATIONS_DIR="${PROJECT_BINARY_DIR}/translations"
  QT_NO_CAST_FROM_ASCII QT_NO_CAST_TO_ASCII)
target_link_libraries(headscan_widgets
  PUBLIC
    Qt${QT_VERSION_MAJOR}::Widgets Qt${QT_VERSION_MAJOR}::Concurrent
    headscan::engine_core headscan::engine_io headscan::engine_session headscan::engine_subject
    headscan::engine_compare headscan::engine_selection headscan::engine_print
    headscan::engine_fusion headscan::engine_robot headscan::devices_sim
  PRIVATE
    ${VTK_LIBRARIES} headscan::devices_usb headscan::devices_arduino)
headscan_set_warnings(headscan_widgets)
# VTK's object factories (OpenGL rendering, interactor styles) register
# through generated init code; without it the render window has no backend.
vtk_module_autoinit(TARGETS headscan_widgets MODULES ${VTK_LIBRARIES})

# Translations: lrelease at build time (the .qm files land in
# <build>/translations); `ninja headscan_lupdate` refreshes the .ts sources
# from the code (never run by a plain build, so builds never edit the tree).
set(HEADSCAN_TS_FILES
  ${PROJECT_SOURCE_DIR}/translations/headscan_fr.ts
  ${PROJECT_SOURCE_DIR}/translations/headscan_zh_CN.ts)
# English needs only the plural forms of the %n strings ("1 frame", "2 frames").
set(HEADSCAN_TS_PLURALS_EN ${PROJECT_SOURCE_DIR}/translations/headscan_en.ts)
set_source_files_properties(${HEADSCAN_TS_FILES} ${HEADSCAN_TS_PLURALS_EN} PROPERTIES
  OUTPUT_LOCATION ${PROJECT_BINARY_DIR}/translations)
qt5_add_translation(HEADSCAN_QM_FILES ${HEADSCAN_TS_FILES} ${HEADSCAN_TS_PLURALS_EN})
add_custom_target(headscan_translations ALL DEPENDS ${HEADSCAN_QM_FILES})
add_dependencies(headscan_widgets headscan_translations)
get_target_property(_lupdate Qt5::lupdate IMPORTED_LOCATION)
add_custom_target(headscan_lupdate
  COMMAND ${_lupdate} -no-obsolete -locations none
          ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/app/studio
          -ts ${HEADSCAN_TS_FILES}
  COMMAND ${_lupdate} -no-obsolete -locations none -pluralonly -target-language en
          ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/app/studio
          -ts ${HEADSCAN_TS_PLURALS_EN}
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
  COMMENT "Updating the studio's .ts files from the sources"
  VERBATIM)
