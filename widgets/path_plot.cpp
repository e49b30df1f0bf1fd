#include "widgets/path_plot.h"

#include <QFontMetrics>
#include <QLocale>
#include <QPainter>
#include <QPainterPath>
#include <algorithm>
#include <cmath>

namespace headscan::studio {

namespace {
constexpr double kMarginPx = 24.0;
}

PathPlot::PathPlot(QWidget* parent) : QWidget(parent) {
  setMinimumSize(320, 320);
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
}

void PathPlot::setPath(int index, const QString& name, const QColor& colour,
                       std::vector<QPointF> points, double width) {
  if (index >= int(paths_.size())) paths_.resize(std::size_t(index) + 1);
  paths_[std::size_t(index)] = {name, colour, std::move(points), width};
  update();
}

void PathPlot::clear() {
  paths_.clear();
  update();
}

std::size_t PathPlot::pointCount(int index) const {
  return index < int(paths_.size()) ? paths_[std::size_t(index)].points.size() : 0;
}

std::vector<QPointF> PathPlot::points(int index) const {
  return index < int(paths_.size()) ? paths_[std::size_t(index)].points : std::vector<QPointF>();
}

QRectF PathPlot::viewBox() const {
  double x0 = -extent_, x1 = extent_, y0 = -extent_, y1 = extent_;
  for (const Path& p : paths_)
    for (const QPointF& q : p.points) {
      x0 = std::min(x0, q.x());
      x1 = std::max(x1, q.x());
      y0 = std::min(y0, q.y());
      y1 = std::max(y1, q.y());
    }
  // Equal axes: widen the narrower side of the box to the widget's aspect,
  // keeping the data's centre at the widget's centre.
  const double w = std::max(1.0, width() - 2 * kMarginPx);
  const double h = std::max(1.0, height() - 2 * kMarginPx);
  const double scale = std::min(w / (x1 - x0), h / (y1 - y0));  // pixels per metre
  const QPointF c(0.5 * (x0 + x1), 0.5 * (y0 + y1));
  const double hw = 0.5 * width() / scale, hh = 0.5 * height() / scale;
  return QRectF(c.x() - hw, c.y() - hh, 2 * hw, 2 * hh);
}

QPointF PathPlot::toPixel(const QPointF& m) const {
  const QRectF box = viewBox();
  const double scale = width() / box.width();
  return QPointF((m.x() - box.left()) * scale, height() - (m.y() - box.top()) * scale);
}

void PathPlot::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.setRenderHint(QPainter::Antialiasing);
  p.fillRect(rect(), palette().color(QPalette::Base));
  const QRectF box = viewBox();
  const double scale = width() / box.width();
  auto map = [&](const QPointF& m) {
    return QPointF((m.x() - box.left()) * scale, height() - (m.y() - box.top()) * scale);
  };
  // Grid over the whole widget, on multiples of 0.5 m.
  p.setPen(QPen(palette().color(QPalette::Midlight), 1));
  for (double g = std::ceil(box.left() / 0.5) * 0.5; g <= box.right(); g += 0.5)
    p.drawLine(map({g, box.top()}), map({g, box.bottom()}));
  for (double g = std::ceil(box.top() / 0.5) * 0.5; g <= box.bottom(); g += 0.5)
    p.drawLine(map({box.left(), g}), map({box.right(), g}));
  // The subject at the centre.
  p.setPen(QPen(QColor(160, 120, 90), 1));
  p.setBrush(QColor(225, 185, 150));
  p.drawEllipse(map({0, 0}), 0.12 * scale, 0.12 * scale);
  p.setBrush(Qt::NoBrush);
  for (const Path& path : paths_) {
    if (path.points.empty()) continue;
    QPainterPath line(map(path.points.front()));
    for (const QPointF& q : path.points)
      line.lineTo(map(q));
    p.setPen(QPen(path.colour, path.width, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
    p.drawPath(line);
    p.setPen(Qt::NoPen);
    p.setBrush(path.colour);
    const double r = std::max(4.0, 0.5 * path.width + 1);
    p.drawEllipse(map(path.points.back()), r, r);
    p.setBrush(Qt::NoBrush);
  }
  // Legend and scale in boxes of their own, so a path under them stays readable.
  const QFontMetrics fm(font());
  const int row = fm.height() + 4;
  int legendWidth = 0, rows = 0;
  for (const Path& path : paths_)
    if (!path.points.empty()) {
      legendWidth = std::max(legendWidth, fm.horizontalAdvance(path.name));
      ++rows;
    }
  QColor panel = palette().color(QPalette::Base);
  panel.setAlpha(215);
  if (rows > 0) {
    const QRectF legend(6, 6, legendWidth + 48, rows * row + 6);
    p.fillRect(legend, panel);
    int i = 0;
    for (const Path& path : paths_) {
      if (path.points.empty()) continue;
      const double y = legend.top() + 3 + row * (i + 0.5);
      p.setPen(QPen(path.colour, std::min(path.width, 6.0), Qt::SolidLine, Qt::RoundCap));
      p.drawLine(QPointF(legend.left() + 8, y), QPointF(legend.left() + 34, y));
      p.setPen(palette().color(QPalette::Text));
      p.drawText(QRectF(legend.left() + 42, y - row / 2.0, legendWidth + 4, row),
                 Qt::AlignLeft | Qt::AlignVCenter, path.name);
      ++i;
    }
  }
  const QString grid = tr("grid %1 m").arg(locale().toString(0.5, 'f', 1));
  const QRectF label(6, height() - row - 6, fm.horizontalAdvance(grid) + 12, row);
  p.fillRect(label, panel);
  p.setPen(palette().color(QPalette::Text));
  p.drawText(label, Qt::AlignCenter, grid);
}

}  // namespace headscan::studio
