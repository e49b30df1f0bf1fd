#pragma once
// Live depth cameras behind devices/depth_source.h: OpenNI2 (Kinect v1
// through its freenect driver, Asus Xtion, Orbbec) and the Kinect v2 through
// libfreenect2 when the build found it. Each source reports its intrinsics,
// serial, frame rate and depth units and hands out frames converted to the
// engine's depth image (16-bit millimetres) with timestamps on the camera's
// own clock. The simulated camera is devices/recording/sim_rig.h.
// Third-party headers (OpenNI.h, libfreenect2) stay in the .cpp files.

#include <memory>
#include <string>
#include <vector>

#include "devices/depth_source.h"

namespace headscan::cameras {

struct CameraOptions {
  /// Which device: a serial number or (OpenNI2) a device URI; empty = the first.
  std::string device;
  /// next() throws when no frame came for this long (a cable pulled out).
  double frame_timeout_s = 2.0;
};

/// One camera found by a library.
struct CameraInfo {
  std::string driver;  // "openni2" or "kinect2"
  std::string name;    // "PS1080 (PrimeSense)", "Kinect v2"
  std::string id;      // what CameraOptions::device takes: URI or serial
  std::string serial;
  int usb_vendor = 0, usb_product = 0;  // 0 where the library does not say
};

/// What a library found, or why it could not look.
struct CameraListing {
  std::string driver;
  bool built_in = true;  // false: this build has no support for the driver
  std::vector<CameraInfo> cameras;
  std::string error;  // non-empty when the library failed (initialisation, enumeration)
};

/// OpenNI2: initialises the library once per process and lists its devices.
/// Never throws (errors land in CameraListing::error).
CameraListing listOpenNI2Cameras() noexcept;
/// libfreenect2; built_in false when the build did not find it. Never throws.
CameraListing listKinect2Cameras() noexcept;
/// True when this build was configured with libfreenect2 (HEADSCAN_HAVE_FREENECT2).
bool kinect2SupportBuiltIn();

/// Opens and starts the depth stream of an OpenNI2 device.
/// @throws InputError naming "openni2" (and the device) when the library
/// cannot initialise, no device is attached, the device does not open or has
/// no depth stream, or its pixel format is not a depth format.
std::unique_ptr<DepthSource> openOpenNI2(const CameraOptions& options = {});
/// Opens and starts the depth stream of a Kinect v2 (libfreenect2, default
/// packet pipeline). @throws InputError naming "kinect2": built without
/// libfreenect2 (saying how to install it), no device, or it fails to start.
std::unique_ptr<DepthSource> openKinect2(const CameraOptions& options = {});

/// "openni2" or "kinect2" to the matching open function.
/// @throws InputError naming "--camera" for another name, or what the open
/// function throws.
std::unique_ptr<DepthSource> openCamera(const std::string& driver,
                                        const CameraOptions& options = {});

}  // namespace headscan::cameras
