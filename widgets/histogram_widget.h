#pragma once
// A histogram of distances (bars coloured with the distance colour map),
// bins in millimetres.

#include <QWidget>
#include <cstddef>
#include <vector>

namespace headscan::studio {

class HistogramWidget : public QWidget {
  Q_OBJECT
 public:
  explicit HistogramWidget(QWidget* parent = nullptr);
  /// Counts per bin from `lower_mm`, each `bin_mm` wide; colours over [lo_mm, hi_mm].
  void setData(std::vector<std::size_t> counts, double lower_mm, double bin_mm, double lo_mm,
               double hi_mm);
  const std::vector<std::size_t>& counts() const { return counts_; }
  QSize sizeHint() const override { return {420, 180}; }
  QSize minimumSizeHint() const override { return {240, 120}; }

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  std::vector<std::size_t> counts_;
  double lower_ = 0, bin_ = 0, lo_ = 0, hi_ = 1;
};

}  // namespace headscan::studio
