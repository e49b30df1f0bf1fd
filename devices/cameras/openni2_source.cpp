// The OpenNI2 depth camera (Kinect v1 through the freenect driver, Asus
// Xtion, Orbbec). OpenNI2's C++ API (OpenNI.h): OpenNI::initialize,
// enumerateDevices, Device::open, VideoStream::create(SENSOR_DEPTH),
// waitForAnyStream and readFrame; frame timestamps are microseconds on the
// device's clock.

#include <OpenNI.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <mutex>
#include <string>

#include "devices/cameras/cameras.h"
#include "devices/cameras/depth_conversion.h"
#include "engine/core/error.h"

namespace headscan::cameras {

namespace {

std::string extendedError() {
  const char* e = openni::OpenNI::getExtendedError();
  return (e && *e) ? std::string(e) : std::string("no details from OpenNI2");
}

/// OpenNI::initialize loads the drivers; done once for the process (its
/// shutdown unloads them under any other user, so it is never called).
openni::Status initialiseOnce() {
  static std::once_flag once;
  static openni::Status status = openni::STATUS_ERROR;
  std::call_once(once, [] { status = openni::OpenNI::initialize(); });
  return status;
}

double unitsPerMetreOf(openni::PixelFormat f) {
  switch (f) {
    case openni::PIXEL_FORMAT_DEPTH_1_MM:
      return 1000.0;
    case openni::PIXEL_FORMAT_DEPTH_100_UM:
      return 10000.0;
    default:
      return 0.0;
  }
}

class OpenNI2Source final : public DepthSource {
 public:
  explicit OpenNI2Source(const CameraOptions& options) : timeout_s_(options.frame_timeout_s) {
    if (initialiseOnce() != openni::STATUS_OK)
      throw InputError(std::string("openni2"), "cannot initialise OpenNI2: " + extendedError());
    openni::Array<openni::DeviceInfo> list;
    openni::OpenNI::enumerateDevices(&list);
    if (list.getSize() == 0)
      throw InputError(std::string("openni2"),
                       "no OpenNI2 depth camera is attached (Kinect v1 needs OpenNI2's freenect "
                       "driver; Asus Xtion and Orbbec their own); `headscan devices` lists "
                       "what is on the USB bus");
    std::string uri = list[0].getUri();
    if (!options.device.empty()) {
      uri = options.device;
      bool found = false;
      for (int i = 0; i < list.getSize(); ++i)
        found = found || uri == list[i].getUri();
      if (!found)
        throw InputError("openni2 " + options.device,
                         "no such device (`headscan devices` lists the attached ones)");
    }
    name_ = "openni2 " + uri;
    if (device_.open(uri.c_str()) != openni::STATUS_OK)
      throw InputError(name_, "cannot open the device: " + extendedError());
    if (!device_.hasSensor(openni::SENSOR_DEPTH))
      throw InputError(name_, "the device has no depth sensor");
    if (stream_.create(device_, openni::SENSOR_DEPTH) != openni::STATUS_OK)
      throw InputError(name_, "cannot create the depth stream: " + extendedError());
    const openni::VideoMode mode = stream_.getVideoMode();
    units_ = unitsPerMetreOf(mode.getPixelFormat());
    if (units_ <= 0)
      throw InputError(name_, "depth stream has pixel format " +
                                  std::to_string(static_cast<int>(mode.getPixelFormat())) +
                                  ", not DEPTH_1_MM or DEPTH_100_UM");
    fps_ = mode.getFps() > 0 ? mode.getFps() : 30.0;
    // Working range: what the stream says it can measure, inside 0.3-8 m.
    const double minM = std::max(0.3, stream_.getMinPixelValue() / units_);
    const double maxRaw = stream_.getMaxPixelValue() / units_;
    const double maxM = maxRaw > minM ? std::min(8.0, maxRaw) : 4.5;
    intrinsics_ = intrinsicsFromFieldOfView(
        mode.getResolutionX(), mode.getResolutionY(), stream_.getHorizontalFieldOfView(),
        stream_.getVerticalFieldOfView(), minM, maxM, name_.c_str());
    char serial[256] = {};
    int size = sizeof serial - 1;
    if (device_.getProperty(ONI_DEVICE_PROPERTY_SERIAL_NUMBER, serial, &size) ==
            openni::STATUS_OK &&
        serial[0] != '\0') {
      serial_ = std::string(serial, strnlen(serial, sizeof serial - 1));
    } else {
      serial_ = uri;  // the freenect driver has no serial property; the URI names the port
    }
    if (stream_.start() != openni::STATUS_OK)
      throw InputError(name_, "cannot start the depth stream: " + extendedError());
  }

