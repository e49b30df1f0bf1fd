#pragma once
// Scale wizard, page 2: the printable shell and the STL (millimetres), then
// slicing (PrusaSlicer, when installed) for the print-time estimate, and
// sending the file to a printer host kept in the settings.

#include <QWizardPage>

class QComboBox;
class QLabel;
class QLineEdit;
class QPushButton;

namespace headscan::studio {

class ScaleWizard;
class TaskRunner;
class View3D;

class ScaleExportPage : public QWizardPage {
  Q_OBJECT
 public:
  explicit ScaleExportPage(ScaleWizard* wizard);
  void initializePage() override;
  void cleanupPage() override;
  bool isComplete() const override;

  QLineEdit* pathEdit() const { return path_; }
  /// Builds the printable shell and writes the STL to the path (worker).
  bool writeStl();
  bool slice();
  bool send();
  TaskRunner* tasks() const { return tasks_; }
  QLabel* resultLabel() const { return result_; }

 private:
  ScaleWizard* wizard_;
  QLineEdit* path_;
  QPushButton* write_;
  QPushButton* slice_;
  QPushButton* send_;
  QComboBox* host_;
  QLabel* result_;
  QLabel* time_;
  View3D* view_;
  TaskRunner* tasks_;
};

}  // namespace headscan::studio
