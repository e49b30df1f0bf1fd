#pragma once
// Scale wizard, page 1: printer, scale rule, hollowing; the model at print
// size inside the printer's build volume, and its final size in mm.

#include <QWizardPage>
#include <vector>

#include "engine/print/printer_profile.h"

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QSpinBox;

namespace headscan::studio {

class ScaleWizard;
class View3D;

class ScaleSetupPage : public QWizardPage {
  Q_OBJECT
 public:
  explicit ScaleSetupPage(ScaleWizard* wizard);
  void initializePage() override;
  bool isComplete() const override;
  bool validatePage() override;

  QComboBox* meshCombo() const { return mesh_; }
  QComboBox* printerCombo() const { return printer_; }
  QComboBox* modeCombo() const { return mode_; }
  QComboBox* unitsCombo() const { return units_; }
  QDoubleSpinBox* heightSpin() const { return height_; }
  QLabel* sizeLabel() const { return size_; }
  QLabel* sizeNote() const { return size_note_; }
  View3D* view() const { return view_; }

 private:
  void update();

  ScaleWizard* wizard_;
  std::vector<PrinterProfile> profiles_;
  QComboBox* mesh_;
  QComboBox* units_;
  QComboBox* printer_;
  QComboBox* mode_;
  QDoubleSpinBox* height_;
  QDoubleSpinBox* margin_;
  QDoubleSpinBox* loop_;
  QDoubleSpinBox* wall_;
  QSpinBox* resolution_;
  QLabel* size_;
  QLabel* size_note_;  // how the printable shell will differ from the scaled box
  View3D* view_;
  bool ok_ = false;
};

}  // namespace headscan::studio
