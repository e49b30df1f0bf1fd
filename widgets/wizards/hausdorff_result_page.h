#pragma once
// Hausdorff wizard, page 3: the distances. A coloured by its distance to B
// (colour bar in mm), the histogram, the paper-style table (min, max, mean,
// RMS each way, Hausdorff, also as % of the bounding-box diagonal), and the
// report export. The comparison runs on a worker when the page opens.

#include <QWizardPage>

#include "widgets/colour_bar.h"

class QLabel;
class QPushButton;
class QTableWidget;

namespace headscan::studio {

class HausdorffWizard;
class HistogramWidget;
class TaskRunner;
class View3D;

class HausdorffResultPage : public QWizardPage {
  Q_OBJECT
 public:
  explicit HausdorffResultPage(HausdorffWizard* wizard);
  void initializePage() override;
  void cleanupPage() override;
  bool isComplete() const override;

  /// Starts the comparison on a worker.
  bool compute();
  /// Writes the report: .json (every figure) or .csv/.txt (the table).
  /// @returns false (and logs why) when it cannot be written.
  bool exportReport(const QString& path);

  QTableWidget* table() const { return table_; }
  TaskRunner* tasks() const { return tasks_; }
  View3D* view() const { return view_; }
  ColourBar* colourBar() const { return bar_; }
  HistogramWidget* histogram() const { return histogram_; }
  /// The unit and decimals of the table (from the Hausdorff distance); each
  /// figure's item also holds its value in mm (Qt::UserRole).
  const DistanceAxis& tableAxis() const { return table_axis_; }
  /// The summary under the histogram (samples, colour range).
  QLabel* summary() const { return status_; }

 private:
  void showResult();
  void fitTableHeight();

  HausdorffWizard* wizard_;
  TaskRunner* tasks_;
  View3D* view_;
  ColourBar* bar_;
  HistogramWidget* histogram_;
  QTableWidget* table_;
  QLabel* status_;
  QPushButton* export_;
  QPushButton* again_;
  DistanceAxis table_axis_;
};

}  // namespace headscan::studio
