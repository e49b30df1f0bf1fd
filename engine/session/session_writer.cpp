// SessionWriter: records a session as it goes (docs/session-format.md,
// "Crash safety"). Frames are durable when addFrame returns; samples are
// buffered and written by a flusher thread at least every second.

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <cstring>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "engine/core/error.h"
#include "engine/io/png16.h"
#include "engine/session/session_internal.h"

namespace headscan {

using session_detail::formatDouble;

namespace {

constexpr auto kFlushInterval = std::chrono::milliseconds(1000);

int openAppend(const std::filesystem::path& file) {
  const int fd = ::open(file.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd < 0) throw InputError(file, std::string("cannot create: ") + std::strerror(errno));
  return fd;
}

/// Writes all of `text` (one write call when the kernel takes it, which it
/// does for lines: an O_APPEND write of a line is never interleaved).
void writeAll(int fd, std::string_view text, const std::filesystem::path& file) {
  while (!text.empty()) {
    const ssize_t n = ::write(fd, text.data(), text.size());
    if (n < 0) {
      if (errno == EINTR) continue;
      throw InputError(file, std::string("cannot write: ") + std::strerror(errno));
    }
    text.remove_prefix(static_cast<std::size_t>(n));
  }
}

void syncData(int fd, const std::filesystem::path& file) {
  if (::fdatasync(fd) != 0)
    throw InputError(file, std::string("cannot sync: ") + std::strerror(errno));
}

int createWithHeader(const std::filesystem::path& file, const std::string& header) {
  const int fd = openAppend(file);
  writeAll(fd, header, file);
  syncData(fd, file);
  return fd;
}

bool finite3(const Eigen::Vector3d& v) {
  return v.allFinite();
}

}  // namespace

struct SessionWriter::Impl {
  std::filesystem::path dir;
  std::filesystem::path manifestFile, framesFile, imuFile, odometryFile, gtFile, gapsFile;

  std::mutex manifestMutex;
  SessionManifest manifest;

  std::mutex frameMutex;
  int framesFd = -1;
  int frames = 0;
  Gray16Image pngBuffer;

  // Samples: appended to buffers by callers, written out by flushSamples.
  std::mutex bufferMutex;
  std::string imuBuf, odoBuf, gtBuf, gapBuf;
  std::string flushError;  // set by the flusher thread, thrown at the next call

  std::mutex flushMutex;  // serialises writes of the sample files
  int imuFd = -1, odoFd = -1, gtFd = -1, gapFd = -1;

  std::mutex threadMutex;
  std::condition_variable wake;
  bool stopping = false;
  std::thread flusher;
  bool closed = false;

  void throwIfFailed() {
    std::lock_guard lock(bufferMutex);
    if (!flushError.empty()) throw InputError(dir, "writing samples failed: " + flushError);
  }
  void requireOpen(const char* what) const {
    if (closed) throw std::logic_error(std::string("SessionWriter::") + what + " after close()");
  }

  void flushSamples(bool sync) {
    std::lock_guard io(flushMutex);
    std::string imu, odo, gt, gap;
    {
      std::lock_guard lock(bufferMutex);
      imu.swap(imuBuf);
      odo.swap(odoBuf);
      gt.swap(gtBuf);
      gap.swap(gapBuf);
    }
    if (!imu.empty()) writeAll(imuFd, imu, imuFile);
    if (!odo.empty()) writeAll(odoFd, odo, odometryFile);
    if (!gt.empty()) {
      if (gtFd < 0) {
        std::filesystem::create_directories(gtFile.parent_path());
        gtFd = createWithHeader(gtFile, "# frame tx ty tz qx qy qz qw (T_world_camera, metres)\n");
        session_detail::fsyncDirectory(gtFile.parent_path());
        session_detail::fsyncDirectory(dir);
      }
      writeAll(gtFd, gt, gtFile);
    }
    if (!gap.empty()) {
      if (gapFd < 0) {
        gapFd = createWithHeader(gapsFile, "stream,t_start_s,t_end_s,reason\n");
        session_detail::fsyncDirectory(dir);
      }
      writeAll(gapFd, gap, gapsFile);
    }
    if (sync) {
      if (!imu.empty()) syncData(imuFd, imuFile);
      if (!odo.empty()) syncData(odoFd, odometryFile);
      if (!gt.empty()) syncData(gtFd, gtFile);
      if (!gap.empty()) syncData(gapFd, gapsFile);
    }
  }

  void flusherLoop() {
    std::unique_lock lock(threadMutex);
    while (!stopping) {
      wake.wait_for(lock, kFlushInterval, [this] { return stopping; });
      if (stopping) break;
      lock.unlock();
      try {
        flushSamples(true);
      } catch (const std::exception& e) {
        std::lock_guard b(bufferMutex);
        if (flushError.empty()) flushError = e.what();
      }
      lock.lock();
    }
  }

