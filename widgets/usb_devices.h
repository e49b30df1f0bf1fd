#pragma once
// What is on the USB bus, as the device check shows it: enumeration with
// libusb and the vendor:product pairs of the hardware headscan knows
// (Kinect v2, Arduino boards and their USB-serial bridges, other depth
// cameras). Opening and streaming a device belongs to the devices layer.

#include <QString>
#include <cstdint>
#include <vector>

#include "devices/usb/usb_devices.h"

namespace headscan::studio {

enum class UsbKind { KinectV2, Arduino, DepthCamera, Other };

struct UsbDevice {
  std::uint16_t vendor = 0, product = 0;
  int bus = 0, address = 0;
  UsbKind kind = UsbKind::Other;
  QString name;  // what the id is known as ("Kinect v2 (Xbox One)")
};

/// Classifies a vendor:product pair; `name` gets the known name (empty for Other).
UsbKind classifyUsb(std::uint16_t vendor, std::uint16_t product, QString* name = nullptr);

struct UsbScan {
  std::vector<UsbDevice> devices;  // every device on the bus
  usb::UsbScanFailure failure = usb::UsbScanFailure::None;
  /// Translated reason when libusb could not enumerate (empty when it could).
  QString error;
};

/// The translated reason of a failure (context "UsbDevices"); empty for None.
/// `libusb_error` is libusb's code name, shown as it is.
QString usbFailureText(usb::UsbScanFailure failure, const QString& libusb_error = QString());

/// Enumerates the bus (libusb_get_device_list). Never throws.
UsbScan scanUsb();

}  // namespace headscan::studio
