#pragma once
// A raw serial port (termios): 8 data bits, no parity, one stop bit, no flow
// control, no line discipline. Works the same on a USB CDC port
// (/dev/ttyACM0), a USB-serial adapter (/dev/ttyUSB0) and a pseudo-terminal.

#include <cstddef>
#include <cstdint>
#include <string>

namespace headscan::arduino {

class SerialPort {
 public:
  SerialPort() = default;
  /// Opens and configures `path` (non-blocking, raw, `baud`).
  /// @throws InputError naming the path when it cannot be opened, is not a
  /// terminal, or refuses the settings (baud among the standard rates).
  SerialPort(const std::string& path, int baud);
  ~SerialPort();
  SerialPort(SerialPort&& other) noexcept;
  SerialPort& operator=(SerialPort&& other) noexcept;
  SerialPort(const SerialPort&) = delete;
  SerialPort& operator=(const SerialPort&) = delete;

  bool isOpen() const { return fd_ >= 0; }
  const std::string& path() const { return path_; }
  void close() noexcept;

  enum class ReadResult { Data, Timeout, Closed };
  /// Waits up to `timeout_ms` for bytes and reads what is there (at most
  /// `cap`). Closed: the device hung up or went away (an unplug).
  ReadResult read(std::uint8_t* buf, std::size_t cap, std::size_t& got, int timeout_ms);
  /// Writes all bytes, waiting at most `timeout_ms` for room; false when the
  /// device is gone or stays full. Thread-safe against read() (one writer at a time).
  bool write(const std::uint8_t* data, std::size_t n, int timeout_ms) noexcept;

 private:
  int fd_ = -1;
  std::string path_;
};

}  // namespace headscan::arduino
