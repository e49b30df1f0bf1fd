// The Kinect v2 through libfreenect2 (compiled only when CMake found it:
// HEADSCAN_HAVE_FREENECT2). libfreenect2's API: Freenect2::enumerateDevices,
// openDevice(serial) with the default packet pipeline, a
// SyncMultiFrameListener on the IR/depth stream, startStreams(false, true);
// depth frames are 512 x 424 float millimetres with a 32-bit timestamp in
// units of 0.1 ms. Registration::undistortDepth removes the lens distortion
// so the frame matches the pinhole IrCameraParams (fx, fy, cx, cy).

#include <libfreenect2/frame_listener_impl.h>
#include <libfreenect2/logger.h>
#include <libfreenect2/registration.h>
#include <libfreenect2/libfreenect2.hpp>

#include <cmath>
#include <memory>
#include <mutex>
#include <string>

#include "devices/cameras/cameras.h"
#include "devices/cameras/depth_conversion.h"
#include "engine/core/error.h"

namespace headscan::cameras {

namespace {

/// libfreenect2 logs every USB transfer at Info; keep its warnings only.
void quietLoggerOnce() {
  static std::once_flag once;
  std::call_once(once, [] {
    libfreenect2::setGlobalLogger(libfreenect2::createConsoleLogger(libfreenect2::Logger::Warning));
  });
}

constexpr double kTickSeconds = 1e-4;  // Frame::timestamp: 0.1 ms

class Kinect2Source final : public DepthSource {
 public:
  explicit Kinect2Source(const CameraOptions& options)
      : listener_(libfreenect2::Frame::Depth), timeout_s_(options.frame_timeout_s) {
    quietLoggerOnce();
    if (context_.enumerateDevices() == 0)
      throw InputError(std::string("kinect2"),
                       "no Kinect v2 is attached (it needs a USB 3 port and its own power "
                       "supply); `headscan devices` lists what is on the USB bus");
    serial_ = options.device.empty() ? context_.getDefaultDeviceSerialNumber() : options.device;
    name_ = "kinect2 " + serial_;
    device_ = context_.openDevice(serial_);
    if (!device_)
      throw InputError(name_,
                       "cannot open the device (in use by another program, or no "
                       "permission: install libfreenect2's udev rule)");
    device_->setIrAndDepthFrameListener(&listener_);
    if (!device_->startStreams(false, true)) {
      close();
      throw InputError(name_, "cannot start the depth stream");
    }
    const libfreenect2::Freenect2Device::IrCameraParams ir = device_->getIrCameraParams();
    intrinsics_ = CameraIntrinsics::kinectV2();
    intrinsics_.fx = ir.fx;
    intrinsics_.fy = ir.fy;
    intrinsics_.cx = ir.cx;
    intrinsics_.cy = ir.cy;
    if (const std::string why = intrinsics_.validate(); !why.empty()) {
      close();
      throw InputError(name_, "the device reports unusable intrinsics: " + why);
    }
    registration_ = std::make_unique<libfreenect2::Registration>(device_->getIrCameraParams(),
                                                                 device_->getColorCameraParams());
    firmware_ = device_->getFirmwareVersion();
  }

  ~Kinect2Source() override { close(); }

  CameraIntrinsics intrinsics() const override { return intrinsics_; }
  std::string serial() const override { return serial_; }
  double frameRate() const override { return 30.0; }
  double unitsPerMetre() const override { return 1000.0; }

  std::optional<DepthFrame> next() override {
    libfreenect2::FrameMap frames;
    const int timeoutMs = static_cast<int>(std::lround(timeout_s_ * 1000.0));
    if (!listener_.waitForNewFrame(frames, timeoutMs))
      throw InputError(name_, "no depth frame for " + std::to_string(timeoutMs) +
                                  " ms (camera unplugged or stalled)");
    libfreenect2::Frame* depth = frames[libfreenect2::Frame::Depth];
    DepthFrame f;
    try {
      if (!depth || depth->width != 512 || depth->height != 424 || depth->bytes_per_pixel != 4)
        throw InputError(name_, "depth frame is not 512 x 424 float");
      registration_->undistortDepth(depth, &undistorted_);
      f.index = count_++;
      f.t = static_cast<double>(ticks_.unwrap(depth->timestamp)) * kTickSeconds;
      f.depth = depthFromFloatMillimetres(
          reinterpret_cast<const float*>(undistorted_.data), static_cast<int>(undistorted_.width),
          static_cast<int>(undistorted_.height), intrinsics_, name_.c_str());
    } catch (...) {
      listener_.release(frames);
      throw;
    }
    listener_.release(frames);
    return f;
  }

 private:
  void close() {
    if (!device_) return;
    device_->stop();
    device_->close();
    delete device_;  // libfreenect2 hands out the device as a raw owning pointer
    device_ = nullptr;
  }

  libfreenect2::Freenect2 context_;
  libfreenect2::SyncMultiFrameListener listener_;
  libfreenect2::Freenect2Device* device_ = nullptr;
  std::unique_ptr<libfreenect2::Registration> registration_;
  libfreenect2::Frame undistorted_{512, 424, 4};
  TickUnwrapper ticks_;
  std::string serial_, name_ = "kinect2", firmware_;
  CameraIntrinsics intrinsics_;
  double timeout_s_ = 2.0;
  int count_ = 0;
};

}  // namespace

bool kinect2SupportBuiltIn() {
  return true;
}

CameraListing listKinect2Cameras() noexcept {
  CameraListing l;
  l.driver = "kinect2";
  try {
    quietLoggerOnce();
    libfreenect2::Freenect2 context;
    const int n = context.enumerateDevices();
    for (int i = 0; i < n; ++i) {
      CameraInfo c;
      c.driver = "kinect2";
      c.name = "Kinect v2";
      c.serial = context.getDeviceSerialNumber(i);
      c.id = c.serial;
      c.usb_vendor = libfreenect2::Freenect2Device::VendorId;
      l.cameras.push_back(std::move(c));
    }
  } catch (const std::exception& e) {
    l.error = std::string("libfreenect2 enumeration failed: ") + e.what();
  }
  return l;
}

std::unique_ptr<DepthSource> openKinect2(const CameraOptions& options) {
  if (!(options.frame_timeout_s > 0))
    throw InputError(std::string("kinect2"), "frame timeout must be positive");
  return std::make_unique<Kinect2Source>(options);
}

}  // namespace headscan::cameras