  ~OpenNI2Source() override {
    stream_.stop();
    stream_.destroy();
    device_.close();
  }

  CameraIntrinsics intrinsics() const override { return intrinsics_; }
  std::string serial() const override { return serial_; }
  double frameRate() const override { return fps_; }
  // Frames are converted to millimetres whatever the stream's format.
  double unitsPerMetre() const override { return 1000.0; }

  std::optional<DepthFrame> next() override {
    openni::VideoStream* streams[] = {&stream_};
    int ready = -1;
    const int timeoutMs = static_cast<int>(std::lround(timeout_s_ * 1000.0));
    const openni::Status rc = openni::OpenNI::waitForAnyStream(streams, 1, &ready, timeoutMs);
    if (rc == openni::STATUS_TIME_OUT)
      throw InputError(name_, "no depth frame for " + std::to_string(timeoutMs) +
                                  " ms (camera unplugged or stalled)");
    if (rc != openni::STATUS_OK)
      throw InputError(name_, "waiting for a depth frame failed: " + extendedError());
    openni::VideoFrameRef frame;
    if (stream_.readFrame(&frame) != openni::STATUS_OK || !frame.isValid())
      throw InputError(name_, "cannot read a depth frame: " + extendedError());
    const double units = unitsPerMetreOf(frame.getVideoMode().getPixelFormat());
    DepthFrame f;
    f.index = count_++;
    f.t = static_cast<double>(frame.getTimestamp()) * 1e-6;
    f.depth = depthFromUint16(static_cast<const std::uint16_t*>(frame.getData()), frame.getWidth(),
                              frame.getHeight(), static_cast<std::size_t>(frame.getStrideInBytes()),
                              units > 0 ? units : units_, intrinsics_, name_.c_str());
    return f;
  }

 private:
  std::string name_ = "openni2";
  openni::Device device_;
  openni::VideoStream stream_;
  CameraIntrinsics intrinsics_;
  std::string serial_;
  double fps_ = 30.0;
  double units_ = 1000.0;
  double timeout_s_ = 2.0;
  int count_ = 0;
};

}  // namespace

CameraListing listOpenNI2Cameras() noexcept {
  CameraListing l;
  l.driver = "openni2";
  try {
    if (initialiseOnce() != openni::STATUS_OK) {
      l.error = "cannot initialise OpenNI2: " + extendedError();
      return l;
    }
    openni::Array<openni::DeviceInfo> list;
    openni::OpenNI::enumerateDevices(&list);
    for (int i = 0; i < list.getSize(); ++i) {
      CameraInfo c;
      c.driver = "openni2";
      c.name = std::string(list[i].getName()) + " (" + list[i].getVendor() + ")";
      c.id = list[i].getUri();
      c.usb_vendor = list[i].getUsbVendorId();
      c.usb_product = list[i].getUsbProductId();
      l.cameras.push_back(std::move(c));
    }
  } catch (const std::exception& e) {
    l.error = std::string("OpenNI2 enumeration failed: ") + e.what();
  }
  return l;
}

std::unique_ptr<DepthSource> openOpenNI2(const CameraOptions& options) {
  if (!(options.frame_timeout_s > 0))
    throw InputError(std::string("openni2"), "frame timeout must be positive");
  return std::make_unique<OpenNI2Source>(options);
}

}  // namespace headscan::cameras
