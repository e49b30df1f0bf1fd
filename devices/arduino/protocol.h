#pragma once
// The binary protocol between the host and the robot's Arduino board (the
// composite sensor and the wheel controller). docs/hardware.md is the
// specification; this header is its host-side implementation, free of I/O so
// that the decoder can be fuzzed and tested on plain byte arrays.
//
// Frame (all multi-byte fields little-endian):
//
//   offset size field
//   0      2    sync 0xA5 0x5A
//   2      1    payload length N (0..kMaxPayload)
//   3      1    message type (MessageType)
//   4      2    sequence number, one counter per message type and direction
//   6      4    timestamp, microseconds of the sender's clock (wraps at 2^32)
//   10     N    payload
//   10+N   2    CRC-16/CCITT-FALSE over bytes 2 .. 9+N (length to payload end)
//
// CRC-16/CCITT-FALSE: polynomial 0x1021, initial value 0xFFFF, no reflection,
// no final xor; crc16("123456789") == 0x29B1.

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace headscan::arduino {

inline constexpr std::uint8_t kProtocolVersion = 1;
inline constexpr std::uint8_t kSync0 = 0xA5;
inline constexpr std::uint8_t kSync1 = 0x5A;
inline constexpr std::size_t kHeaderSize = 10;
inline constexpr std::size_t kMaxPayload = 64;
inline constexpr std::size_t kCrcSize = 2;
inline constexpr std::size_t kMaxFrameSize = kHeaderSize + kMaxPayload + kCrcSize;

/// CRC-16/CCITT-FALSE of `n` bytes, continuing from `crc` (0xFFFF to start).
std::uint16_t crc16(const std::uint8_t* data, std::size_t n, std::uint16_t crc = 0xFFFF);

enum class MessageType : std::uint8_t {
  // board -> host
  Hello = 0x01,     // protocol and firmware versions, board id, scales, rates
  Imu = 0x02,       // one raw gyro/accel/mag sample
  Odometry = 0x03,  // cumulative encoder ticks of both wheels
  Status = 0x04,    // state, faults, target/measured speeds, PID outputs
  Ack = 0x05,       // answer to a command
  // host -> board
  HelloRequest = 0x10,
  Start = 0x11,  // start streaming and drive at the given speeds
  Stop = 0x12,   // orderly stop of the wheels and the streams
  SetSpeeds = 0x13,
  StatusRequest = 0x14,
  Heartbeat = 0x15,
  EmergencyStop = 0x16,
};

/// Name for logs and error messages ("imu", "start", ...; "0x7f" when unknown).
std::string messageName(std::uint8_t type);

/// One decoded frame; the payload's meaning depends on the type.
struct Frame {
  std::uint8_t type = 0;
  std::uint16_t seq = 0;
  std::uint32_t t_us = 0;
  std::uint8_t length = 0;
  std::array<std::uint8_t, kMaxPayload> payload{};
};

/// Serialises a frame (payload length must be <= kMaxPayload).
/// @throws std::invalid_argument when the payload is too long.
std::vector<std::uint8_t> encodeFrame(std::uint8_t type, std::uint16_t seq, std::uint32_t t_us,
                                      const std::uint8_t* payload, std::size_t length);
std::vector<std::uint8_t> encodeFrame(const Frame& f);

// ---- payloads --------------------------------------------------------------

/// Board state in Status.state.
enum class BoardState : std::uint8_t {
  Idle = 0,      // motors off, streams off
  Running = 1,   // streams on, PID driving the wheels
  EStopped = 2,  // emergency stop: motors off until the next Start
  Watchdog = 3,  // the host went silent: motors off until the next Start
};

/// Status.faults bits.
enum FaultBits : std::uint8_t {
  kFaultWatchdog = 0x01,    // motors halted because the host stopped talking
  kFaultEStop = 0x02,       // motors halted by an emergency stop
  kFaultImu = 0x04,         // an I2C read of the sensor failed
  kFaultMotorStall = 0x08,  // PWM saturated with no encoder pulses
  kFaultRxError = 0x10,     // the board received a corrupted frame
};

/// Ack.result.
enum class AckResult : std::uint8_t {
  Ok = 0,
  BadPayload = 1,  // wrong length or values out of range
  Refused = 2,     // not allowed in this state
  Unknown = 3,     // unknown message type
};

/// Hello (44 bytes). Scales convert the raw IMU integers to SI units in the
/// board frame: gyro rad/s per LSB, accel m/s^2 per LSB, mag microtesla per LSB.
struct Hello {
  std::uint8_t protocol_version = kProtocolVersion;
  std::uint8_t firmware_major = 1;
  std::uint8_t firmware_minor = 0;
  std::uint8_t flags = 0;          // reserved, 0
  std::array<char, 8> board_id{};  // ASCII, NUL padded
  std::uint32_t boot_id = 0;       // random at each boot: tells a reset from a cable glitch
  std::uint16_t imu_rate_hz = 100;
  std::uint16_t odometry_rate_hz = 50;
  std::uint16_t ticks_per_rev = 663;
  std::uint16_t watchdog_ms = 250;
  float gyro_scale = 0;                   // rad/s per LSB
  float accel_scale = 0;                  // m/s^2 per LSB
  float mag_scale = 0;                    // uT per LSB
  std::uint32_t wheel_radius_um = 32500;  // micrometres
  std::uint32_t track_um = 0;

  std::string boardId() const;
};

/// Imu (18 bytes): gyro, accel, mag, x y z each, int16 raw counts, board frame.
struct ImuRaw {
  std::array<std::int16_t, 3> gyro{};
  std::array<std::int16_t, 3> accel{};
  std::array<std::int16_t, 3> mag{};
};

/// Odometry (8 bytes): cumulative ticks since boot, forward positive.
struct OdometryRaw {
  std::int32_t left_ticks = 0;
  std::int32_t right_ticks = 0;
};

/// Status (16 bytes). Speeds in centi-rpm, PID outputs in PWM counts (-255..255).
struct Status {
  BoardState state = BoardState::Idle;
  std::uint8_t faults = 0;
  std::int16_t target_left_crpm = 0;
  std::int16_t target_right_crpm = 0;
  std::int16_t measured_left_crpm = 0;
  std::int16_t measured_right_crpm = 0;
  std::int16_t pwm_left = 0;
  std::int16_t pwm_right = 0;
  std::uint16_t rx_errors = 0;  // corrupted frames the board received since boot
};

/// Ack (4 bytes): which command (type, seq) and the result.
struct Ack {
  std::uint8_t type = 0;
  std::uint16_t seq = 0;
  AckResult result = AckResult::Ok;
};

/// Start and SetSpeeds (4 bytes): wheel speeds in centi-rpm, forward positive.
struct Speeds {
  std::int16_t left_crpm = 0;
  std::int16_t right_crpm = 0;
};

/// HelloRequest (1 byte): the host's protocol version.
struct HelloRequest {
  std::uint8_t host_protocol_version = kProtocolVersion;
};

// Encoders give the payload bytes; decoders return nullopt when the frame's
// type or length does not match (never read past `f.length`).
std::vector<std::uint8_t> encode(const Hello&);
std::vector<std::uint8_t> encode(const ImuRaw&);
std::vector<std::uint8_t> encode(const OdometryRaw&);
std::vector<std::uint8_t> encode(const Status&);
std::vector<std::uint8_t> encode(const Ack&);
std::vector<std::uint8_t> encode(const Speeds&);
std::vector<std::uint8_t> encode(const HelloRequest&);
std::optional<Hello> decodeHello(const Frame& f);
std::optional<ImuRaw> decodeImu(const Frame& f);
std::optional<OdometryRaw> decodeOdometry(const Frame& f);
std::optional<Status> decodeStatus(const Frame& f);
std::optional<Ack> decodeAck(const Frame& f);
std::optional<Speeds> decodeSpeeds(const Frame& f);
std::optional<HelloRequest> decodeHelloRequest(const Frame& f);

// ---- streaming decoder -----------------------------------------------------

/// What the decoder found besides good frames.
enum class DecodeError {
  Skipped,  // `bytes` bytes before a sync pattern were not part of a frame
  Length,   // a header announced a payload longer than kMaxPayload
  Crc,      // a complete frame failed its CRC
};
const char* toString(DecodeError e);

struct DecodeEvent {
  bool ok = false;  // true: `frame` is valid; false: `error` says what went wrong
  Frame frame;
  DecodeError error = DecodeError::Skipped;
  std::size_t bytes = 0;  // bytes concerned by an error
};

/// Turns an arbitrary byte stream, fed in chunks of any size, into frames.
/// It holds at most kMaxFrameSize bytes, never reads outside what it was
/// given, and resynchronises after any damage: a frame failing its CRC (or
/// announcing an impossible length) costs one byte, after which the decoder
/// searches the bytes it holds for the next sync pattern, so frames that
/// follow a corrupted one are not lost with it.
class Decoder {
 public:
  /// Appends the events found in `data[0, n)` to `out` (which it does not clear).
  void feed(const std::uint8_t* data, std::size_t n, std::vector<DecodeEvent>& out);
  /// Forgets any partial frame (after a reconnect).
  void reset();
  /// Bytes held waiting for the rest of a frame.
  std::size_t buffered() const { return len_; }

  struct Counters {
    std::uint64_t frames = 0;
    std::uint64_t crc_errors = 0;
    std::uint64_t length_errors = 0;
    std::uint64_t skipped_bytes = 0;
  };
  const Counters& counters() const { return counters_; }

 private:
  void drain(std::vector<DecodeEvent>& out);
  void discard(std::size_t n);
  void flushSkipped(std::vector<DecodeEvent>& out);

  std::array<std::uint8_t, kMaxFrameSize> buf_{};
  std::size_t len_ = 0;
  std::size_t skipped_ = 0;  // skipped bytes not yet reported
  Counters counters_;
};

}  // namespace headscan::arduino
