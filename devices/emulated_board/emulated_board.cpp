#include "devices/emulated_board/emulated_board.h"

#include <fcntl.h>
#include <poll.h>
#include <pty.h>
#include <termios.h>
#include <unistd.h>

#include <Eigen/Geometry>
#include <atomic>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <random>
#include <thread>

#include "devices/arduino/protocol.h"
#include "engine/core/error.h"

namespace headscan::emulated {

using namespace arduino;
using Clock = std::chrono::steady_clock;

namespace {

// The firmware's sensor settings (devices/firmware, docs/hardware.md):
// L3G4200D at +-250 deg/s, 8.75 mdeg/s per LSB; ADXL345 full resolution,
// 3.9 mg per LSB; HMC5883L at gain 1090 LSB per gauss (1 G = 100 uT).
const float kGyroScale = static_cast<float>(8.75e-3 * M_PI / 180.0);
const float kAccelScale = static_cast<float>(3.9e-3 * 9.80665);
const float kMagScale = static_cast<float>(100.0 / 1090.0);

std::int16_t quantise(double v, float scale) {
  const double c = std::round(v / static_cast<double>(scale));
  return static_cast<std::int16_t>(std::clamp(c, -32768.0, 32767.0));
}

}  // namespace

struct EmulatedBoard::Impl {
  EmulatedBoardOptions opt;
  Pose mount = Pose::Identity();
  std::mt19937_64 rng;

  mutable std::mutex mu;
  int master = -1, slave = -1;
  std::string slave_path;
  int connections = 0;
  // faults
  int corrupt_left = 0, drop_left = 0;
  Clock::time_point stall_until{}, plug_in_at{};
  bool unplugged = false;
  int protocol_version = 1;
  // board
  Clock::time_point boot{};
  std::uint32_t boot_id = 0;
  std::uint16_t seq[256] = {};
  BoardState state = BoardState::Idle;
  std::uint8_t faults = 0;
  bool streaming = false;
  bool driving = false;
  Clock::time_point last_host{};
  bool heard_host = false;
  std::uint64_t rx[256] = {};
  std::uint64_t rx_errors = 0;
  Decoder dec;
  // motion
  std::optional<sim::RobotTrajectory> run;
  std::vector<ImuSample> run_imu;
  std::int16_t run_left_crpm = 0, run_right_crpm = 0;
  double run_tau = 0;   // seconds of the run already driven
  double drive_t0 = 0;  // board seconds when run time 0 would have been
  std::size_t next_imu = 0, next_odo = 0;
  std::int64_t tick_base_l = 0, tick_base_r = 0, ticks_l = 0, ticks_r = 0;
  double next_still_imu = 0, next_still_odo = 0;  // board seconds
  Eigen::Matrix3d R_world_cam_still = Eigen::Matrix3d::Identity();
  // record
  std::vector<MotorHalt> halts;
  std::vector<SentImu> sent_imu;
  std::vector<SentOdometry> sent_odo;

  std::atomic<bool> quit{false};
  std::thread thread;

  double boardNow() const { return std::chrono::duration<double>(Clock::now() - boot).count(); }
  std::uint32_t boardUs(double t) const {
    return static_cast<std::uint32_t>(static_cast<std::uint64_t>(std::llround(t * 1e6)));
  }

  void plugIn() {  // mu held
    int m = -1, s = -1;
    char name[256] = {};
    if (::openpty(&m, &s, name, nullptr, nullptr) != 0)
      throw InputError(std::string("emulated board"),
                       std::string("cannot open a pseudo-terminal: ") + std::strerror(errno));
    termios tio{};
    ::tcgetattr(s, &tio);
    ::cfmakeraw(&tio);  // no echo, no line editing: bytes pass as they are
    ::tcsetattr(s, TCSANOW, &tio);
    ::fcntl(m, F_SETFL, ::fcntl(m, F_GETFL) | O_NONBLOCK);
    ::fcntl(m, F_SETFD, FD_CLOEXEC);
    ::fcntl(s, F_SETFD, FD_CLOEXEC);
    master = m;
    slave = s;  // held open so that a host closing its end is no hangup for us
    slave_path = name;
    ++connections;
    if (!opt.link_path.empty()) {
      // Replace the link atomically: a host polling the path never sees a
      // link to a pty that is gone.
      const std::string tmp = opt.link_path + ".new";
      std::error_code ec;
      std::filesystem::remove(tmp, ec);
      std::filesystem::create_symlink(slave_path, tmp, ec);
      if (!ec) std::filesystem::rename(tmp, opt.link_path, ec);
      if (ec)
        throw InputError(opt.link_path,
                         "cannot point the link at " + slave_path + ": " + ec.message());
    }
  }

