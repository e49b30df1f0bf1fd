#include "widgets/usb_devices.h"

#include <QCoreApplication>

#include "devices/usb/usb_devices.h"

// A thin Qt adaptor over devices/usb: the enumeration and the table of known
// ids live there (shared with `headscan devices`); here the kinds are mapped
// and the English names translated (context "UsbDevices", the names are the
// source strings of translations/*.ts).

namespace headscan::studio {

namespace {

UsbKind fromDevices(usb::UsbKind kind) {
  switch (kind) {
    case usb::UsbKind::KinectV2:
      return UsbKind::KinectV2;
    case usb::UsbKind::DepthCamera:
      return UsbKind::DepthCamera;
    case usb::UsbKind::Arduino:
      return UsbKind::Arduino;
    case usb::UsbKind::Other:
      break;
  }
  return UsbKind::Other;
}

QString translatedName(const char* english) {
  return english ? QCoreApplication::translate("UsbDevices", english) : QString();
}

}  // namespace

UsbKind classifyUsb(std::uint16_t vendor, std::uint16_t product, QString* name) {
  const char* english = nullptr;
  const UsbKind kind = fromDevices(usb::classifyUsb(vendor, product, &english));
  if (name) *name = translatedName(english);
  return kind;
}

QString usbFailureText(usb::UsbScanFailure failure, const QString& libusb_error) {
  switch (failure) {
    case usb::UsbScanFailure::None:
      break;
    case usb::UsbScanFailure::NoUsbVisible:
      return QCoreApplication::translate(
          "UsbDevices",
          "no USB bus is visible here (no /dev/bus/usb, e.g. inside a container without a USB "
          "pass-through)");
    case usb::UsbScanFailure::NoPermission:
      return QCoreApplication::translate(
          "UsbDevices",
          "no permission to read /dev/bus/usb (add a udev rule or join the plugdev group)");
    case usb::UsbScanFailure::LibusbError:
      return QCoreApplication::translate("UsbDevices", "libusb failed with %1").arg(libusb_error);
    case usb::UsbScanFailure::Exception:
      return QCoreApplication::translate("UsbDevices", "the enumeration failed unexpectedly");
  }
  return QString();
}

UsbScan scanUsb() {
  const usb::UsbScan found = usb::scanUsb();
  UsbScan scan;
  scan.failure = found.failure;
  scan.error = usbFailureText(found.failure, QString::fromStdString(found.libusb_error));
  for (const usb::UsbDevice& d : found.devices) {
    UsbDevice dev;
    dev.vendor = d.vendor;
    dev.product = d.product;
    dev.bus = d.bus;
    dev.address = d.address;
    dev.kind = fromDevices(d.kind);
    dev.name = translatedName(d.name.empty() ? nullptr : d.name.c_str());
    scan.devices.push_back(dev);
  }
  return scan;
}

}  // namespace headscan::studio
