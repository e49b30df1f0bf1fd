#include "widgets/usb_devices.h"

#include <libusb.h>
#include <QCoreApplication>

namespace headscan::studio {

UsbKind classifyUsb(std::uint16_t vendor, std::uint16_t product, QString* name) {
  struct Known {
    std::uint16_t vendor;
    int product;  // -1: any product of the vendor
    UsbKind kind;
    const char* name;
  };
  // Kinect v2: the sensor (02c4) and the hub/audio of the Xbox One model (02d8).
  static const Known known[] = {
      {0x045e, 0x02c4, UsbKind::KinectV2, QT_TRANSLATE_NOOP("UsbDevices", "Kinect v2 (Xbox One)")},
      {0x045e, 0x02d8, UsbKind::KinectV2, QT_TRANSLATE_NOOP("UsbDevices", "Kinect v2 for Windows")},
      {0x045e, 0x02ae, UsbKind::DepthCamera, QT_TRANSLATE_NOOP("UsbDevices", "Kinect (Xbox 360)")},
      {0x2341, -1, UsbKind::Arduino, QT_TRANSLATE_NOOP("UsbDevices", "Arduino board")},
      {0x2a03, -1, UsbKind::Arduino,
       QT_TRANSLATE_NOOP("UsbDevices", "Arduino board (arduino.org)")},
      {0x1a86, 0x7523, UsbKind::Arduino,
       QT_TRANSLATE_NOOP("UsbDevices", "Arduino-compatible board (CH340 serial)")},
      {0x0403, 0x6001, UsbKind::Arduino,
       QT_TRANSLATE_NOOP("UsbDevices", "Arduino-compatible board (FTDI serial)")},
      {0x10c4, 0xea60, UsbKind::Arduino,
       QT_TRANSLATE_NOOP("UsbDevices", "Arduino-compatible board (CP210x serial)")},
      {0x8086, 0x0b07, UsbKind::DepthCamera,
       QT_TRANSLATE_NOOP("UsbDevices", "Intel RealSense D435")},
      {0x8086, 0x0b3a, UsbKind::DepthCamera,
       QT_TRANSLATE_NOOP("UsbDevices", "Intel RealSense D435i")},
      {0x8086, 0x0b5c, UsbKind::DepthCamera,
       QT_TRANSLATE_NOOP("UsbDevices", "Intel RealSense D455")},
      {0x2bc5, -1, UsbKind::DepthCamera, QT_TRANSLATE_NOOP("UsbDevices", "Orbbec depth camera")},
      {0x1d27, 0x0600, UsbKind::DepthCamera, QT_TRANSLATE_NOOP("UsbDevices", "Asus Xtion")},
      {0x1d27, 0x0601, UsbKind::DepthCamera,
       QT_TRANSLATE_NOOP("UsbDevices", "Asus Xtion Pro Live")},
  };
  for (const Known& k : known) {
    if (k.vendor == vendor && (k.product < 0 || k.product == product)) {
      if (name) *name = QCoreApplication::translate("UsbDevices", k.name);
      return k.kind;
    }
  }
  if (name) name->clear();
  return UsbKind::Other;
}

UsbScan scanUsb() {
  UsbScan scan;
  libusb_context* ctx = nullptr;
  if (const int rc = libusb_init(&ctx); rc != 0) {
    scan.error = QString::fromUtf8(libusb_strerror(static_cast<libusb_error>(rc)));
    return scan;
  }
  libusb_device** list = nullptr;
  const ssize_t n = libusb_get_device_list(ctx, &list);
  if (n < 0) {
    scan.error = QString::fromUtf8(libusb_strerror(static_cast<libusb_error>(n)));
  } else {
    for (ssize_t i = 0; i < n; ++i) {
      libusb_device_descriptor d{};
      if (libusb_get_device_descriptor(list[i], &d) != 0) continue;
      UsbDevice dev;
      dev.vendor = d.idVendor;
      dev.product = d.idProduct;
      dev.bus = libusb_get_bus_number(list[i]);
      dev.address = libusb_get_device_address(list[i]);
      dev.kind = classifyUsb(dev.vendor, dev.product, &dev.name);
      scan.devices.push_back(dev);
    }
    libusb_free_device_list(list, 1);
  }
  libusb_exit(ctx);
  return scan;
}

}  // namespace headscan::studio
