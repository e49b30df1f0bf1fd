#pragma once
// A top view of robot paths on the floor (metres, equal axes, 0.5 m grid):
// one polyline per source (odometry, IMU heading, truth) with a legend.

#include <QColor>
#include <QPointF>
#include <QString>
#include <QWidget>
#include <vector>

namespace headscan::studio {

class PathPlot : public QWidget {
  Q_OBJECT
 public:
  explicit PathPlot(QWidget* parent = nullptr);
  /// Sets (or adds) the path named `name`.
  void setPath(int index, const QString& name, const QColor& colour, std::vector<QPointF> points);
  void clear();
  /// Keeps the view round this box (metres) even while paths are short.
  void setExtent(double half_width_m) {
    extent_ = half_width_m;
    update();
  }
  std::size_t pointCount(int index) const;
  QSize sizeHint() const override { return {560, 560}; }

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  struct Path {
    QString name;
    QColor colour;
    std::vector<QPointF> points;
  };
  std::vector<Path> paths_;
  double extent_ = 1.5;
};

}  // namespace headscan::studio
