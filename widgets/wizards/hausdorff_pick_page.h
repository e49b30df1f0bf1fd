#pragma once
// Hausdorff wizard, page 1: which mesh is compared (A, sampled) with which
// reference (B, searched), their units and how A is sampled.

#include <QWizardPage>

class QCheckBox;
class QComboBox;
class QLabel;
class QSpinBox;

namespace headscan::studio {

class HausdorffWizard;
class TaskRunner;

class HausdorffPickPage : public QWizardPage {
  Q_OBJECT
 public:
  explicit HausdorffPickPage(HausdorffWizard* wizard);
  void initializePage() override;
  bool isComplete() const override;
  bool validatePage() override;

  QComboBox* meshCombo() const { return a_; }
  QComboBox* referenceCombo() const { return b_; }
  QComboBox* unitsCombo() const { return units_; }
  QComboBox* samplingCombo() const { return sampling_; }
  /// Opens a reference file into the document (on a worker) and selects it.
  void openReference(const QString& path);

 private:
  void fillCombos();
  void guessUnits();

  HausdorffWizard* wizard_;
  QComboBox* a_;
  QComboBox* b_;
  QComboBox* units_;
  QComboBox* sampling_;
  QSpinBox* samples_;
  QCheckBox* both_;
  QLabel* note_;
  TaskRunner* tasks_;
};

}  // namespace headscan::studio
