#pragma once
// Device check wizard: what is attached (USB enumeration: Kinect v2,
// Arduino boards, other depth cameras; the serial ports an Arduino board
// may be on, devices/arduino findArduinoPorts, and any port the technician
// adds) plus the simulated devices, which are always offered; then a test
// of each chosen device (a depth frame arrives, the composite sensor
// streams, the robot answers: a board on a serial port is opened with
// openSerialRobot, asked for its status and driven for half a second).

#include <QWizard>
#include <vector>

#include "widgets/studio_context.h"
#include "widgets/usb_devices.h"

namespace headscan::studio {

class DeviceListPage;
class DeviceTestPage;

/// One row of the device list.
struct DeviceEntry {
  enum Kind { SimKinect, SimSensor, SimRobot, Usb, SerialBoard } kind = Usb;
  QString name;
  QString id;  // "sim-kinect2", "usb:045e:02c4@1.4", "serial:/dev/ttyACM0"
  UsbDevice usb;
  QString port;  // SerialBoard: the device path
};

class DeviceCheckWizard : public QWizard {
  Q_OBJECT
 public:
  enum { ListPage, TestPage };
  DeviceCheckWizard(const StudioContext& context, QWidget* parent = nullptr);
  ~DeviceCheckWizard() override;
  const StudioContext& context() const { return context_; }
  std::vector<DeviceEntry> devices;  // filled by the list page
  std::vector<int> chosen;           // rows of `devices` to test
  DeviceListPage* listPage() const { return list_; }
  DeviceTestPage* testPage() const { return test_; }
  void accept() override;
  /// Cancels a running scan or test and closes.
  void reject() override;

 private:
  StudioContext context_;
  DeviceListPage* list_;
  DeviceTestPage* test_;
};

}  // namespace headscan::studio
