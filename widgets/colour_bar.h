#pragma once
// The colour bar of a distance map: the engine's own colour ramp
// (engine/compare/colormap.h) sampled pixel by pixel, with ticks in mm (µm
// for a range under 0.1 mm), so the bar and the coloured mesh read the same
// way. DistanceAxis is the one way the Hausdorff pages write a distance, so
// the bar, the histogram and the summary agree on unit, decimals and maximum.

#include <QLocale>
#include <QString>
#include <QWidget>

namespace headscan::studio {

/// How distances are written: millimetres, or micrometres when the largest
/// value is under 0.1 mm (near-identical meshes), with fixed decimals (never
/// scientific notation) chosen from the magnitude.
struct DistanceAxis {
  double lo_mm = 0.0, hi_mm = 1.0;
  double per_mm = 1.0;  // displayed unit per millimetre (1 or 1000)
  int decimals = 3;
  bool micrometres = false;

  /// An axis from `lo_mm` to `hi_mm` with `ticks` evenly spaced labels: the
  /// fewest decimals (at least those of forValue(hi_mm)) that give every
  /// tick a different text. Non-finite or empty ranges give 0 to 1 mm.
  static DistanceAxis forRange(double lo_mm, double hi_mm, int ticks = 5);
  /// The unit and decimals for figures up to `max_mm`: millimetres with 3
  /// decimals from 0.1 mm up, otherwise micrometres with 3 significant digits
  /// of `max_mm` (at most 6 decimals).
  static DistanceAxis forValue(double max_mm);

  /// "mm" or "µm" (translated).
  QString unit() const;
  /// The number alone, in `locale` (decimal comma in French).
  QString number(double mm, const QLocale& locale) const;
  /// The number and its unit ("0,0300 µm").
  QString text(double mm, const QLocale& locale) const;
};

class ColourBar : public QWidget {
  Q_OBJECT
 public:
  explicit ColourBar(QWidget* parent = nullptr);
  /// Range in millimetres (the engine's colour range scaled to mm).
  void setRange(double lo_mm, double hi_mm);
  double lo() const { return lo_; }
  double hi() const { return hi_; }
  /// How the ticks are written (unit, decimals); the page writes its summary with it.
  const DistanceAxis& axis() const { return axis_; }
  QSize sizeHint() const override;
  QSize minimumSizeHint() const override;

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  static constexpr int kTicks = 5;
  double lo_ = 0, hi_ = 1;
  DistanceAxis axis_;
};

}  // namespace headscan::studio
