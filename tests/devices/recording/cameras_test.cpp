// The conversions every live camera goes through, and what opening a camera
// says on a machine without one.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "devices/cameras/cameras.h"
#include "devices/cameras/depth_conversion.h"
#include "engine/core/error.h"

namespace headscan::cameras {
namespace {

constexpr double kPi = 3.14159265358979323846;

CameraIntrinsics tiny(int w, int h) {
  CameraIntrinsics in;
  in.width = w;
  in.height = h;
  in.cx = (w - 1) / 2.0;
  in.cy = (h - 1) / 2.0;
  in.min_depth_m = 0.5;
  in.max_depth_m = 4.5;
  return in;
}

TEST(DepthConversion, HundredMicronUnitsBecomeMillimetresWithStride) {
  // 3 x 2 pixels in rows of 4 (padding the driver adds), 100 um units.
  const std::vector<std::uint16_t> raw = {12345, 0,     7000, 9999,  //
                                          44999, 45001, 4000, 1};
  const DepthImage d =
      depthFromUint16(raw.data(), 3, 2, 4 * sizeof(std::uint16_t), 10000.0, tiny(3, 2), "test");
  ASSERT_EQ(d.data.size(), 6u);
  EXPECT_EQ(d.units_per_metre, 1000.0);
  EXPECT_EQ(d.at(0, 0), 1235);  // 1234.5 mm rounds to nearest
  EXPECT_EQ(d.at(1, 0), 0);     // no measurement stays none
  EXPECT_EQ(d.at(2, 0), 700);
  EXPECT_EQ(d.at(0, 1), 4500);  // 4499.9 mm: inside the 4.5 m range
  EXPECT_EQ(d.at(1, 1), 0);     // 4500.1 mm: beyond it
  EXPECT_EQ(d.at(2, 1), 0);     // 400 mm: closer than 0.5 m
}

TEST(DepthConversion, RejectsMismatchedFrames) {
  const std::vector<std::uint16_t> raw(6, 1000);
  EXPECT_THROW(depthFromUint16(raw.data(), 3, 2, 4, 1000.0, tiny(3, 2), "cam"), InputError);
  EXPECT_THROW(depthFromUint16(raw.data(), 2, 3, 4, 1000.0, tiny(3, 2), "cam"), InputError);
  EXPECT_THROW(depthFromUint16(raw.data(), 3, 2, 6, 0.0, tiny(3, 2), "cam"), InputError);
  try {
    depthFromUint16(raw.data(), 2, 3, 6, 1000.0, tiny(3, 2), "openni2 freenect://0");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), "openni2 freenect://0");
  }
}

TEST(DepthConversion, Kinect2FloatMillimetresWithInvalidValues) {
  const float nan = std::nanf("");
  const std::vector<float> raw = {1000.4f, 1000.6f, nan, -3.0f, INFINITY, 0.0f};
  const DepthImage d = depthFromFloatMillimetres(raw.data(), 3, 2, tiny(3, 2), "kinect2");
  EXPECT_EQ(d.at(0, 0), 1000);
  EXPECT_EQ(d.at(1, 0), 1001);
  for (int i = 2; i < 6; ++i)
    EXPECT_EQ(d.data[i], 0) << i;
}

TEST(DepthConversion, IntrinsicsFromKinectV1FieldOfView) {
  // Kinect v1 depth: 58.5 x 45.6 degrees at 640 x 480 (PrimeSense's figures).
  const CameraIntrinsics in =
      intrinsicsFromFieldOfView(640, 480, 58.5 * kPi / 180, 45.6 * kPi / 180, 0.5, 4.0, "openni2");
  EXPECT_NEAR(in.fx, 320.0 / std::tan(29.25 * kPi / 180), 1e-9);
  EXPECT_NEAR(in.fx, 571.4, 0.1);
  EXPECT_NEAR(in.fy, 570.9, 0.1);
  EXPECT_DOUBLE_EQ(in.cx, 319.5);
  EXPECT_DOUBLE_EQ(in.cy, 239.5);
  // A pixel at the edge of the field sees a ray at half the angle.
  EXPECT_NEAR(std::atan((639.5 - in.cx) / in.fx), 29.25 * kPi / 180, 1e-9);
  EXPECT_THROW(intrinsicsFromFieldOfView(640, 480, 0, 1, 0.5, 4, "x"), InputError);
  EXPECT_THROW(intrinsicsFromFieldOfView(640, 480, 4.0, 1, 0.5, 4, "x"), InputError);
  EXPECT_THROW(intrinsicsFromFieldOfView(0, 480, 1, 1, 0.5, 4, "x"), InputError);
}

TEST(DepthConversion, TickCounterWrapsForward) {
  TickUnwrapper u;
  EXPECT_EQ(u.unwrap(4294967000u), 4294967000);
  EXPECT_EQ(u.unwrap(4294967295u), 4294967295);
  EXPECT_EQ(u.unwrap(100u), (std::int64_t{1} << 32) + 100);
  EXPECT_EQ(u.unwrap(90u), (std::int64_t{1} << 32) + 90);  // a late packet is not a wrap
}

TEST(Cameras, UnknownDriverNamesTheOption) {
  try {
    openCamera("realsense");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), "--camera");
  }
}

TEST(Cameras, OpenNI2OpensTheAttachedCameraOrSaysNoneIsAttached) {
  const CameraListing l = listOpenNI2Cameras();
  EXPECT_EQ(l.driver, "openni2");
  if (l.error.empty() && !l.cameras.empty()) {
    auto cam = openOpenNI2();
    const auto f = cam->next();
    ASSERT_TRUE(f.has_value());
    EXPECT_EQ(f->depth.width(), cam->intrinsics().width);
    return;
  }
  try {
    openOpenNI2();
    FAIL() << "opened an OpenNI2 camera that enumeration did not list";
  } catch (const InputError& e) {
    EXPECT_EQ(e.source().rfind("openni2", 0), 0u) << e.what();
  }
}

TEST(Cameras, Kinect2SaysHowToGetItWhenNotBuiltIn) {
  const CameraListing l = listKinect2Cameras();
  EXPECT_EQ(l.built_in, kinect2SupportBuiltIn());
  if (kinect2SupportBuiltIn()) {
    if (l.cameras.empty()) {
      EXPECT_THROW(openKinect2(), InputError);
    }
    return;
  }
  try {
    openKinect2();
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), "kinect2");
    EXPECT_NE(std::string(e.what()).find("libfreenect2"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("docs/recording.md"), std::string::npos);
  }
}

}  // namespace
}  // namespace headscan::cameras
