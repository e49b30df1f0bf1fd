#pragma once
// Device check, page 2: each chosen device tested on a worker: the camera
// gives a depth frame, the composite sensor streams samples, the robot's
// encoders answer. USB devices without a live driver in this build are
// reported as found but untested.

#include <QWizardPage>
#include <map>

class QTableWidget;

namespace headscan::studio {

class DeviceCheckWizard;
class TaskRunner;

class DeviceTestPage : public QWizardPage {
  Q_OBJECT
 public:
  explicit DeviceTestPage(DeviceCheckWizard* wizard);
  void initializePage() override;
  void cleanupPage() override;
  bool isComplete() const override;
  /// True when the device in row `row` of the wizard's list passed its test.
  bool passed(int row) const;
  QTableWidget* table() const { return table_; }
  TaskRunner* tasks() const { return tasks_; }

 private:
  DeviceCheckWizard* wizard_;
  QTableWidget* table_;
  TaskRunner* tasks_;
  std::map<int, bool> passed_;
};

}  // namespace headscan::studio
