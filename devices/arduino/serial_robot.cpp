#include "devices/arduino/serial_robot.h"

#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <deque>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <optional>
#include <sstream>
#include <thread>

#include "devices/arduino/protocol.h"
#include "devices/arduino/serial_port.h"
#include "engine/core/error.h"
#include "engine/robot/differential_drive.h"

namespace headscan {

using namespace arduino;
using Clock = std::chrono::steady_clock;

namespace {

double secondsSince(Clock::time_point t0, Clock::time_point t) {
  return std::chrono::duration<double>(t - t0).count();
}

/// What a stream's sequence numbers and timestamps say about losses.
struct StreamTrack {
  const char* name;
  bool have = false;  // a sample arrived since the connection (or boot) began
  std::uint16_t last_seq = 0;
  double last_t = 0;  // board seconds of the last good sample
  Clock::time_point last_host{};
  bool crc_since_last = false;      // damage seen since the last good sample
  std::optional<double> open_from;  // a gap known to be open (stall, disconnect)
  std::string open_reason;
  bool seq_restart = false;  // the board rebooted: the next sequence number starts anew
};

struct HelloAt {
  Hello hello;
  std::uint32_t t_us = 0;
};

/// Sends HelloRequest every 200 ms and waits for a Hello until `deadline`.
/// Frames of other types are dropped: before the board's boot is known, their
/// timestamps and counters cannot be placed (the gap they leave is reported).
std::optional<HelloAt> awaitHello(SerialPort& port, Decoder& dec, Clock::time_point deadline,
                                  std::uint16_t& tx_seq, std::mutex& write_mu) {
  std::vector<DecodeEvent> events;
  std::uint8_t buf[512];
  Clock::time_point next_ask = Clock::now();
  while (Clock::now() < deadline) {
    if (Clock::now() >= next_ask) {
      const auto payload = encode(HelloRequest{});
      const auto frame = encodeFrame(static_cast<std::uint8_t>(MessageType::HelloRequest), tx_seq++,
                                     0, payload.data(), payload.size());
      std::lock_guard<std::mutex> lock(write_mu);
      port.write(frame.data(), frame.size(), 50);
      next_ask = Clock::now() + std::chrono::milliseconds(200);
    }
    std::size_t got = 0;
    const auto r = port.read(buf, sizeof buf, got, 20);
    if (r == SerialPort::ReadResult::Closed) return std::nullopt;
    if (r != SerialPort::ReadResult::Data) continue;
    events.clear();
    dec.feed(buf, got, events);
    for (const DecodeEvent& e : events)
      if (e.ok)
        if (auto h = decodeHello(e.frame)) return HelloAt{*h, e.frame.t_us};
  }
  return std::nullopt;
}

/// Empty when the Hello's numbers are usable, else what is wrong.
std::string checkHello(const Hello& h) {
  auto good = [](float s) { return std::isfinite(s) && s > 0; };
  if (!good(h.gyro_scale) || !good(h.accel_scale) || !good(h.mag_scale))
    return "hello: IMU scale factors must be positive";
  if (h.imu_rate_hz == 0 || h.imu_rate_hz > 2000 || h.odometry_rate_hz == 0 ||
      h.odometry_rate_hz > 2000)
    return "hello: stream rates must be in 1..2000 Hz";
  if (h.ticks_per_rev == 0) return "hello: ticks_per_rev must be positive";
  if (h.wheel_radius_um == 0 || h.track_um == 0) return "hello: wheel radius and track must be set";
  if (h.watchdog_ms == 0) return "hello: the board reports no watchdog";
  return {};
}

std::string versionMismatch(int board) {
  return "the board speaks protocol version " + std::to_string(board) +
         ", this host speaks version " + std::to_string(kProtocolVersion) +
         ": flash the firmware of this release (devices/firmware, docs/hardware.md)";
}

std::int16_t centiRpm(const std::string& path, const char* wheel, double rpm) {
  if (!std::isfinite(rpm) || std::fabs(rpm) > 200.0)
    throw InputError(path, std::string(wheel) + " wheel speed " + std::to_string(rpm) +
                               " rpm is outside [-200, 200]");
  return static_cast<std::int16_t>(std::lround(rpm * 100.0));
}

}  // namespace

struct SerialRobot::Impl {
  std::string path;
  SerialRobotOptions opt;
  Clock::time_point t_open = Clock::now();

