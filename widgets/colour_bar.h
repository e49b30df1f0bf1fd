#pragma once
// The colour bar of a distance map: the engine's own colour ramp
// (engine/compare/colormap.h) sampled pixel by pixel, with ticks in mm, so
// the bar and the coloured mesh read the same way.

#include <QWidget>

namespace headscan::studio {

class ColourBar : public QWidget {
  Q_OBJECT
 public:
  explicit ColourBar(QWidget* parent = nullptr);
  /// Range in millimetres (the engine's colour range scaled to mm).
  void setRange(double lo_mm, double hi_mm);
  double lo() const { return lo_; }
  double hi() const { return hi_; }
  QSize sizeHint() const override { return {110, 320}; }
  QSize minimumSizeHint() const override { return {90, 160}; }

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  double lo_ = 0, hi_ = 1;
};

}  // namespace headscan::studio
