#include "devices/usb/usb_devices.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace headscan::usb {
namespace {

TEST(UsbDevices, KnownIdsAreClassified) {
  const char* name = nullptr;
  EXPECT_EQ(classifyUsb(0x045e, 0x02c4, &name), UsbKind::KinectV2);
  EXPECT_STREQ(name, "Kinect v2 (Xbox One)");
  EXPECT_EQ(classifyUsb(0x045e, 0x02d8), UsbKind::KinectV2);
  EXPECT_EQ(classifyUsb(0x045e, 0x02ae), UsbKind::DepthCamera);  // Kinect v1
  EXPECT_EQ(classifyUsb(0x1d27, 0x0601), UsbKind::DepthCamera);  // Xtion Pro Live
  EXPECT_EQ(classifyUsb(0x1d27, 0x0609), UsbKind::DepthCamera);  // any PrimeSense id
  EXPECT_EQ(classifyUsb(0x2bc5, 0x0401), UsbKind::DepthCamera);  // Orbbec Astra
  EXPECT_EQ(classifyUsb(0x2341, 0x0042), UsbKind::Arduino);      // Mega 2560 R3
  EXPECT_EQ(classifyUsb(0x2a03, 0x0042), UsbKind::Arduino);
  EXPECT_EQ(classifyUsb(0x1a86, 0x7523), UsbKind::Arduino);       // CH340
  EXPECT_EQ(classifyUsb(0x0403, 0x6001), UsbKind::Arduino);       // FTDI FT232R
  EXPECT_EQ(classifyUsb(0x045e, 0x0040, &name), UsbKind::Other);  // a Microsoft mouse
  EXPECT_EQ(name, nullptr);
  EXPECT_EQ(classifyUsb(0x0403, 0x6010), UsbKind::Other);  // FTDI, but not the Arduino bridge
  EXPECT_STREQ(toString(UsbKind::KinectV2), "kinect2");
  EXPECT_EQ(formatUsbId(0x045e, 0x02c4), "045e:02c4");
}

TEST(UsbDevices, ScanSaysWhyWhenThereIsNoBus) {
  const UsbScan scan = scanUsb();  // never throws
  if (!std::filesystem::exists("/dev/bus/usb")) {
    EXPECT_TRUE(scan.devices.empty());
    ASSERT_FALSE(scan.error.empty());
    EXPECT_NE(scan.error.find("/dev/bus/usb"), std::string::npos) << scan.error;
  } else {
    for (const UsbDevice& d : scan.devices)
      EXPECT_EQ(d.kind, classifyUsb(d.vendor, d.product));
  }
}

}  // namespace
}  // namespace headscan::usb
