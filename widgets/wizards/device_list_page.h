#pragma once
// Device check, page 1: the devices found on USB, the serial ports a robot
// board may be on, and the simulated ones, each with a check box to test it.

#include <QStringList>
#include <QWizardPage>

class QLabel;
class QLineEdit;
class QTableWidget;

namespace headscan::studio {

class DeviceCheckWizard;
class TaskRunner;

class DeviceListPage : public QWizardPage {
  Q_OBJECT
 public:
  explicit DeviceListPage(DeviceCheckWizard* wizard);
  void initializePage() override;
  bool isComplete() const override;
  bool validatePage() override;
  /// Scans the bus again (worker).
  void rescan();
  /// Lists `port` (a serial device path, e.g. a pty) as a robot board and scans again.
  void addSerialPort(const QString& port);
  QTableWidget* table() const { return table_; }
  QLabel* note() const { return note_; }
  TaskRunner* tasks() const { return tasks_; }

 private:
  DeviceCheckWizard* wizard_;
  QTableWidget* table_;
  QLabel* note_;
  QLineEdit* port_;
  QStringList extra_ports_;
  TaskRunner* tasks_;
};

}  // namespace headscan::studio
