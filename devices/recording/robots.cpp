#include "devices/recording/robots.h"

#include "engine/core/error.h"

#ifdef HEADSCAN_HAVE_SERIAL_ROBOT
#include "devices/arduino/serial_robot.h"
#endif

namespace headscan::recording {

bool serialRobotBuiltIn() {
#ifdef HEADSCAN_HAVE_SERIAL_ROBOT
  return true;
#else
  return false;
#endif
}

std::unique_ptr<RobotSource> openRobotBoard(const std::string& device_path) {
  if (device_path.empty()) throw InputError(std::string("--robot"), "device path is empty");
#ifdef HEADSCAN_HAVE_SERIAL_ROBOT
  return openSerialRobot(device_path);
#else
  throw InputError(device_path,
                   "this headscan was built without the serial board driver (devices/arduino)");
#endif
}

std::vector<std::string> findRobotBoardPorts() noexcept {
#ifdef HEADSCAN_HAVE_SERIAL_ROBOT
  try {
    return findArduinoPorts();
  } catch (...) {
    return {};
  }
#else
  return {};
#endif
}

}  // namespace headscan::recording
