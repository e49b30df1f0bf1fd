# The robot's Arduino board emulated on a pseudo-terminal (the simulator's
# robot and IMU behind the board protocol, with fault injection), and
# headscan-emulated-board to run it by hand.
add_library(headscan_devices_emulated_board STATIC emulated_board.cpp)
add_library(headscan::devices_emulated_board ALIAS headscan_devices_emulated_board)
target_include_directories(headscan_devices_emulated_board PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(headscan_devices_emulated_board
  PUBLIC headscan::devices_sim headscan::devices_arduino Threads::Threads
  PRIVATE util)
set_target_properties(headscan_devices_emulated_board PROPERTIES POSITION_INDEPENDENT_CODE ON)
headscan_set_warnings(headscan_devices_emulated_board)
set_property(GLOBAL APPEND PROPERTY HEADSCAN_DEVICE_LIBS headscan_devices_emulated_board)

add_executable(headscan-emulated-board main.cpp)
target_link_libraries(headscan-emulated-board PRIVATE headscan_devices_emulated_board)
headscan_set_warnings(headscan-emulated-board)
