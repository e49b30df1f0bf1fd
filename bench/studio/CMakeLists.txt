# headscan studio's speed: start-up to the procedural bust on screen, and the
# frame time while orbiting a million triangles. Needs a display
# (xvfb-run -a -s "-screen 0 1920x1080x24" build/bench/studio/bench_studio).
if(NOT TARGET headscan::widgets OR NOT TARGET headscan-studio)
  return()
endif()
add_executable(bench_studio bench_studio.cpp)
target_link_libraries(bench_studio PRIVATE headscan::widgets ${VTK_LIBRARIES})
target_compile_definitions(bench_studio PRIVATE
  HEADSCAN_STUDIO_EXE="$<TARGET_FILE:headscan-studio>"
  HEADSCAN_STUDIO_TRANSLATIONS_DIR="${PROJECT_BINARY_DIR}/translations")
add_dependencies(bench_studio headscan-studio)
headscan_set_warnings(bench_studio)
vtk_module_autoinit(TARGETS bench_studio MODULES ${VTK_LIBRARIES})