  void unplug() {  // mu held
    if (!opt.link_path.empty()) {
      std::error_code ec;
      std::filesystem::remove(opt.link_path, ec);
    }
    if (master >= 0) ::close(master);
    if (slave >= 0) ::close(slave);
    master = slave = -1;
    dec.reset();
  }

  void reboot() {  // mu held
    boot = Clock::now();
    boot_id = static_cast<std::uint32_t>(rng());
    std::fill(std::begin(seq), std::end(seq), 0);
    state = BoardState::Idle;
    faults = 0;
    streaming = driving = false;
    heard_host = false;
    run.reset();
    run_imu.clear();
    tick_base_l = tick_base_r = ticks_l = ticks_r = 0;
  }

  /// Sends one frame, or loses it to a fault; true when it went out intact.
  bool sendFrame(MessageType type, const std::vector<std::uint8_t>& payload, double t,
                 bool droppable) {
    const std::uint8_t ty = static_cast<std::uint8_t>(type);
    std::vector<std::uint8_t> bytes =
        encodeFrame(ty, seq[ty]++, boardUs(t), payload.data(), payload.size());
    if (master < 0 || Clock::now() < stall_until) return false;
    if (droppable && drop_left > 0) {
      --drop_left;
      return false;
    }
    bool intact = true;
    if (corrupt_left > 0) {
      --corrupt_left;
      const std::size_t at = rng() % bytes.size();
      bytes[at] ^= static_cast<std::uint8_t>(1u << (rng() % 8));
      intact = false;
    }
    // A full buffer (nobody reading) loses the frame, as the board's USB
    // buffer would; a partial write is cut short the same way.
    const ssize_t w = ::write(master, bytes.data(), bytes.size());
    return intact && w == static_cast<ssize_t>(bytes.size());
  }

  void sendStatus(double t) {
    Status s;
    s.state = state;
    s.faults = faults;
    if (driving) {
      s.target_left_crpm = run_left_crpm;
      s.target_right_crpm = run_right_crpm;
      if (run && !run->states().empty()) {
        const double tau = std::clamp(t - drive_t0, 0.0, run->duration());
        const auto& st =
            run->states()[std::min(run->states().size() - 1,
                                   static_cast<std::size_t>(tau * run->params().physics_rate_hz))];
        s.measured_left_crpm =
            static_cast<std::int16_t>(std::lround(st.left_radps * 30 / M_PI * 100));
        s.measured_right_crpm =
            static_cast<std::int16_t>(std::lround(st.right_radps * 30 / M_PI * 100));
      }
    }
    s.rx_errors = static_cast<std::uint16_t>(std::min<std::uint64_t>(rx_errors, 65535));
    sendFrame(MessageType::Status, encode(s), t, false);
  }

  void sendAck(const Frame& f, AckResult r, double t) {
    sendFrame(MessageType::Ack, encode(Ack{f.type, f.seq, r}), t, false);
  }

  void sendHello(double t) {
    Hello h;
    h.protocol_version = static_cast<std::uint8_t>(protocol_version);
    h.firmware_major = 1;
    h.firmware_minor = 0;
    for (std::size_t i = 0; i < h.board_id.size() && i < opt.board_id.size(); ++i)
      h.board_id[i] = opt.board_id[i];
    h.boot_id = boot_id;
    h.imu_rate_hz = static_cast<std::uint16_t>(std::lround(opt.imu.rate_hz));
    h.odometry_rate_hz = static_cast<std::uint16_t>(std::lround(opt.robot.control_rate_hz));
    h.ticks_per_rev = static_cast<std::uint16_t>(opt.robot.wheels.ticks_per_rev);
    h.watchdog_ms = static_cast<std::uint16_t>(std::lround(opt.watchdog_s * 1000));
    h.gyro_scale = kGyroScale;
    h.accel_scale = kAccelScale;
    h.mag_scale = kMagScale;
    h.wheel_radius_um =
        static_cast<std::uint32_t>(std::lround(opt.robot.wheels.wheel_radius_m * 1e6));
    h.track_um = static_cast<std::uint32_t>(std::lround(opt.robot.wheels.track_m * 1e6));
    sendFrame(MessageType::Hello, encode(h), t, false);
  }