  // The port: read and reopened only by the reader thread; written by every
  // thread under write_mu, which close and reopen also take.
  SerialPort port;
  std::mutex write_mu;
  std::uint16_t tx_seq[256] = {};

  mutable std::mutex mu;  // everything below
  std::condition_variable cv;
  Hello hello;
  std::uint32_t boot_id = 0;
  bool connected = false;
  bool gave_up = false;
  bool streaming = false;  // Start acknowledged, Stop not yet sent
  double left_rpm = 0, right_rpm = 0;
  std::optional<Status> status;
  std::uint64_t status_count = 0;
  std::deque<Ack> acks;
  RobotSamples pending;
  SerialLinkStats stats;
  StreamTrack imu{"imu"}, odo{"odometry"};
  // Board clock: raw 32-bit microseconds unwrapped, plus an epoch that keeps
  // time monotonic across a board reset.
  bool have_raw = false;
  std::uint32_t last_raw = 0;
  std::int64_t wrap_us = 0;
  std::int64_t epoch_us = 0;
  std::int64_t last_board_us = 0;
  Clock::time_point last_frame_host{};
  std::optional<double> host_minus_board;  // seconds, smallest latency seen
  std::int64_t tick_offset_l = 0, tick_offset_r = 0;
  std::int64_t last_l = 0, last_r = 0;
  Clock::time_point down_since{};

  Decoder dec;
  std::atomic<bool> quit{false};
  std::thread reader, heart;
  std::mutex heart_mu;
  std::condition_variable heart_cv;

  // ---- sending ----
  std::uint16_t send(MessageType type, const std::vector<std::uint8_t>& payload) noexcept {
    try {
      std::lock_guard<std::mutex> lock(write_mu);
      const std::uint8_t t = static_cast<std::uint8_t>(type);
      const std::uint16_t seq = tx_seq[t]++;
      const auto us = static_cast<std::uint32_t>(
          std::chrono::duration_cast<std::chrono::microseconds>(Clock::now() - t_open).count());
      const auto frame = encodeFrame(t, seq, us, payload.data(), payload.size());
      port.write(frame.data(), frame.size(), 50);
      return seq;
    } catch (...) {
      return 0;  // out of memory encoding 30 bytes: nothing better to do in noexcept paths
    }
  }

  /// Sends a command and waits for its Ack, three tries.
  std::optional<AckResult> command(MessageType type, const std::vector<std::uint8_t>& payload) {
    for (int attempt = 0; attempt < 3; ++attempt) {
      const std::uint16_t seq = send(type, payload);
      std::unique_lock<std::mutex> lock(mu);
      const auto deadline =
          Clock::now() + std::chrono::duration_cast<Clock::duration>(
                             std::chrono::duration<double>(opt.command_timeout_s));
      std::optional<AckResult> result;
      cv.wait_until(lock, deadline, [&] {
        for (const Ack& a : acks)
          if (a.type == static_cast<std::uint8_t>(type) && a.seq == seq) result = a.result;
        return result.has_value() || quit.load();
      });
      if (result) return result;
    }
    return std::nullopt;
  }

  // ---- receiving (reader thread, mu held) ----
  double boardSeconds(std::uint32_t raw) {
    if (have_raw && raw < last_raw && last_raw - raw > 0x80000000u) wrap_us += 0x100000000LL;
    have_raw = true;
    last_raw = raw;
    const std::int64_t us = wrap_us + raw + epoch_us;
    last_board_us = std::max(last_board_us, us);
    return us * 1e-6;
  }

