#include "devices/cameras/cameras.h"

#include "engine/core/error.h"

namespace headscan::cameras {

std::unique_ptr<DepthSource> openCamera(const std::string& driver, const CameraOptions& options) {
  if (driver == "openni2") return openOpenNI2(options);
  if (driver == "kinect2") return openKinect2(options);
  throw InputError(std::string("--camera"),
                   "unknown camera '" + driver + "' (openni2, kinect2 or sim)");
}

}  // namespace headscan::cameras
