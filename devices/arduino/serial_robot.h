#pragma once
// The robot's Arduino board over USB serial (or its emulation on a
// pseudo-terminal, devices/emulated_board), as a RobotSource.
//
// The driver opens the port (termios, raw 8N1 at 115200 baud), asks the
// board for its Hello and refuses a board of another protocol version; then a
// reader thread decodes the streams (devices/arduino/protocol.h) into
// ImuSample / OdometrySample (SI units, camera frame, board clock) and a
// heartbeat thread keeps the board's watchdog fed. Anything lost on the way
// (a corrupted or dropped frame, a stall, an unplug) becomes a StreamGap:
// samples are never invented. After an unplug the driver reopens the same
// path when it reappears, checks the board again and resumes driving.
// docs/hardware.md specifies the protocol and the timing.

#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "devices/robot_source.h"

namespace headscan {

struct SerialRobotOptions {
  int baud = 115200;
  /// How long to wait for the Hello after opening: an Arduino Mega resets when
  /// the port opens and its bootloader waits about 1.6 s before the sketch runs.
  double hello_timeout_s = 3.0;
  double heartbeat_period_s = 0.05;  // the board's watchdog is 250 ms: five beats per period
  /// No frame for this long while running is a stall (the IMU streams at 100 Hz).
  double stall_timeout_s = 0.2;
  double command_timeout_s = 0.3;  // per try, for an Ack; three tries
  /// After an unplug: try to reopen the path this often, and give up after this long.
  double reconnect_period_s = 0.1;
  double reconnect_give_up_s = 60.0;
  /// Drive again at the last speeds after a reconnect (the watchdog stopped
  /// the wheels while the cable was out).
  bool resume_after_reconnect = true;
  /// Rotation from the board's axes (the GY-80 silkscreen, as the firmware
  /// reports) to the camera frame (x right, y down, z forward). Identity:
  /// the board is mounted with its axes along the camera's (docs/hardware.md).
  Eigen::Matrix3d R_camera_board = Eigen::Matrix3d::Identity();
  /// The manifest's `robot` object fields this driver cannot learn from the
  /// board: where the camera sits on the base (4 x 4 rows, T_base_camera),
  /// the circle and the sensor height. Merged over what the board reports.
  nlohmann::json robot_overrides = nlohmann::json::object();
};

/// Link statistics since the port was opened.
struct SerialLinkStats {
  std::uint64_t frames = 0;
  std::uint64_t crc_errors = 0;
  std::uint64_t length_errors = 0;
  std::uint64_t skipped_bytes = 0;
  std::uint64_t lost_imu = 0;  // IMU samples the sequence numbers say were lost
  std::uint64_t lost_odometry = 0;
  std::uint64_t stalls = 0;
  std::uint64_t disconnects = 0;
  std::uint64_t reconnects = 0;
  std::uint64_t board_resets = 0;  // reconnects to a board that had rebooted
  bool connected = false;
  std::string last_error;  // why the link last went down, "" when it never did
};

/// The serial robot. Gaps are reported once, in the poll() after they end
/// (t_end = the first good sample after the gap); a gap still open when the
/// robot stops, or when the reconnection gives up, is reported with
/// t_end = t_start.
class SerialRobot : public RobotSource {
 public:
  /// Opens `device_path`, reads the board's Hello and checks its version.
  /// @throws InputError naming the device when it cannot be opened or
  /// configured, does not answer within hello_timeout_s, or speaks another
  /// protocol version.
  static std::unique_ptr<SerialRobot> open(const std::string& device_path,
                                           const SerialRobotOptions& options = {});
  ~SerialRobot() override;  // stops the wheels (Stop, then EmergencyStop) and joins the threads

  std::string describe() const override;
  /// Wheels from the Hello; the speeds and circle of the last start (13 and
  /// 16 rpm, the paper's, before the first); a default level mount at 1 m,
  /// looking left, unless robot_overrides gives T_base_camera.
  nlohmann::json robotJson() const override;
  nlohmann::json sensorJson() const override;
  void start(double left_rpm, double right_rpm) override;
  void stop() override;
  void emergencyStop() noexcept override;
  RobotSamples poll() override;
  double boardTimeNow() const override;

  /// Changes the wheel speeds while running. @throws InputError when refused.
  void setSpeeds(double left_rpm, double right_rpm);
  SerialLinkStats stats() const;
  /// The board's last Status message (requests a fresh one and waits up to
  /// command_timeout_s). @throws InputError when the board does not answer.
  nlohmann::json status();

  struct Impl;

 private:
  explicit SerialRobot(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

/// openSerialRobot(path) == SerialRobot::open(path) as a RobotSource.
/// @throws InputError naming the device (see SerialRobot::open).
std::unique_ptr<RobotSource> openSerialRobot(const std::string& device_path,
                                             const SerialRobotOptions& options = {});

/// Serial ports that may be an Arduino: /dev/ttyACM* and /dev/ttyUSB* whose
/// USB vendor (sysfs) is Arduino (2341, 2a03), WCH CH340 (1a86) or FTDI
/// (0403); a port whose vendor cannot be read is listed too. Sorted; never
/// throws; empty when nothing is attached.
std::vector<std::string> findArduinoPorts();
/// The same over other roots than /dev and /sys/class/tty (for tests).
std::vector<std::string> findArduinoPorts(const std::filesystem::path& dev_dir,
                                          const std::filesystem::path& sys_class_tty);

}  // namespace headscan
