#pragma once
// A histogram of distances (bars coloured with the distance colour map),
// bins in millimetres. The horizontal axis is the colour bar's axis (same
// unit, decimals and maximum), so the two read alike; samples beyond the
// colour range are drawn as one overflow bar past the axis end.

#include <QWidget>
#include <cstddef>
#include <vector>

#include "widgets/colour_bar.h"

namespace headscan::studio {

class HistogramWidget : public QWidget {
  Q_OBJECT
 public:
  explicit HistogramWidget(QWidget* parent = nullptr);
  /// Counts per bin from `lower_mm`, each `bin_mm` wide, drawn on `axis`
  /// (colours over axis.lo_mm..axis.hi_mm, the axis ending at axis.hi_mm).
  void setData(std::vector<std::size_t> counts, double lower_mm, double bin_mm,
               const DistanceAxis& axis);
  const std::vector<std::size_t>& counts() const { return counts_; }
  const DistanceAxis& axis() const { return axis_; }
  /// Samples in bins that start at or beyond the axis end (the overflow bar).
  std::size_t beyondAxis() const;
  /// The label at the axis end ("0.0300 µm"): the colour bar's maximum.
  QString axisEndText() const;
  QSize sizeHint() const override { return {420, 180}; }
  QSize minimumSizeHint() const override { return {240, 120}; }

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  std::vector<std::size_t> counts_;
  double lower_ = 0, bin_ = 0;
  DistanceAxis axis_;
};

}  // namespace headscan::studio