  /// Host minus board time: the smallest seen (the least-delayed frame),
  /// following a slow drift of the two clocks upwards.
  void noteClock(double board_t, Clock::time_point host) {
    const double o = secondsSince(t_open, host) - board_t;
    if (!host_minus_board || o < *host_minus_board)
      host_minus_board = o;
    else
      *host_minus_board += 1e-4 * (o - *host_minus_board);
  }

  /// A (re)connection to a board whose Hello arrived at raw time `t_us`.
  void adoptBoot(const Hello& h, std::uint32_t t_us, bool first) {
    const bool reset = !first && h.boot_id != boot_id;
    if (reset) {
      // The board rebooted: its clock and counters restart at zero. Keep the
      // session's board time running from where it was (plus the time the
      // host saw pass) and the ticks cumulative.
      ++stats.board_resets;
      const auto elapsed_us =
          static_cast<std::int64_t>(secondsSince(last_frame_host, Clock::now()) * 1e6);
      epoch_us = last_board_us + std::max<std::int64_t>(elapsed_us, 1) - t_us;
      wrap_us = 0;
      have_raw = false;
      tick_offset_l = last_l;
      tick_offset_r = last_r;
      imu.seq_restart = odo.seq_restart = true;
    }
    hello = h;
    boot_id = h.boot_id;
    last_frame_host = Clock::now();
    noteClock(boardSeconds(t_us), last_frame_host);
  }

  void openGap(StreamTrack& s, const std::string& reason) {
    if (!s.have) return;
    if (!s.open_from) {
      s.open_from = s.last_t;
      s.open_reason = reason;
    } else if (reason == "disconnect") {
      s.open_reason = reason;  // a stall that turned out to be an unplug
    }
  }

  /// Bookkeeping of one good sample; false when it must be dropped (a
  /// duplicate or one older than the last).
  bool track(StreamTrack& s, std::uint16_t seq, double t, std::uint64_t& lost) {
    const Clock::time_point now = Clock::now();
    if (s.have && !s.seq_restart) {
      const std::uint16_t d = static_cast<std::uint16_t>(seq - s.last_seq);
      if (d == 0 || d > 0x8000 || t <= s.last_t) return false;
      if (d > 1) {
        lost += d - 1u;
        const std::string reason =
            s.open_from ? s.open_reason : (s.crc_since_last ? "crc" : "sequence");
        pending.gaps.push_back({s.name, s.open_from.value_or(s.last_t), t, reason});
      }
      // d == 1 with a gap open: the stream was late, nothing was lost.
    } else if (s.have && s.seq_restart) {
      pending.gaps.push_back(
          {s.name, s.open_from.value_or(s.last_t), t, s.open_from ? s.open_reason : "reset"});
    }
    s.open_from.reset();
    s.open_reason.clear();
    s.crc_since_last = false;
    s.seq_restart = false;
    s.have = true;
    s.last_seq = seq;
    s.last_t = t;
    s.last_host = now;
    return true;
  }