  Eigen::Matrix3d camOrientation(double tau) const { return (run->basePose(tau) * mount).linear(); }

  void halt(const std::string& reason, BoardState to, double t) {
    if (driving) {
      run_tau = std::clamp(t - drive_t0, 0.0, run->duration());
      R_world_cam_still = camOrientation(run_tau);
      if (reason != "set-speeds") halts.push_back({Clock::now(), last_host, reason});
    }
    driving = false;
    state = to;
    next_still_imu = next_still_odo = t;
  }

  /// A Start or SetSpeeds: continue the current run at the same speeds, or
  /// simulate a new one (cumulative ticks carry over).
  bool drive(const Speeds& sp, double t) {
    if (!run || sp.left_crpm != run_left_crpm || sp.right_crpm != run_right_crpm) {
      sim::RobotParams p = opt.robot;
      p.left_rpm = sp.left_crpm / 100.0;
      p.right_rpm = sp.right_crpm / 100.0;
      if (!p.validate().empty()) return false;
      tick_base_l = ticks_l;
      tick_base_r = ticks_r;
      run = sim::simulateRobot(p, opt.run_s, opt.seed + static_cast<std::uint64_t>(connections));
      mount = sim::cameraMount(p, opt.sensor_height_m, Eigen::Vector3d(0, 0, opt.sensor_height_m));
      run_imu = sim::simulateImu(opt.imu, *run, mount, opt.seed).samples;
      run_left_crpm = sp.left_crpm;
      run_right_crpm = sp.right_crpm;
      run_tau = 0;
    }
    // Samples of the run are sent from where the run is; earlier ones were
    // (or would have been) sent when the robot drove through them.
    drive_t0 = t - run_tau;
    next_imu = std::lower_bound(run_imu.begin(), run_imu.end(), run_tau,
                                [](const ImuSample& s, double v) { return s.t <= v; }) -
               run_imu.begin();
    const auto& odo = run->odometry();
    next_odo = std::lower_bound(odo.begin(), odo.end(), run_tau,
                                [](const OdometrySample& s, double v) { return s.t <= v; }) -
               odo.begin();
    driving = streaming = true;
    state = BoardState::Running;
    faults &= static_cast<std::uint8_t>(~(kFaultWatchdog | kFaultEStop));
    return true;
  }

  void emitImu(const ImuSample& cam, double t) {
    const Eigen::Matrix3d Rbc = opt.R_camera_board.transpose();
    const Eigen::Vector3d g = Rbc * cam.gyro, a = Rbc * cam.accel, m = Rbc * cam.mag;
    ImuRaw raw;
    for (int i = 0; i < 3; ++i) {
      raw.gyro[i] = quantise(g[i], kGyroScale);
      raw.accel[i] = quantise(a[i], kAccelScale);
      raw.mag[i] = quantise(m[i], kMagScale);
    }
    SentImu rec;
    rec.sample.t = boardUs(t) * 1e-6;
    Eigen::Vector3d G, A, M;
    for (int i = 0; i < 3; ++i) {
      G[i] = raw.gyro[i] * static_cast<double>(kGyroScale);
      A[i] = raw.accel[i] * static_cast<double>(kAccelScale);
      M[i] = raw.mag[i] * static_cast<double>(kMagScale);
    }
    rec.sample.gyro = opt.R_camera_board * G;
    rec.sample.accel = opt.R_camera_board * A;
    rec.sample.mag = opt.R_camera_board * M;
    rec.delivered = sendFrame(MessageType::Imu, encode(raw), t, true);
    sent_imu.push_back(rec);
  }

  void emitOdometry(double t) {
    OdometryRaw raw{static_cast<std::int32_t>(ticks_l), static_cast<std::int32_t>(ticks_r)};
    SentOdometry rec;
    rec.sample.t = boardUs(t) * 1e-6;
    rec.sample.left_ticks = raw.left_ticks;
    rec.sample.right_ticks = raw.right_ticks;
    rec.delivered = sendFrame(MessageType::Odometry, encode(raw), t, true);
    sent_odo.push_back(rec);
  }

  ImuSample stillImu() const {
    ImuSample s;
    const Eigen::Matrix3d Rt = R_world_cam_still.transpose();
    s.accel = Rt * Eigen::Vector3d(0, 0, opt.imu.gravity_mps2);
    s.mag = Rt * opt.imu.mag_field_world_ut + opt.imu.mag_hard_iron_ut;
    return s;
  }

