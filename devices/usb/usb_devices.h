#pragma once
// What is on the USB bus, in plain std types for the CLI (`headscan devices`)
// and the studio's device check: libusb enumeration and the vendor:product
// pairs of the hardware headscan knows (Kinect v2 and v1, OpenNI2 cameras,
// Arduino boards and their USB-serial bridges). Opening a device belongs to
// devices/cameras and devices/arduino.

#include <cstdint>
#include <string>
#include <vector>

namespace headscan::usb {

enum class UsbKind {
  KinectV2,     // libfreenect2 (devices/cameras/kinect2_source.h)
  DepthCamera,  // Kinect v1, Asus Xtion, Orbbec (OpenNI2), RealSense (not supported)
  Arduino,      // an Arduino, or a board behind a CH340 / FTDI / CP210x serial bridge
  Other,
};

/// "kinect2", "depth-camera", "arduino", "other" (the JSON of `headscan devices`).
const char* toString(UsbKind kind);

struct UsbDevice {
  std::uint16_t vendor = 0, product = 0;
  int bus = 0, address = 0;
  UsbKind kind = UsbKind::Other;
  std::string name;  // English name of the known id ("Kinect v2 (Xbox One)"), empty for Other
};

/// The kind of a vendor:product pair, and its English name (nullptr for
/// Other). The names are also the studio's translation keys (context
/// "UsbDevices"), so change them together with translations/.
UsbKind classifyUsb(std::uint16_t vendor, std::uint16_t product, const char** name = nullptr);

/// Why the bus could not be enumerated, for a GUI to say in its language.
enum class UsbScanFailure {
  None,
  NoUsbVisible,  // no /dev/bus/usb (e.g. inside a container without a USB pass-through)
  NoPermission,  // libusb was refused access to /dev/bus/usb
  LibusbError,   // libusb failed otherwise (UsbScan::libusb_error names the code)
  Exception,     // memory or another exception while enumerating
};

struct UsbScan {
  std::vector<UsbDevice> devices;  // every device on the bus, known or not
  UsbScanFailure failure = UsbScanFailure::None;
  /// libusb's name of the error code ("LIBUSB_ERROR_IO"), when failure is LibusbError.
  std::string libusb_error;
  /// Non-empty when the bus could not be enumerated, saying why (libusb's
  /// message, and the likely cause: no /dev/bus/usb in a container).
  std::string error;
};

/// Enumerates the bus with libusb_get_device_list. Never throws: a failure
/// of libusb (or of memory) is reported in UsbScan::error.
UsbScan scanUsb() noexcept;

/// "045e:02c4" (lower-case hex, as lsusb prints ids).
std::string formatUsbId(std::uint16_t vendor, std::uint16_t product);

}  // namespace headscan::usb
