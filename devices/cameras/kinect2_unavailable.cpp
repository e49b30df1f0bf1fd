// The Kinect v2 entry points of a build without libfreenect2 (CMake did not
// find freenect2): they say so and how to get it, docs/recording.md.

#include "devices/cameras/cameras.h"
#include "engine/core/error.h"

namespace headscan::cameras {

namespace {
constexpr const char* kHowTo =
    "this headscan was built without libfreenect2 (Kinect v2 support); build and install "
    "libfreenect2 (github.com/OpenKinect/libfreenect2), then reconfigure headscan with "
    "-Dfreenect2_DIR=<prefix>/lib/cmake/freenect2 (docs/recording.md)";
}

bool kinect2SupportBuiltIn() {
  return false;
}

CameraListing listKinect2Cameras() noexcept {
  CameraListing l;
  l.driver = "kinect2";
  l.built_in = false;
  l.error = kHowTo;
  return l;
}

std::unique_ptr<DepthSource> openKinect2(const CameraOptions&) {
  throw InputError(std::string("kinect2"), kHowTo);
}

}  // namespace headscan::cameras
