# Reports for people: JSON, CSV, coloured PLY, PNG views and HTML.
#
# headscan_report (static, no VTK) writes everything but the views; the views
# are drawn by headscan_report_views.so, a module that links VTK and is opened
# with dlopen only when a report has views to draw (render_module.h): VTK is
# about a hundred shared libraries, and `headscan compare` without --report
# should not pay for loading them. The module is written beside the headscan
# executable, where render_loader.cpp looks first.
# Debian's VTK 9.1 needs MPI's C component looked up first (design traps).
find_package(MPI QUIET COMPONENTS C)
find_package(VTK 9 QUIET COMPONENTS CommonCore CommonDataModel RenderingCore RenderingOpenGL2
             RenderingAnnotation RenderingFreeType IOImage InteractionStyle)
headscan_require(VTK_FOUND libvtk9-dev "VTK 9 (rendering, annotation, PNG)")

add_library(headscan_report_views MODULE render_views.cpp)
set_target_properties(headscan_report_views PROPERTIES
  PREFIX ""
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/app)
target_include_directories(headscan_report_views PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(headscan_report_views PRIVATE headscan::engine_core ${VTK_LIBRARIES})
vtk_module_autoinit(TARGETS headscan_report_views MODULES ${VTK_LIBRARIES})
# Every symbol resolved at link time: a module left with an undefined one
# would fail only when a report is drawn.
target_link_options(headscan_report_views PRIVATE -Wl,--no-undefined)
headscan_set_warnings(headscan_report_views)

add_library(headscan_report STATIC compare_report.cpp render_loader.cpp)
add_library(headscan::report ALIAS headscan_report)
target_include_directories(headscan_report PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(headscan_report PRIVATE
  HEADSCAN_REPORT_MODULE_BUILD_PATH="$<TARGET_FILE:headscan_report_views>")
target_link_libraries(headscan_report
  PUBLIC headscan::engine_compare headscan::engine_io nlohmann_json::nlohmann_json
  PRIVATE ${CMAKE_DL_LIBS})
# Whatever links the report gets the module built too.
add_dependencies(headscan_report headscan_report_views)
headscan_set_warnings(headscan_report)
