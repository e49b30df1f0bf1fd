#pragma once
// The robot a recording drives, by the name `headscan record --robot` takes:
// a serial device path (the Arduino board, devices/arduino) or none. The
// simulated robot comes from a SimRig (sim_rig.h), since it shares its run
// with the simulated camera.

#include <memory>
#include <string>
#include <vector>

#include "devices/robot_source.h"

namespace headscan::recording {

/// True when this build has the serial board driver (devices/arduino).
bool serialRobotBuiltIn();

/// Opens the board on `device_path` (it checks the protocol version).
/// @throws InputError naming the device when it cannot be opened, does not
/// answer, or speaks another protocol; or when the driver is not built in.
std::unique_ptr<RobotSource> openRobotBoard(const std::string& device_path);

/// Serial ports that may be the board (findArduinoPorts); empty without the
/// driver. Never throws.
std::vector<std::string> findRobotBoardPorts() noexcept;

}  // namespace headscan::recording
