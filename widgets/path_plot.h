#pragma once
// A top view of robot paths on the floor (metres, equal axes, 0.5 m grid):
// one polyline per source (odometry, hardware pose, truth) with a legend.
// The view is fitted to the paths and centred on them, never smaller than
// the extent asked for (the planned circle), so a path that wanders off is
// still drawn whole.

#include <QColor>
#include <QPointF>
#include <QRectF>
#include <QString>
#include <QWidget>
#include <vector>

namespace headscan::studio {

class PathPlot : public QWidget {
  Q_OBJECT
 public:
  explicit PathPlot(QWidget* parent = nullptr);
  /// Sets (or adds) path `index`; paths are drawn in index order (the first under the rest),
  /// `width` pixels wide.
  void setPath(int index, const QString& name, const QColor& colour, std::vector<QPointF> points,
               double width = 2.0);
  void clear();
  /// The view always holds the square of this half width (metres) round the origin.
  void setExtent(double half_width_m) {
    extent_ = half_width_m;
    update();
  }
  double extent() const { return extent_; }
  std::size_t pointCount(int index) const;
  /// The points of path `index` (empty when there is none).
  std::vector<QPointF> points(int index) const;
  /// The box (metres) the view shows: the paths and the extent's square,
  /// with a margin; equal axes, so its aspect follows the widget's.
  QRectF viewBox() const;
  /// Widget pixel of a floor point (metres) under viewBox().
  QPointF toPixel(const QPointF& metres) const;
  QSize sizeHint() const override { return {560, 560}; }

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  struct Path {
    QString name;
    QColor colour;
    std::vector<QPointF> points;
    double width = 2.0;
  };
  std::vector<Path> paths_;
  double extent_ = 1.5;
};

}  // namespace headscan::studio
