# headscan-studio: the Qt workstation (widgets/ holds everything but main()).
add_executable(headscan-studio main.cpp)
target_link_libraries(headscan-studio PRIVATE headscan::widgets ${VTK_LIBRARIES})
headscan_set_warnings(headscan-studio)
set_target_properties(headscan-studio PROPERTIES AUTOMOC OFF)
vtk_module_autoinit(TARGETS headscan-studio MODULES ${VTK_LIBRARIES})
install(TARGETS headscan-studio RUNTIME DESTINATION bin)
