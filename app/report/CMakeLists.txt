# Reports for people: JSON, CSV, coloured PLY, PNG views and HTML. VTK renders
# the views offscreen here, outside the engine (which never includes VTK).
# Debian's VTK 9.1 needs MPI's C component looked up first (design traps).
find_package(MPI QUIET COMPONENTS C)
find_package(VTK 9 QUIET COMPONENTS CommonCore CommonDataModel RenderingCore RenderingOpenGL2
             RenderingAnnotation RenderingFreeType IOImage InteractionStyle)
headscan_require(VTK_FOUND libvtk9-dev "VTK 9 (rendering, annotation, PNG)")

add_library(headscan_report STATIC compare_report.cpp render_views.cpp)
add_library(headscan::report ALIAS headscan_report)
target_include_directories(headscan_report PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(headscan_report
  PUBLIC headscan::engine_compare headscan::engine_io nlohmann_json::nlohmann_json
  PRIVATE ${VTK_LIBRARIES})
vtk_module_autoinit(TARGETS headscan_report MODULES ${VTK_LIBRARIES})
headscan_set_warnings(headscan_report)
