#include "devices/arduino/protocol.h"

#include <algorithm>
#include <cstring>
#include <stdexcept>

namespace headscan::arduino {

std::uint16_t crc16(const std::uint8_t* data, std::size_t n, std::uint16_t crc) {
  // Bitwise rather than table-driven: the same few lines run on the AVR,
  // where 512 bytes of table would cost RAM, and frames are short.
  for (std::size_t i = 0; i < n; ++i) {
    crc ^= static_cast<std::uint16_t>(data[i]) << 8;
    for (int b = 0; b < 8; ++b)
      crc = (crc & 0x8000) ? static_cast<std::uint16_t>((crc << 1) ^ 0x1021)
                           : static_cast<std::uint16_t>(crc << 1);
  }
  return crc;
}

std::string messageName(std::uint8_t type) {
  switch (static_cast<MessageType>(type)) {
    case MessageType::Hello:
      return "hello";
    case MessageType::Imu:
      return "imu";
    case MessageType::Odometry:
      return "odometry";
    case MessageType::Status:
      return "status";
    case MessageType::Ack:
      return "ack";
    case MessageType::HelloRequest:
      return "hello-request";
    case MessageType::Start:
      return "start";
    case MessageType::Stop:
      return "stop";
    case MessageType::SetSpeeds:
      return "set-speeds";
    case MessageType::StatusRequest:
      return "status-request";
    case MessageType::Heartbeat:
      return "heartbeat";
    case MessageType::EmergencyStop:
      return "emergency-stop";
  }
  static const char* hex = "0123456789abcdef";
  return std::string("0x") + hex[type >> 4] + hex[type & 15];
}

namespace {

// Little-endian writer and bounds-checked reader for payloads.
struct Writer {
  std::vector<std::uint8_t> bytes;
  void u8(std::uint8_t v) { bytes.push_back(v); }
  void u16(std::uint16_t v) {
    u8(static_cast<std::uint8_t>(v));
    u8(static_cast<std::uint8_t>(v >> 8));
  }
  void i16(std::int16_t v) { u16(static_cast<std::uint16_t>(v)); }
  void u32(std::uint32_t v) {
    u16(static_cast<std::uint16_t>(v));
    u16(static_cast<std::uint16_t>(v >> 16));
  }
  void i32(std::int32_t v) { u32(static_cast<std::uint32_t>(v)); }
  void f32(float v) {
    std::uint32_t u;
    static_assert(sizeof(u) == sizeof(v));
    std::memcpy(&u, &v, sizeof(u));
    u32(u);
  }
};

struct Reader {
  const std::uint8_t* p;
  std::size_t n;
  std::size_t at = 0;
  std::uint8_t u8() { return at < n ? p[at++] : 0; }
  std::uint16_t u16() {
    const std::uint16_t lo = u8();
    return static_cast<std::uint16_t>(lo | (u8() << 8));
  }
  std::int16_t i16() { return static_cast<std::int16_t>(u16()); }
  std::uint32_t u32() {
    const std::uint32_t lo = u16();
    return lo | (static_cast<std::uint32_t>(u16()) << 16);
  }
  std::int32_t i32() { return static_cast<std::int32_t>(u32()); }
  float f32() {
    const std::uint32_t u = u32();
    float v;
    std::memcpy(&v, &u, sizeof(v));
    return v;
  }
};

bool matches(const Frame& f, MessageType t, std::size_t length) {
  return f.type == static_cast<std::uint8_t>(t) && f.length == length;
}

constexpr std::size_t kHelloSize = 44;
constexpr std::size_t kImuSize = 18;
constexpr std::size_t kOdometrySize = 8;
constexpr std::size_t kStatusSize = 16;
constexpr std::size_t kAckSize = 4;
constexpr std::size_t kSpeedsSize = 4;
constexpr std::size_t kHelloRequestSize = 1;

}  // namespace

std::vector<std::uint8_t> encodeFrame(std::uint8_t type, std::uint16_t seq, std::uint32_t t_us,
                                      const std::uint8_t* payload, std::size_t length) {
  if (length > kMaxPayload)
    throw std::invalid_argument("protocol: payload of " + std::to_string(length) +
                                " bytes is longer than " + std::to_string(kMaxPayload));
  Writer w;
  w.bytes.reserve(kHeaderSize + length + kCrcSize);
  w.u8(kSync0);
  w.u8(kSync1);
  w.u8(static_cast<std::uint8_t>(length));
  w.u8(type);
  w.u16(seq);
  w.u32(t_us);
  w.bytes.insert(w.bytes.end(), payload, payload + length);
  w.u16(crc16(w.bytes.data() + 2, w.bytes.size() - 2));
  return std::move(w.bytes);
}

std::vector<std::uint8_t> encodeFrame(const Frame& f) {
  return encodeFrame(f.type, f.seq, f.t_us, f.payload.data(),
                     std::min<std::size_t>(f.length, kMaxPayload));
}

std::string Hello::boardId() const {
  std::size_t n = 0;
  while (n < board_id.size() && board_id[n] != '\0')
    ++n;
  std::string s(board_id.data(), n);
  for (char& c : s)
    if (c < 0x20 || c > 0x7e) c = '?';  // shown to people and written to manifests
  return s;
}

std::vector<std::uint8_t> encode(const Hello& h) {
  Writer w;
  w.u8(h.protocol_version);
  w.u8(h.firmware_major);
  w.u8(h.firmware_minor);
  w.u8(h.flags);
  for (char c : h.board_id)
    w.u8(static_cast<std::uint8_t>(c));
  w.u32(h.boot_id);
  w.u16(h.imu_rate_hz);
  w.u16(h.odometry_rate_hz);
  w.u16(h.ticks_per_rev);
  w.u16(h.watchdog_ms);
  w.f32(h.gyro_scale);
  w.f32(h.accel_scale);
  w.f32(h.mag_scale);
  w.u32(h.wheel_radius_um);
  w.u32(h.track_um);
  return std::move(w.bytes);
}

std::optional<Hello> decodeHello(const Frame& f) {
  // The version byte comes first and the length is checked only after it, so
  // a board of another version whose Hello grew or shrank is still told
  // apart from garbage: the caller sees its version and refuses it clearly.
  if (f.type != static_cast<std::uint8_t>(MessageType::Hello) || f.length < 1) return std::nullopt;
  Reader r{f.payload.data(), std::min<std::size_t>(f.length, kMaxPayload)};
  Hello h;
  h.protocol_version = r.u8();
  if (h.protocol_version != kProtocolVersion) return h;
  if (f.length != kHelloSize) return std::nullopt;
  h.firmware_major = r.u8();
  h.firmware_minor = r.u8();
  h.flags = r.u8();
  for (char& c : h.board_id)
    c = static_cast<char>(r.u8());
  h.boot_id = r.u32();
  h.imu_rate_hz = r.u16();
  h.odometry_rate_hz = r.u16();
  h.ticks_per_rev = r.u16();
  h.watchdog_ms = r.u16();
  h.gyro_scale = r.f32();
  h.accel_scale = r.f32();
  h.mag_scale = r.f32();
  h.wheel_radius_um = r.u32();
  h.track_um = r.u32();
  return h;
}

std::vector<std::uint8_t> encode(const ImuRaw& s) {
  Writer w;
  for (auto v : s.gyro)
    w.i16(v);
  for (auto v : s.accel)
    w.i16(v);
  for (auto v : s.mag)
    w.i16(v);
  return std::move(w.bytes);
}

std::optional<ImuRaw> decodeImu(const Frame& f) {
  if (!matches(f, MessageType::Imu, kImuSize)) return std::nullopt;
  Reader r{f.payload.data(), f.length};
  ImuRaw s;
  for (auto& v : s.gyro)
    v = r.i16();
  for (auto& v : s.accel)
    v = r.i16();
  for (auto& v : s.mag)
    v = r.i16();
  return s;
}

std::vector<std::uint8_t> encode(const OdometryRaw& o) {
  Writer w;
  w.i32(o.left_ticks);
  w.i32(o.right_ticks);
  return std::move(w.bytes);
}

std::optional<OdometryRaw> decodeOdometry(const Frame& f) {
  if (!matches(f, MessageType::Odometry, kOdometrySize)) return std::nullopt;
  Reader r{f.payload.data(), f.length};
  OdometryRaw o;
  o.left_ticks = r.i32();
  o.right_ticks = r.i32();
  return o;
}

std::vector<std::uint8_t> encode(const Status& s) {
  Writer w;
  w.u8(static_cast<std::uint8_t>(s.state));
  w.u8(s.faults);
  w.i16(s.target_left_crpm);
  w.i16(s.target_right_crpm);
  w.i16(s.measured_left_crpm);
  w.i16(s.measured_right_crpm);
  w.i16(s.pwm_left);
  w.i16(s.pwm_right);
  w.u16(s.rx_errors);
  return std::move(w.bytes);
}

std::optional<Status> decodeStatus(const Frame& f) {
  if (!matches(f, MessageType::Status, kStatusSize)) return std::nullopt;
  Reader r{f.payload.data(), f.length};
  Status s;
  const std::uint8_t state = r.u8();
  if (state > static_cast<std::uint8_t>(BoardState::Watchdog)) return std::nullopt;
  s.state = static_cast<BoardState>(state);
  s.faults = r.u8();
  s.target_left_crpm = r.i16();
  s.target_right_crpm = r.i16();
  s.measured_left_crpm = r.i16();
  s.measured_right_crpm = r.i16();
  s.pwm_left = r.i16();
  s.pwm_right = r.i16();
  s.rx_errors = r.u16();
  return s;
}

std::vector<std::uint8_t> encode(const Ack& a) {
  Writer w;
  w.u8(a.type);
  w.u16(a.seq);
  w.u8(static_cast<std::uint8_t>(a.result));
  return std::move(w.bytes);
}

std::optional<Ack> decodeAck(const Frame& f) {
  if (!matches(f, MessageType::Ack, kAckSize)) return std::nullopt;
  Reader r{f.payload.data(), f.length};
  Ack a;
  a.type = r.u8();
  a.seq = r.u16();
  const std::uint8_t result = r.u8();
  if (result > static_cast<std::uint8_t>(AckResult::Unknown)) return std::nullopt;
  a.result = static_cast<AckResult>(result);
  return a;
}

std::vector<std::uint8_t> encode(const Speeds& s) {
  Writer w;
  w.i16(s.left_crpm);
  w.i16(s.right_crpm);
  return std::move(w.bytes);
}

std::optional<Speeds> decodeSpeeds(const Frame& f) {
  const bool speedsType = f.type == static_cast<std::uint8_t>(MessageType::Start) ||
                          f.type == static_cast<std::uint8_t>(MessageType::SetSpeeds);
  if (!speedsType || f.length != kSpeedsSize) return std::nullopt;
  Reader r{f.payload.data(), f.length};
  Speeds s;
  s.left_crpm = r.i16();
  s.right_crpm = r.i16();
  return s;
}

std::vector<std::uint8_t> encode(const HelloRequest& h) {
  return {h.host_protocol_version};
}

std::optional<HelloRequest> decodeHelloRequest(const Frame& f) {
  if (!matches(f, MessageType::HelloRequest, kHelloRequestSize)) return std::nullopt;
  return HelloRequest{f.payload[0]};
}

// ---- decoder -----------------------------------------------------------------

const char* toString(DecodeError e) {
  switch (e) {
    case DecodeError::Skipped:
      return "skipped";
    case DecodeError::Length:
      return "length";
    case DecodeError::Crc:
      return "crc";
  }
  return "?";
}

void Decoder::reset() {
  len_ = 0;
  skipped_ = 0;
}

void Decoder::discard(std::size_t n) {
  n = std::min(n, len_);
  std::memmove(buf_.data(), buf_.data() + n, len_ - n);
  len_ -= n;
}

void Decoder::flushSkipped(std::vector<DecodeEvent>& out) {
  if (skipped_ == 0) return;
  DecodeEvent e;
  e.error = DecodeError::Skipped;
  e.bytes = skipped_;
  out.push_back(e);
  skipped_ = 0;
}

void Decoder::feed(const std::uint8_t* data, std::size_t n, std::vector<DecodeEvent>& out) {
  std::size_t i = 0;
  while (i < n) {
    // Copy as much as fits, then take out what is complete; drain() always
    // leaves room (it keeps less than one whole frame).
    const std::size_t room = buf_.size() - len_;
    const std::size_t take = std::min(room, n - i);
    std::memcpy(buf_.data() + len_, data + i, take);
    len_ += take;
    i += take;
    drain(out);
  }
}

void Decoder::drain(std::vector<DecodeEvent>& out) {
  for (;;) {
    // Align on a sync pattern: a lone 0xA5 at the end may start one.
    std::size_t skip = 0;
    while (skip < len_ && !(buf_[skip] == kSync0 && (skip + 1 == len_ || buf_[skip + 1] == kSync1)))
      ++skip;
    if (skip > 0) {
      discard(skip);
      skipped_ += skip;
      counters_.skipped_bytes += skip;
    }
    if (len_ < kHeaderSize) return;
    flushSkipped(out);
    const std::size_t length = buf_[2];
    if (length > kMaxPayload) {
      ++counters_.length_errors;
      DecodeEvent e;
      e.error = DecodeError::Length;
      e.bytes = 1;
      out.push_back(e);
      discard(1);
      continue;
    }
    const std::size_t total = kHeaderSize + length + kCrcSize;
    if (len_ < total) return;
    const std::uint16_t want = static_cast<std::uint16_t>(buf_[total - 2] | (buf_[total - 1] << 8));
    if (crc16(buf_.data() + 2, total - 4) != want) {
      ++counters_.crc_errors;
      DecodeEvent e;
      e.error = DecodeError::Crc;
      e.bytes = total;
      out.push_back(e);
      // Only the sync byte is dropped: the rest is searched again, since a
      // corrupted length may have swallowed the good frames that follow.
      discard(1);
      continue;
    }
    DecodeEvent e;
    e.ok = true;
    e.frame.length = static_cast<std::uint8_t>(length);
    e.frame.type = buf_[3];
    e.frame.seq = static_cast<std::uint16_t>(buf_[4] | (buf_[5] << 8));
    e.frame.t_us =
        static_cast<std::uint32_t>(buf_[6]) | (static_cast<std::uint32_t>(buf_[7]) << 8) |
        (static_cast<std::uint32_t>(buf_[8]) << 16) | (static_cast<std::uint32_t>(buf_[9]) << 24);
    std::memcpy(e.frame.payload.data(), buf_.data() + kHeaderSize, length);
    out.push_back(e);
    ++counters_.frames;
    discard(total);
  }
}

}  // namespace headscan::arduino