  void onFrame(const Frame& f) {
    std::lock_guard<std::mutex> lock(mu);
    ++stats.frames;
    const Clock::time_point now = Clock::now();
    if (f.type == static_cast<std::uint8_t>(MessageType::Hello)) {
      // An unsolicited Hello: the board reset without the port closing (its
      // own watchdog, a brown-out).
      if (auto h = decodeHello(f); h && h->protocol_version == kProtocolVersion &&
                                   checkHello(*h).empty() && h->boot_id != boot_id) {
        last_frame_host = now;
        adoptBoot(*h, f.t_us, false);
        if (streaming && opt.resume_after_reconnect) resumeLater = true;
      }
      return;
    }
    const double t = boardSeconds(f.t_us);
    last_frame_host = now;
    noteClock(t, now);
    switch (static_cast<MessageType>(f.type)) {
      case MessageType::Imu:
        if (auto raw = decodeImu(f)) {
          if (!track(imu, f.seq, t, stats.lost_imu)) return;
          ImuSample s;
          s.t = t;
          Eigen::Vector3d g, a, m;
          for (int i = 0; i < 3; ++i) {
            g[i] = raw->gyro[i] * static_cast<double>(hello.gyro_scale);
            a[i] = raw->accel[i] * static_cast<double>(hello.accel_scale);
            m[i] = raw->mag[i] * static_cast<double>(hello.mag_scale);
          }
          s.gyro = opt.R_camera_board * g;
          s.accel = opt.R_camera_board * a;
          s.mag = opt.R_camera_board * m;
          pending.imu.push_back(s);
        } else {
          imu.crc_since_last =
              true;  // right CRC, wrong size: a firmware bug, but lost all the same
        }
        break;
      case MessageType::Odometry:
        if (auto raw = decodeOdometry(f)) {
          if (!track(odo, f.seq, t, stats.lost_odometry)) return;
          OdometrySample s;
          s.t = t;
          s.left_ticks = tick_offset_l + raw->left_ticks;
          s.right_ticks = tick_offset_r + raw->right_ticks;
          last_l = s.left_ticks;
          last_r = s.right_ticks;
          pending.odometry.push_back(s);
        } else {
          odo.crc_since_last = true;
        }
        break;
      case MessageType::Status:
        if (auto st = decodeStatus(f)) {
          status = *st;
          ++status_count;
          cv.notify_all();
        }
        break;
      case MessageType::Ack:
        if (auto a = decodeAck(f)) {
          acks.push_back(*a);
          if (acks.size() > 32) acks.pop_front();
          cv.notify_all();
        }
        break;
      default:
        break;  // host-to-board types echoed back, or newer messages: ignored
    }
  }

  void onDamage(const DecodeEvent& e) {
    std::lock_guard<std::mutex> lock(mu);
    if (e.error == DecodeError::Crc) ++stats.crc_errors;
    if (e.error == DecodeError::Length) ++stats.length_errors;
    if (e.error == DecodeError::Skipped) stats.skipped_bytes += e.bytes;
    // Which stream the damaged bytes belonged to is unknown; the next good
    // sample's sequence number of each stream tells whether it lost one.
    imu.crc_since_last = odo.crc_since_last = true;
  }

  void checkStalls() {
    std::lock_guard<std::mutex> lock(mu);
    if (!streaming || !connected) return;
    const Clock::time_point now = Clock::now();
    for (StreamTrack* s : {&imu, &odo}) {
      if (!s->have || s->open_from) continue;
      if (secondsSince(s->last_host, now) > opt.stall_timeout_s) {
        ++stats.stalls;
        openGap(*s, "stall");
      }
    }
  }

  void closeOpenGaps() {
    for (StreamTrack* s : {&imu, &odo}) {
      if (s->open_from)
        pending.gaps.push_back({s->name, *s->open_from, *s->open_from, s->open_reason});
      s->open_from.reset();
    }
  }

  bool resumeLater = false;

  void onHangup(const std::string& why) {
    {
      std::lock_guard<std::mutex> lock(write_mu);
      port.close();
    }
    std::lock_guard<std::mutex> lock(mu);
    connected = false;
    ++stats.disconnects;
    stats.connected = false;
    stats.last_error = why;
    openGap(imu, "disconnect");
    openGap(odo, "disconnect");
    dec.reset();
    down_since = Clock::now();
    cv.notify_all();
  }