  void stopFlusher() {
    {
      std::lock_guard lock(threadMutex);
      stopping = true;
    }
    wake.notify_all();
    if (flusher.joinable()) flusher.join();
  }

  void closeFds() {
    for (int* fd : {&framesFd, &imuFd, &odoFd, &gtFd, &gapFd}) {
      if (*fd >= 0) ::close(*fd);
      *fd = -1;
    }
  }
};

SessionWriter::SessionWriter(const std::filesystem::path& dir, SessionManifest manifest)
    : impl_(std::make_unique<Impl>()) {
  Impl& s = *impl_;
  s.dir = dir;
  s.manifestFile = dir / "manifest.json";
  s.framesFile = dir / "frames.csv";
  s.imuFile = dir / "imu.csv";
  s.odometryFile = dir / "odometry.csv";
  s.gtFile = dir / "groundtruth" / "poses.txt";
  s.gapsFile = dir / "gaps.csv";

  manifest.format_version = kSessionFormatVersion;
  manifest.complete = false;
  // The reader's checks, applied before anything is written, so a session
  // this writer makes always opens.
  SessionManifest::fromJson(manifest.toJson(), s.manifestFile.string());
  s.manifest = manifest;

  std::error_code ec;
  const auto status = std::filesystem::status(dir, ec);
  if (std::filesystem::exists(status)) {
    if (!std::filesystem::is_directory(status))
      throw InputError(
          dir, "exists and is not a directory; a new session needs an empty or new directory");
    if (!std::filesystem::is_empty(dir, ec))
      throw InputError(dir, "is not empty; a new session needs an empty or new directory");
  }
  std::filesystem::create_directories(dir / "depth", ec);
  if (ec) throw InputError(dir, "cannot create the session directory: " + ec.message());

  try {
    // The index and sample files exist before the manifest, so a directory
    // with a manifest always has them.
    s.framesFd = createWithHeader(s.framesFile, "index,timestamp_s,file\n");
    s.imuFd = createWithHeader(s.imuFile, "t,gx,gy,gz,ax,ay,az,mx,my,mz\n");
    s.odoFd = createWithHeader(s.odometryFile, "t,left_ticks,right_ticks\n");
    session_detail::writeManifestFile(s.manifestFile, s.manifest);
    session_detail::fsyncDirectory(dir);
    if (!dir.parent_path().empty()) session_detail::fsyncDirectory(dir.parent_path());
  } catch (...) {
    s.closeFds();
    s.closed = true;
    throw;
  }
  s.flusher = std::thread([&s] { s.flusherLoop(); });
}

SessionWriter::~SessionWriter() {
  try {
    close();
  } catch (...) {
    // A destructor must not throw; what was acknowledged is on disk already.
  }
  impl_->stopFlusher();
  impl_->closeFds();
}

int SessionWriter::addFrame(double t, const DepthImage& depth) {
  Impl& s = *impl_;
  s.requireOpen("addFrame");
  s.throwIfFailed();
  if (!std::isfinite(t)) throw InputError(s.framesFile, "frame timestamp is not finite");
  const CameraIntrinsics& in = manifest().intrinsics;
  if (depth.width() != in.width || depth.height() != in.height)
    throw InputError(s.dir, "frame is " + std::to_string(depth.width()) + " x " +
                                std::to_string(depth.height()) + ", the session's intrinsics say " +
                                std::to_string(in.width) + " x " + std::to_string(in.height));
  if (depth.data.size() != static_cast<std::size_t>(in.width) * in.height)
    throw InputError(s.dir, "frame has " + std::to_string(depth.data.size()) +
                                " pixels, expected " +
                                std::to_string(static_cast<std::size_t>(in.width) * in.height));
  const double units = manifest().depth_units_per_metre;
  if (std::abs(depth.units_per_metre - units) > 1e-9 * units)
    throw InputError(s.dir, "frame has " + formatDouble(depth.units_per_metre) +
                                " depth units per metre, the session " + formatDouble(units));

  std::lock_guard lock(s.frameMutex);
  const int index = s.frames;
  char name[32];
  std::snprintf(name, sizeof name, "depth/%06d.png", index);
  // Reused between frames: a fresh 400 KiB buffer per frame costs page faults.
  Gray16Image& image = s.pngBuffer;
  image.width = depth.width();
  image.height = depth.height();
  image.pixels.assign(depth.data.begin(), depth.data.end());
  // Temporary file, fsync, rename, fsync of depth/ (writePng16, durable);
  // only then the index line that acknowledges the frame.
  writePng16(s.dir / name, image, true);
  const std::string line = std::to_string(index) + "," + formatDouble(t) + "," + name + "\n";
  writeAll(s.framesFd, line, s.framesFile);
  syncData(s.framesFd, s.framesFile);
  s.frames = index + 1;
  return index;
}

void SessionWriter::addImu(const ImuSample& sample) {
  Impl& s = *impl_;
  s.requireOpen("addImu");
  s.throwIfFailed();
  if (!std::isfinite(sample.t) || !finite3(sample.gyro) || !finite3(sample.accel) ||
      !finite3(sample.mag))
    throw InputError(s.imuFile,
                     "IMU sample at t = " + formatDouble(sample.t) + " s has a non-finite value");
  std::string line = formatDouble(sample.t);
  for (const Eigen::Vector3d* v : {&sample.gyro, &sample.accel, &sample.mag}) {
    for (int k = 0; k < 3; ++k) {
      line += ',';
      line += formatDouble((*v)[k]);
    }
  }
  line += '\n';
  std::lock_guard lock(s.bufferMutex);
  s.imuBuf += line;
}

void SessionWriter::addOdometry(const OdometrySample& sample) {
  Impl& s = *impl_;
  s.requireOpen("addOdometry");
  s.throwIfFailed();
  if (!std::isfinite(sample.t))
    throw InputError(s.odometryFile, "odometry sample timestamp is not finite");
  const std::string line = formatDouble(sample.t) + "," + std::to_string(sample.left_ticks) + "," +
                           std::to_string(sample.right_ticks) + "\n";
  std::lock_guard lock(s.bufferMutex);
  s.odoBuf += line;
}

void SessionWriter::addGap(const GapRecord& gap) {
  Impl& s = *impl_;
  s.requireOpen("addGap");
  s.throwIfFailed();
  if (!session_detail::isGapStreamName(gap.stream))
    throw InputError(s.gapsFile, "gap stream name '" + gap.stream +
                                     "' must be letters, digits, '_' or '-' (e.g. imu)");
  if (!std::isfinite(gap.t_start) || !std::isfinite(gap.t_end))
    throw InputError(s.gapsFile, "gap of stream " + gap.stream + " has a non-finite time");
  if (gap.t_end < gap.t_start)
    throw InputError(s.gapsFile, "gap of stream " + gap.stream + " ends (" +
                                     formatDouble(gap.t_end) + " s) before it starts (" +
                                     formatDouble(gap.t_start) + " s)");
  // The reason is the last column and may hold commas; a newline would split the record.
  std::string reason = gap.reason;
  for (char& c : reason) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  const std::string line = gap.stream + "," + formatDouble(gap.t_start) + "," +
                           formatDouble(gap.t_end) + "," + reason + "\n";
  std::lock_guard lock(s.bufferMutex);
  s.gapBuf += line;
}

void SessionWriter::addGroundTruthPose(int frame, const Pose& T_world_camera) {
  Impl& s = *impl_;
  s.requireOpen("addGroundTruthPose");
  s.throwIfFailed();
  if (frame < 0)
    throw InputError(s.gtFile, "frame index " + std::to_string(frame) + " is negative");
  if (!T_world_camera.matrix().allFinite())
    throw InputError(s.gtFile, "pose of frame " + std::to_string(frame) + " is not finite");
  const std::string line =
      std::to_string(frame) + " " + session_detail::formatPoseTum(T_world_camera) + "\n";
  std::lock_guard lock(s.bufferMutex);
  s.gtBuf += line;
}

void SessionWriter::updateManifest(const SessionManifest& manifest) {
  Impl& s = *impl_;
  s.requireOpen("updateManifest");
  SessionManifest m = manifest;
  m.format_version = kSessionFormatVersion;
  m.complete = false;
  SessionManifest::fromJson(m.toJson(), s.manifestFile.string());
  std::lock_guard lock(s.manifestMutex);
  {
    std::lock_guard frames(s.frameMutex);
    if (s.frames > 0 && (m.intrinsics.width != s.manifest.intrinsics.width ||
                         m.intrinsics.height != s.manifest.intrinsics.height ||
                         m.depth_units_per_metre != s.manifest.depth_units_per_metre))
      throw InputError(s.manifestFile,
                       "image size and depth units cannot change once frames are recorded");
  }
  session_detail::writeManifestFile(s.manifestFile, m);
  s.manifest = m;
}

const SessionManifest& SessionWriter::manifest() const {
  std::lock_guard lock(impl_->manifestMutex);
  return impl_->manifest;
}

void SessionWriter::flush() {
  Impl& s = *impl_;
  s.requireOpen("flush");
  s.throwIfFailed();
  s.flushSamples(true);
}

void SessionWriter::close() {
  Impl& s = *impl_;
  if (s.closed) return;
  s.closed = true;
  s.stopFlusher();
  s.flushSamples(true);
  s.throwIfFailed();
  {
    std::lock_guard lock(s.manifestMutex);
    s.manifest.complete = true;
    session_detail::writeManifestFile(s.manifestFile, s.manifest);
  }
  s.closeFds();
}

const std::filesystem::path& SessionWriter::directory() const {
  return impl_->dir;
}

int SessionWriter::frameCount() const {
  std::lock_guard lock(impl_->frameMutex);
  return impl_->frames;
}

}  // namespace headscan
