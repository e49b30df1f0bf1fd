# The engine: one static library per stage (explicit source lists in each
# folder), gathered into headscan::engine. Never Qt GUI, never VTK.
set(HEADSCAN_ENGINE_STAGE_DIRS core io session meshing subject compare fusion selection print robot)
foreach(stage ${HEADSCAN_ENGINE_STAGE_DIRS})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${stage}/CMakeLists.txt)
    add_subdirectory(${stage})
  endif()
endforeach()

add_library(headscan_engine INTERFACE)
add_library(headscan::engine ALIAS headscan_engine)
get_property(stages GLOBAL PROPERTY HEADSCAN_ENGINE_STAGES)
target_link_libraries(headscan_engine INTERFACE ${stages})