  void tryReconnect() {
    SerialPort p;
    try {
      p = SerialPort(path, opt.baud);
    } catch (const InputError&) {
      return;  // not back yet
    }
    {
      std::lock_guard<std::mutex> lock(write_mu);
      port = std::move(p);
    }
    dec.reset();
    const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                             std::chrono::duration<double>(opt.hello_timeout_s));
    const std::optional<HelloAt> h =
        awaitHello(port, dec, deadline,
                   tx_seq[static_cast<std::uint8_t>(MessageType::HelloRequest)], write_mu);
    std::string why;
    if (!h)
      why = "reopened, but the board did not answer";
    else if (h->hello.protocol_version != kProtocolVersion)
      why = versionMismatch(h->hello.protocol_version);
    else
      why = checkHello(h->hello);
    if (!why.empty()) {
      {
        std::lock_guard<std::mutex> lock(write_mu);
        port.close();
      }
      std::lock_guard<std::mutex> lock(mu);
      stats.last_error = why;
      if (h && h->hello.protocol_version != kProtocolVersion) giveUp();
      return;
    }
    bool resume = false;
    {
      std::lock_guard<std::mutex> lock(mu);
      adoptBoot(h->hello, h->t_us, false);
      connected = true;
      stats.connected = true;
      ++stats.reconnects;
      resume = streaming && opt.resume_after_reconnect;
      // Stall timers restart: the streams have had no chance to arrive yet.
      imu.last_host = odo.last_host = Clock::now();
    }
    if (resume) sendStart();
  }

  void sendStart() {
    double l, r;
    {
      std::lock_guard<std::mutex> lock(mu);
      l = left_rpm;
      r = right_rpm;
    }
    send(MessageType::Start, encode(Speeds{static_cast<std::int16_t>(std::lround(l * 100)),
                                           static_cast<std::int16_t>(std::lround(r * 100))}));
  }

  void giveUp() {  // mu held
    gave_up = true;
    closeOpenGaps();
    cv.notify_all();
  }

  void readerLoop() {
    std::uint8_t buf[1024];
    std::vector<DecodeEvent> events;
    Clock::time_point next_try = Clock::now();
    while (!quit) {
      if (!port.isOpen()) {
        bool stop_trying;
        {
          std::lock_guard<std::mutex> lock(mu);
          stop_trying = gave_up;
          if (!gave_up && secondsSince(down_since, Clock::now()) > opt.reconnect_give_up_s) {
            stats.last_error = "the board did not come back within " +
                               std::to_string(opt.reconnect_give_up_s) + " s";
            giveUp();
            stop_trying = true;
          }
        }
        if (stop_trying || Clock::now() < next_try) {
          std::this_thread::sleep_for(std::chrono::milliseconds(10));
          continue;
        }
        next_try = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                      std::chrono::duration<double>(opt.reconnect_period_s));
        tryReconnect();
        continue;
      }
      std::size_t got = 0;
      const auto r = port.read(buf, sizeof buf, got, 10);
      if (r == SerialPort::ReadResult::Closed) {
        onHangup("the device hung up (unplugged?)");
        continue;
      }
      if (r == SerialPort::ReadResult::Data) {
        events.clear();
        dec.feed(buf, got, events);
        for (const DecodeEvent& e : events) {
          if (e.ok)
            onFrame(e.frame);
          else
            onDamage(e);
        }
      }
      checkStalls();
      bool resume = false;
      {
        std::lock_guard<std::mutex> lock(mu);
        std::swap(resume, resumeLater);
      }
      if (resume) sendStart();
    }
  }

  void heartLoop() {
    const auto period = std::chrono::duration_cast<Clock::duration>(
        std::chrono::duration<double>(opt.heartbeat_period_s));
    std::unique_lock<std::mutex> lock(heart_mu);
    while (!quit) {
      lock.unlock();
      bool up;
      {
        std::lock_guard<std::mutex> l(mu);
        up = connected;
      }
      if (up) send(MessageType::Heartbeat, {});
      lock.lock();
      heart_cv.wait_for(lock, period, [&] { return quit.load(); });
    }
  }

  void shutdown() noexcept {
    quit = true;
    {
      std::lock_guard<std::mutex> lock(heart_mu);
      heart_cv.notify_all();
    }
    cv.notify_all();
    if (reader.joinable()) reader.join();
    if (heart.joinable()) heart.join();
  }
};

