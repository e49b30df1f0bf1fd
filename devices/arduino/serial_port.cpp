#include "devices/arduino/serial_port.h"

#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>

#include "engine/core/error.h"

namespace headscan::arduino {

namespace {

speed_t baudConstant(int baud) {
  switch (baud) {
    case 9600:
      return B9600;
    case 19200:
      return B19200;
    case 38400:
      return B38400;
    case 57600:
      return B57600;
    case 115200:
      return B115200;
    case 230400:
      return B230400;
    case 460800:
      return B460800;
    case 500000:
      return B500000;
    case 1000000:
      return B1000000;
    default:
      return B0;
  }
}

std::string errnoText() {
  return std::strerror(errno);
}

}  // namespace

SerialPort::SerialPort(const std::string& path, int baud) : path_(path) {
  const speed_t speed = baudConstant(baud);
  if (speed == B0) throw InputError(path, "unsupported baud rate " + std::to_string(baud));
  fd_ = ::open(path.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd_ < 0) {
    const std::string why = errnoText();
    throw InputError(path, "cannot open serial port: " + why +
                               (errno == EACCES ? " (is the user in the dialout group?)" : ""));
  }
  termios tio{};
  if (!::isatty(fd_) || ::tcgetattr(fd_, &tio) != 0) {
    ::close(fd_);
    fd_ = -1;
    throw InputError(path, "not a serial port (no terminal attributes)");
  }
  ::cfmakeraw(&tio);
  tio.c_cflag |= CLOCAL | CREAD;
  tio.c_cflag &= ~static_cast<tcflag_t>(CSTOPB | PARENB | CRTSCTS);
  tio.c_iflag &= ~static_cast<tcflag_t>(IXON | IXOFF | IXANY);
  tio.c_cc[VMIN] = 0;
  tio.c_cc[VTIME] = 0;
  ::cfsetispeed(&tio, speed);
  ::cfsetospeed(&tio, speed);
  if (::tcsetattr(fd_, TCSANOW, &tio) != 0) {
    const std::string why = errnoText();
    ::close(fd_);
    fd_ = -1;
    throw InputError(path, "cannot configure serial port: " + why);
  }
  // Whatever the board sent before we listened is stale.
  ::tcflush(fd_, TCIOFLUSH);
}

SerialPort::~SerialPort() {
  close();
}

SerialPort::SerialPort(SerialPort&& other) noexcept
    : fd_(other.fd_), path_(std::move(other.path_)) {
  other.fd_ = -1;
}

SerialPort& SerialPort::operator=(SerialPort&& other) noexcept {
  if (this != &other) {
    close();
    fd_ = other.fd_;
    path_ = std::move(other.path_);
    other.fd_ = -1;
  }
  return *this;
}

void SerialPort::close() noexcept {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

SerialPort::ReadResult SerialPort::read(std::uint8_t* buf, std::size_t cap, std::size_t& got,
                                        int timeout_ms) {
  got = 0;
  if (fd_ < 0) return ReadResult::Closed;
  pollfd p{fd_, POLLIN, 0};
  const int r = ::poll(&p, 1, timeout_ms);
  if (r < 0) return errno == EINTR ? ReadResult::Timeout : ReadResult::Closed;
  if (r == 0) return ReadResult::Timeout;
  if (p.revents & POLLIN) {
    const ssize_t n = ::read(fd_, buf, cap);
    if (n > 0) {
      got = static_cast<std::size_t>(n);
      return ReadResult::Data;
    }
    if (n < 0 && (errno == EAGAIN || errno == EINTR)) return ReadResult::Timeout;
    return ReadResult::Closed;  // 0 bytes after POLLIN, or EIO: the other end is gone
  }
  if (p.revents & (POLLHUP | POLLERR | POLLNVAL)) return ReadResult::Closed;
  return ReadResult::Timeout;
}

bool SerialPort::write(const std::uint8_t* data, std::size_t n, int timeout_ms) noexcept {
  if (fd_ < 0) return false;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
  std::size_t done = 0;
  while (done < n) {
    const ssize_t w = ::write(fd_, data + done, n - done);
    if (w > 0) {
      done += static_cast<std::size_t>(w);
      continue;
    }
    if (w < 0 && errno != EAGAIN && errno != EINTR) return false;
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
                          deadline - std::chrono::steady_clock::now())
                          .count();
    if (left <= 0) return false;
    pollfd p{fd_, POLLOUT, 0};
    if (::poll(&p, 1, static_cast<int>(left)) <= 0) return false;
    if (p.revents & (POLLHUP | POLLERR | POLLNVAL)) return false;
  }
  return true;
}

}  // namespace headscan::arduino
