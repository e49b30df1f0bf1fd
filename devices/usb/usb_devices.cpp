#include "devices/usb/usb_devices.h"

#include <libusb.h>

#include <cstdio>
#include <exception>
#include <filesystem>

namespace headscan::usb {

namespace {

struct Known {
  std::uint16_t vendor;
  int product;  // -1: any product of the vendor
  UsbKind kind;
  const char* name;
};

// Ids from the vendors' drivers (libfreenect2's Freenect2Device::VendorId /
// ProductId, OpenNI2's PS1080 and Orbbec drivers, the Arduino IDE's boards.txt,
// the Linux ch341 / ftdi_sio / cp210x drivers).
constexpr Known kKnown[] = {
    // Kinect v2: the preview sensor (02c4) and the released one (02d8).
    {0x045e, 0x02c4, UsbKind::KinectV2, "Kinect v2 (Xbox One)"},
    {0x045e, 0x02d8, UsbKind::KinectV2, "Kinect v2 for Windows"},
    {0x045e, 0x02ae, UsbKind::DepthCamera, "Kinect (Xbox 360)"},
    {0x1d27, 0x0600, UsbKind::DepthCamera, "Asus Xtion"},
    {0x1d27, 0x0601, UsbKind::DepthCamera, "Asus Xtion Pro Live"},
    {0x1d27, -1, UsbKind::DepthCamera, "PrimeSense / Asus depth camera"},
    {0x2bc5, -1, UsbKind::DepthCamera, "Orbbec depth camera"},
    {0x8086, 0x0b07, UsbKind::DepthCamera, "Intel RealSense D435"},
    {0x8086, 0x0b3a, UsbKind::DepthCamera, "Intel RealSense D435i"},
    {0x8086, 0x0b5c, UsbKind::DepthCamera, "Intel RealSense D455"},
    {0x2341, -1, UsbKind::Arduino, "Arduino board"},
    {0x2a03, -1, UsbKind::Arduino, "Arduino board (arduino.org)"},
    {0x1a86, 0x7523, UsbKind::Arduino, "Arduino-compatible board (CH340 serial)"},
    {0x0403, 0x6001, UsbKind::Arduino, "Arduino-compatible board (FTDI serial)"},
    {0x10c4, 0xea60, UsbKind::Arduino, "Arduino-compatible board (CP210x serial)"},
};

std::string libusbMessage(int rc) {
  return libusb_strerror(static_cast<libusb_error>(rc));
}

/// Why libusb found no bus, in words a technician can act on, and as a code.
std::string explainFailure(const std::string& what, int rc, UsbScan& scan) {
  std::string why = what + ": " + libusbMessage(rc);
  std::error_code ec;
  scan.libusb_error = libusb_error_name(rc);
  scan.failure =
      rc == LIBUSB_ERROR_ACCESS ? UsbScanFailure::NoPermission : UsbScanFailure::LibusbError;
  if (!std::filesystem::exists("/dev/bus/usb", ec)) {
    scan.failure = UsbScanFailure::NoUsbVisible;
    why +=
        " (no /dev/bus/usb: USB is not visible here, e.g. inside a container without "
        "--device or a USB pass-through)";
  } else if (rc == LIBUSB_ERROR_ACCESS)
    why += " (no permission on /dev/bus/usb: add a udev rule or run in the plugdev group)";
  return why;
}

}  // namespace

const char* toString(UsbKind kind) {
  switch (kind) {
    case UsbKind::KinectV2:
      return "kinect2";
    case UsbKind::DepthCamera:
      return "depth-camera";
    case UsbKind::Arduino:
      return "arduino";
    case UsbKind::Other:
      break;
  }
  return "other";
}

UsbKind classifyUsb(std::uint16_t vendor, std::uint16_t product, const char** name) {
  for (const Known& k : kKnown) {
    if (k.vendor == vendor && (k.product < 0 || k.product == product)) {
      if (name) *name = k.name;
      return k.kind;
    }
  }
  if (name) *name = nullptr;
  return UsbKind::Other;
}

std::string formatUsbId(std::uint16_t vendor, std::uint16_t product) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "%04x:%04x", vendor, product);
  return buf;
}

UsbScan scanUsb() noexcept {
  UsbScan scan;
  try {
    libusb_context* ctx = nullptr;
    if (const int rc = libusb_init(&ctx); rc != 0) {
      scan.error = explainFailure("libusb_init", rc, scan);
      return scan;
    }
    libusb_device** list = nullptr;
    const ssize_t n = libusb_get_device_list(ctx, &list);
    if (n < 0) {
      scan.error = explainFailure("libusb_get_device_list", static_cast<int>(n), scan);
    } else {
      for (ssize_t i = 0; i < n; ++i) {
        libusb_device_descriptor d{};
        if (libusb_get_device_descriptor(list[i], &d) != 0) continue;
        UsbDevice dev;
        dev.vendor = d.idVendor;
        dev.product = d.idProduct;
        dev.bus = libusb_get_bus_number(list[i]);
        dev.address = libusb_get_device_address(list[i]);
        const char* name = nullptr;
        dev.kind = classifyUsb(dev.vendor, dev.product, &name);
        if (name) dev.name = name;
        scan.devices.push_back(std::move(dev));
      }
      libusb_free_device_list(list, 1);
      if (n == 0 && scan.error.empty()) {
        std::error_code ec;
        if (!std::filesystem::exists("/dev/bus/usb", ec)) {
          scan.failure = UsbScanFailure::NoUsbVisible;
          scan.error =
              "libusb found no USB device and there is no /dev/bus/usb: USB is not visible "
              "here (e.g. inside a container)";
        }
      }
    }
    libusb_exit(ctx);
  } catch (const std::exception& e) {
    scan.failure = UsbScanFailure::Exception;
    scan.error = std::string("USB enumeration failed: ") + e.what();
  }
  return scan;
}

}  // namespace headscan::usb