  void stream(double now) {  // mu held
    if (!streaming) return;
    if (driving) {
      if (now - drive_t0 > run->duration()) {
        halt("end-of-run", BoardState::Idle, drive_t0 + run->duration());
        return;
      }
      while (next_imu < run_imu.size() && drive_t0 + run_imu[next_imu].t <= now) {
        emitImu(run_imu[next_imu], drive_t0 + run_imu[next_imu].t);
        ++next_imu;
      }
      const auto& odo = run->odometry();
      while (next_odo < odo.size() && drive_t0 + odo[next_odo].t <= now) {
        ticks_l = tick_base_l + odo[next_odo].left_ticks;
        ticks_r = tick_base_r + odo[next_odo].right_ticks;
        emitOdometry(drive_t0 + odo[next_odo].t);
        ++next_odo;
      }
      return;
    }
    // Standing still: the streams keep their rates.
    const ImuSample still = stillImu();
    while (next_still_imu <= now) {
      emitImu(still, next_still_imu);
      next_still_imu += 1.0 / opt.imu.rate_hz;
    }
    while (next_still_odo <= now) {
      emitOdometry(next_still_odo);
      next_still_odo += 1.0 / opt.robot.control_rate_hz;
    }
  }

  void onHostFrame(const Frame& f, double t) {
    ++rx[f.type];
    last_host = Clock::now();
    heard_host = true;
    switch (static_cast<MessageType>(f.type)) {
      case MessageType::HelloRequest:
        sendHello(t);
        break;
      case MessageType::Start:
      case MessageType::SetSpeeds: {
        const auto sp = decodeSpeeds(f);
        if (!sp) {
          sendAck(f, AckResult::BadPayload, t);
          break;
        }
        if (f.type == static_cast<std::uint8_t>(MessageType::SetSpeeds) && !driving) {
          sendAck(f, AckResult::Refused, t);
          break;
        }
        if (driving) halt("set-speeds", BoardState::Running, t);
        sendAck(f, drive(*sp, t) ? AckResult::Ok : AckResult::BadPayload, t);
        break;
      }
      case MessageType::Stop:
        halt("stop", BoardState::Idle, t);
        streaming = false;
        sendAck(f, AckResult::Ok, t);
        break;
      case MessageType::EmergencyStop:
        if (driving) {
          faults |= kFaultEStop;
          halt("emergency-stop", BoardState::EStopped, t);
          sendStatus(t);
        }
        sendAck(f, AckResult::Ok, t);
        break;
      case MessageType::StatusRequest:
        sendStatus(t);
        break;
      case MessageType::Heartbeat:
        break;
      default:
        sendAck(f, AckResult::Unknown, t);
        break;
    }
  }