SerialRobot::SerialRobot(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

std::unique_ptr<SerialRobot> SerialRobot::open(const std::string& device_path,
                                               const SerialRobotOptions& options) {
  if (!(options.hello_timeout_s > 0) || !(options.heartbeat_period_s > 0) ||
      !(options.stall_timeout_s > 0) || !(options.command_timeout_s > 0) ||
      !(options.reconnect_period_s > 0) || !(options.reconnect_give_up_s >= 0))
    throw InputError(device_path,
                     "serial robot options: every timeout and period must be positive");
  if ((options.R_camera_board * options.R_camera_board.transpose() - Eigen::Matrix3d::Identity())
          .norm() > 1e-6)
    throw InputError(device_path, "serial robot options: R_camera_board is not a rotation");
  auto impl = std::make_unique<Impl>();
  impl->path = device_path;
  impl->opt = options;
  impl->port = SerialPort(device_path, options.baud);
  const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                           std::chrono::duration<double>(options.hello_timeout_s));
  const std::optional<HelloAt> h = awaitHello(
      impl->port, impl->dec, deadline,
      impl->tx_seq[static_cast<std::uint8_t>(MessageType::HelloRequest)], impl->write_mu);
  if (!h) {
    std::ostringstream why;
    why << "no answer from the board within " << options.hello_timeout_s
        << " s (not a headscan board, the wrong port, or no firmware flashed; docs/hardware.md)";
    throw InputError(device_path, why.str());
  }
  if (h->hello.protocol_version != kProtocolVersion)
    throw InputError(device_path, versionMismatch(h->hello.protocol_version));
  if (const std::string why = checkHello(h->hello); !why.empty())
    throw InputError(device_path, why);
  impl->adoptBoot(h->hello, h->t_us, true);
  impl->connected = true;
  impl->stats.connected = true;
  Impl* p = impl.get();
  impl->reader = std::thread([p] { p->readerLoop(); });
  impl->heart = std::thread([p] { p->heartLoop(); });
  return std::unique_ptr<SerialRobot>(new SerialRobot(std::move(impl)));
}

SerialRobot::~SerialRobot() {
  if (!impl_) return;
  bool was_streaming;
  {
    std::lock_guard<std::mutex> lock(impl_->mu);
    was_streaming = impl_->streaming;
  }
  // The emergency stop first, so the wheels halt even if the orderly stop is
  // lost; then the Stop that ends the streams.
  if (was_streaming) emergencyStop();
  impl_->send(MessageType::Stop, {});
  impl_->shutdown();
}

std::string SerialRobot::describe() const {
  std::lock_guard<std::mutex> lock(impl_->mu);
  const Hello& h = impl_->hello;
  std::ostringstream s;
  s << "headscan board " << h.boardId() << " on " << impl_->path << ", protocol "
    << int(h.protocol_version) << ", firmware " << int(h.firmware_major) << "."
    << int(h.firmware_minor);
  if (!impl_->connected) s << " (disconnected)";
  return s.str();
}

nlohmann::json SerialRobot::robotJson() const {
  std::lock_guard<std::mutex> lock(impl_->mu);
  const Hello& h = impl_->hello;
  WheelGeometry g;
  g.wheel_radius_m = h.wheel_radius_um * 1e-6;
  g.track_m = h.track_um * 1e-6;
  g.ticks_per_rev = h.ticks_per_rev;
  nlohmann::json j = toJson(g);
  j["model"] =
      "two-wheel differential drive, PID wheel speed loop (Arduino board " + h.boardId() + ")";
  // Before the first start the circle is the one of the paper's speeds.
  const bool started = impl_->left_rpm != 0 || impl_->right_rpm != 0;
  const double l = started ? impl_->left_rpm : 13.0, r = started ? impl_->right_rpm : 16.0;
  j["left_rpm"] = l;
  j["right_rpm"] = r;
  const double R = circleRadius(g, l, r);
  if (std::isfinite(R) && R > 0) j["circle_radius_m"] = R;
  j["start_angle_rad"] = -M_PI / 2;
  // Default mount: the camera level at 1 m above the axle midpoint, looking
  // left (+y of the base, towards the circle's centre). A recorder that
  // knows the tripod overrides it.
  j["sensor_height_m"] = 1.0;
  j["T_base_camera"] = {{1, 0, 0, 0}, {0, 0, 1, 0}, {0, -1, 0, 1.0}, {0, 0, 0, 1}};
  j["base_frame"] = "x forward, y left, z up; origin at the axle midpoint on the floor";
  for (const auto& [k, v] : impl_->opt.robot_overrides.items())
    j[k] = v;
  return j;
}

