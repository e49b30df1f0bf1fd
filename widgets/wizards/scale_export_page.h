#pragma once
// Scale wizard, page 2: the printable shell and the STL (millimetres), then
// slicing (PrusaSlicer, when installed) for the print-time estimate, and
// sending the file to a printer host kept in the settings.

#include <QColor>
#include <QWidget>
#include <QWizardPage>
#include <memory>

#include "engine/core/mesh.h"

class QComboBox;
class QLabel;
class QPushButton;

namespace headscan::studio {

class ScaleWizard;

/// A file path shown whole when it fits and elided in the middle when not
/// (the folder's start and the file name stay), the full path as tooltip.
class ElidedPathLabel : public QWidget {
  Q_OBJECT
 public:
  using QWidget::QWidget;
  void setPath(const QString& path);
  const QString& path() const { return path_; }
  /// What is drawn at the current width (tests).
  QString shownText() const;
  QSize sizeHint() const override;
  QSize minimumSizeHint() const override;

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  QString path_;
};
class TaskRunner;
class View3D;

class ScaleExportPage : public QWizardPage {
  Q_OBJECT
 public:
  explicit ScaleExportPage(ScaleWizard* wizard);
  void initializePage() override;
  void cleanupPage() override;
  bool isComplete() const override;

  /// Where the STL is written (chosen with Browse…).
  QString path() const;
  void setPath(const QString& path);
  ElidedPathLabel* pathLabel() const { return path_; }
  QComboBox* hostCombo() const { return host_; }
  View3D* view() const { return view_; }
  /// Whether a printer host is stored (the combo shows a placeholder when not).
  bool hasHost() const;
  /// Builds the printable shell and writes the STL to the path (worker).
  bool writeStl();
  bool slice();
  bool send();
  TaskRunner* tasks() const { return tasks_; }
  QLabel* resultLabel() const { return result_; }

 private:
  ScaleWizard* wizard_;
  void showOnBed(std::shared_ptr<const TriangleMesh> mesh, const QColor& colour);

  ElidedPathLabel* path_;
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
