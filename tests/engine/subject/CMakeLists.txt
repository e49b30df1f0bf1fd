headscan_test(test_engine_subject
  SOURCES procedural_bust_test.cpp
  DEPS headscan::engine_subject headscan::engine_meshing headscan::engine_io)

# A preview renderer for people (docs/images/subject.png), not a test.
add_executable(headscan_render_preview render_preview.cpp)
target_link_libraries(headscan_render_preview PRIVATE headscan::engine_subject PNG::PNG)
headscan_set_warnings(headscan_render_preview)