nlohmann::json SerialRobot::sensorJson() const {
  std::lock_guard<std::mutex> lock(impl_->mu);
  const Hello& h = impl_->hello;
  nlohmann::json R = nlohmann::json::array();
  for (int r = 0; r < 3; ++r)
    R.push_back({impl_->opt.R_camera_board(r, 0), impl_->opt.R_camera_board(r, 1),
                 impl_->opt.R_camera_board(r, 2)});
  return {
      {"imu",
       {{"model", "composite: gyroscope (L3G4200D), accelerometer (ADXL345), compass (HMC5883L)"},
        {"rate_hz", h.imu_rate_hz},
        {"frame", "camera frame (x right, y down, z forward)"},
        {"R_camera_board", R},
        {"gyro", {{"scale_radps_per_lsb", h.gyro_scale}}},
        {"accel", {{"scale_mps2_per_lsb", h.accel_scale}}},
        {"mag", {{"scale_ut_per_lsb", h.mag_scale}}}}},
      {"odometry",
       {{"rate_hz", h.odometry_rate_hz}, {"ticks", "cumulative encoder pulses of each wheel"}}},
      {"board",
       {{"id", h.boardId()},
        {"device", impl_->path},
        {"protocol_version", h.protocol_version},
        {"firmware", std::to_string(h.firmware_major) + "." + std::to_string(h.firmware_minor)},
        {"watchdog_ms", h.watchdog_ms}}}};
}

void SerialRobot::start(double left_rpm, double right_rpm) {
  const Speeds sp{centiRpm(impl_->path, "left", left_rpm),
                  centiRpm(impl_->path, "right", right_rpm)};
  {
    std::lock_guard<std::mutex> lock(impl_->mu);
    if (!impl_->connected) throw InputError(impl_->path, "cannot start: the board is disconnected");
    impl_->left_rpm = left_rpm;
    impl_->right_rpm = right_rpm;
    // Stall timers start now: the streams begin with this command.
    impl_->imu.last_host = impl_->odo.last_host = Clock::now();
    impl_->streaming = true;
  }
  const auto r = impl_->command(MessageType::Start, encode(sp));
  if (r == AckResult::Ok) return;
  {
    std::lock_guard<std::mutex> lock(impl_->mu);
    impl_->streaming = false;
  }
  impl_->send(MessageType::EmergencyStop, {});  // whatever state it is in, it must not drive
  if (!r) throw InputError(impl_->path, "the board did not acknowledge the start command");
  throw InputError(impl_->path, *r == AckResult::BadPayload ? "the board refused the wheel speeds"
                                                            : "the board refused to start");
}

void SerialRobot::setSpeeds(double left_rpm, double right_rpm) {
  const Speeds sp{centiRpm(impl_->path, "left", left_rpm),
                  centiRpm(impl_->path, "right", right_rpm)};
  const auto r = impl_->command(MessageType::SetSpeeds, encode(sp));
  if (r != AckResult::Ok)
    throw InputError(impl_->path, r ? "the board refused the wheel speeds"
                                    : "the board did not acknowledge the new wheel speeds");
  std::lock_guard<std::mutex> lock(impl_->mu);
  impl_->left_rpm = left_rpm;
  impl_->right_rpm = right_rpm;
}

void SerialRobot::stop() {
  impl_->command(MessageType::Stop, {});  // the board's watchdog stops it if this is lost
  std::lock_guard<std::mutex> lock(impl_->mu);
  impl_->streaming = false;
  impl_->closeOpenGaps();
}