  void loop() {
    std::vector<DecodeEvent> events;
    std::uint8_t buf[512];
    while (!quit) {
      {
        std::lock_guard<std::mutex> lock(mu);
        const Clock::time_point wall = Clock::now();
        if (unplugged && wall >= plug_in_at) {
          unplugged = false;
          if (opt.reset_on_reconnect) reboot();
          try {
            plugIn();
          } catch (const InputError&) {
            unplugged = true;  // try again on the next tick
            plug_in_at = wall + std::chrono::milliseconds(10);
          }
        }
        const double now = boardNow();
        if (master >= 0) {
          for (;;) {
            const ssize_t n = ::read(master, buf, sizeof buf);
            if (n <= 0) break;
            events.clear();
            dec.feed(buf, static_cast<std::size_t>(n), events);
            for (const DecodeEvent& e : events) {
              if (e.ok)
                onHostFrame(e.frame, now);
              else if (e.error != DecodeError::Skipped) {
                ++rx_errors;
                faults |= kFaultRxError;
              }
            }
          }
        }
        // The firmware's watchdog: the wheels must not turn unattended.
        if (driving && heard_host &&
            std::chrono::duration<double>(wall - last_host).count() > opt.watchdog_s) {
          faults |= kFaultWatchdog;
          halt("watchdog", BoardState::Watchdog, now);
        }
        stream(now);
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
  }
};

EmulatedBoard::EmulatedBoard(const EmulatedBoardOptions& options)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.opt = options;
  if (!(options.watchdog_s > 0) || options.watchdog_s > 60)
    throw InputError(std::string("emulated board"), "watchdog_s must be in (0, 60]");
  if (!(options.run_s > 0) || options.run_s > 3600)
    throw InputError(std::string("emulated board"), "run_s must be in (0, 3600]");
  if (options.protocol_version < 0 || options.protocol_version > 255)
    throw InputError(std::string("emulated board"), "protocol_version must be in 0..255");
  if (const std::string why = options.robot.wheels.validate(); !why.empty())
    throw InputError(std::string("emulated board robot"), why);
  if (!(options.sensor_height_m > 0.1) || options.sensor_height_m > 3)
    throw InputError(std::string("emulated board"), "sensor_height_m must be in (0.1, 3] m");
  if (const std::string why = options.imu.validate(); !why.empty())
    throw InputError(std::string("emulated board imu"), why);
  if (!(options.imu.rate_hz <= 1000) || !(options.robot.control_rate_hz >= 1))
    throw InputError(std::string("emulated board"), "stream rates must be in [1, 1000] Hz");
  m.protocol_version = options.protocol_version;
  m.rng.seed(options.seed * 0x9E3779B97F4A7C15ULL + 7);
  std::lock_guard<std::mutex> lock(m.mu);
  m.reboot();
  // Before the first Start the board stands at the start pose.
  sim::RobotParams p = options.robot;
  m.mount =
      sim::cameraMount(p, options.sensor_height_m, Eigen::Vector3d(0, 0, options.sensor_height_m));
  m.R_world_cam_still = m.mount.linear();
  m.plugIn();
  m.thread = std::thread([&m] { m.loop(); });
}

EmulatedBoard::~EmulatedBoard() {
  impl_->quit = true;
  if (impl_->thread.joinable()) impl_->thread.join();
  std::lock_guard<std::mutex> lock(impl_->mu);
  impl_->unplug();
}

std::string EmulatedBoard::devicePath() const {
  std::lock_guard<std::mutex> lock(impl_->mu);
  return impl_->opt.link_path.empty() ? impl_->slave_path : impl_->opt.link_path;
}

std::string EmulatedBoard::slavePath() const {
  std::lock_guard<std::mutex> lock(impl_->mu);
  return impl_->slave_path;
}

void EmulatedBoard::corruptFrames(int frames) {
  std::lock_guard<std::mutex> lock(impl_->mu);
  impl_->corrupt_left += std::max(0, frames);
}

void EmulatedBoard::dropFrames(int frames) {
  std::lock_guard<std::mutex> lock(impl_->mu);
  impl_->drop_left += std::max(0, frames);
}

void EmulatedBoard::stall(double seconds) {
  std::lock_guard<std::mutex> lock(impl_->mu);
  impl_->stall_until = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                          std::chrono::duration<double>(std::max(0.0, seconds)));
}

void EmulatedBoard::disconnect(double seconds) {
  std::lock_guard<std::mutex> lock(impl_->mu);
  if (impl_->unplugged) return;
  impl_->unplug();
  impl_->unplugged = true;
  impl_->plug_in_at = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                         std::chrono::duration<double>(std::max(0.0, seconds)));
}

void EmulatedBoard::setProtocolVersion(int version) {
  std::lock_guard<std::mutex> lock(impl_->mu);
  impl_->protocol_version = std::clamp(version, 0, 255);
}

bool EmulatedBoard::motorsRunning() const {
  std::lock_guard<std::mutex> lock(impl_->mu);
  return impl_->driving;
}

std::vector<MotorHalt> EmulatedBoard::halts() const {
  std::lock_guard<std::mutex> lock(impl_->mu);
  return impl_->halts;
}

std::vector<SentImu> EmulatedBoard::sentImu() const {
  std::lock_guard<std::mutex> lock(impl_->mu);
  return impl_->sent_imu;
}

std::vector<SentOdometry> EmulatedBoard::sentOdometry() const {
  std::lock_guard<std::mutex> lock(impl_->mu);
  return impl_->sent_odo;
}

int EmulatedBoard::connections() const {
  std::lock_guard<std::mutex> lock(impl_->mu);
  return impl_->connections;
}

std::uint64_t EmulatedBoard::received(std::uint8_t type) const {
  std::lock_guard<std::mutex> lock(impl_->mu);
  return impl_->rx[type];
}

std::uint64_t EmulatedBoard::rxErrors() const {
  std::lock_guard<std::mutex> lock(impl_->mu);
  return impl_->rx_errors;
}

}  // namespace headscan::emulated
