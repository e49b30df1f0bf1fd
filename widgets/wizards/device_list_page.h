#pragma once
// Device check, page 1: the devices found on USB and the simulated ones,
// each with a check box to test it.

#include <QWizardPage>

class QLabel;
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
  QTableWidget* table() const { return table_; }
  TaskRunner* tasks() const { return tasks_; }

 private:
  DeviceCheckWizard* wizard_;
  QTableWidget* table_;
  QLabel* note_;
  TaskRunner* tasks_;
};

}  // namespace headscan::studio