void SerialRobot::emergencyStop() noexcept {
  // Sent three times without waiting: one lost frame must not keep the wheels
  // turning, and the board ignores the repeats.
  for (int i = 0; i < 3; ++i)
    impl_->send(MessageType::EmergencyStop, {});
  std::lock_guard<std::mutex> lock(impl_->mu);
  impl_->streaming = false;
}

RobotSamples SerialRobot::poll() {
  std::lock_guard<std::mutex> lock(impl_->mu);
  RobotSamples out;
  std::swap(out, impl_->pending);
  return out;
}

double SerialRobot::boardTimeNow() const {
  std::lock_guard<std::mutex> lock(impl_->mu);
  const double host = secondsSince(impl_->t_open, Clock::now());
  if (!impl_->host_minus_board) return impl_->last_board_us * 1e-6;
  return host - *impl_->host_minus_board;
}

SerialLinkStats SerialRobot::stats() const {
  std::lock_guard<std::mutex> lock(impl_->mu);
  return impl_->stats;
}

nlohmann::json SerialRobot::status() {
  std::uint64_t before;
  {
    std::lock_guard<std::mutex> lock(impl_->mu);
    before = impl_->status_count;
  }
  impl_->send(MessageType::StatusRequest, {});
  std::unique_lock<std::mutex> lock(impl_->mu);
  const auto deadline =
      Clock::now() + std::chrono::duration_cast<Clock::duration>(
                         std::chrono::duration<double>(impl_->opt.command_timeout_s * 3));
  if (!impl_->cv.wait_until(lock, deadline, [&] { return impl_->status_count > before; }))
    throw InputError(impl_->path, "the board did not answer the status request");
  const Status& s = *impl_->status;
  static const char* states[] = {"idle", "running", "emergency-stopped", "watchdog-stopped"};
  nlohmann::json faults = nlohmann::json::array();
  if (s.faults & kFaultWatchdog) faults.push_back("watchdog");
  if (s.faults & kFaultEStop) faults.push_back("emergency-stop");
  if (s.faults & kFaultImu) faults.push_back("imu");
  if (s.faults & kFaultMotorStall) faults.push_back("motor-stall");
  if (s.faults & kFaultRxError) faults.push_back("rx-error");
  return {{"state", states[static_cast<int>(s.state)]},
          {"faults", faults},
          {"target_rpm", {s.target_left_crpm / 100.0, s.target_right_crpm / 100.0}},
          {"measured_rpm", {s.measured_left_crpm / 100.0, s.measured_right_crpm / 100.0}},
          {"pwm", {s.pwm_left, s.pwm_right}},
          {"rx_errors", s.rx_errors}};
}

std::unique_ptr<RobotSource> openSerialRobot(const std::string& device_path,
                                             const SerialRobotOptions& options) {
  return SerialRobot::open(device_path, options);
}

std::vector<std::string> findArduinoPorts() {
  return findArduinoPorts("/dev", "/sys/class/tty");
}

std::vector<std::string> findArduinoPorts(const std::filesystem::path& dev_dir,
                                          const std::filesystem::path& sys_class_tty) {
  namespace fs = std::filesystem;
  std::vector<std::string> out;
  try {
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(dev_dir, ec)) {
      const std::string name = entry.path().filename().string();
      if (name.rfind("ttyACM", 0) != 0 && name.rfind("ttyUSB", 0) != 0) continue;
      // /sys/class/tty/<name>/device is the USB interface; idVendor sits on
      // the USB device above it (one level for ACM, two for some adapters).
      std::string vid;
      const fs::path dev = sys_class_tty / name / "device";
      for (const fs::path& up : {dev / ".." / "idVendor", dev / ".." / ".." / "idVendor"}) {
        std::ifstream f(up);
        if (f >> vid) break;
      }
      static const char* known[] = {"2341", "2a03", "1a86", "0403"};
      bool keep = vid.empty();  // unreadable: still a candidate
      for (const char* k : known)
        keep = keep || vid == k;
      if (keep) out.push_back(entry.path().string());
    }
  } catch (...) {
    // Listing devices is a best effort: a hint for the user, never a failure.
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace headscan
