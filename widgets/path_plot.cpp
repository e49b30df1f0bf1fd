#include "widgets/path_plot.h"

#include <QPainter>
#include <QPainterPath>
#include <cmath>

namespace headscan::studio {

PathPlot::PathPlot(QWidget* parent) : QWidget(parent) {
  setMinimumSize(320, 320);
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
}

void PathPlot::setPath(int index, const QString& name, const QColor& colour,
                       std::vector<QPointF> points) {
  if (index >= int(paths_.size())) paths_.resize(std::size_t(index) + 1);
  paths_[std::size_t(index)] = {name, colour, std::move(points)};
  update();
}

void PathPlot::clear() {
  paths_.clear();
  update();
}

std::size_t PathPlot::pointCount(int index) const {
  return index < int(paths_.size()) ? paths_[std::size_t(index)].points.size() : 0;
}

void PathPlot::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.setRenderHint(QPainter::Antialiasing);
  p.fillRect(rect(), palette().color(QPalette::Base));
  const double side = std::min(width(), height()) - 40.0;
  const double scale = side / (2 * extent_);
  const QPointF centre(width() / 2.0, height() / 2.0);
  auto map = [&](const QPointF& m) {
    return QPointF(centre.x() + m.x() * scale, centre.y() - m.y() * scale);
  };
  p.setPen(QPen(palette().color(QPalette::Mid), 1));
  for (double g = -std::floor(extent_ / 0.5) * 0.5; g <= extent_ + 1e-9; g += 0.5) {
    p.drawLine(map({g, -extent_}), map({g, extent_}));
    p.drawLine(map({-extent_, g}), map({extent_, g}));
  }
  p.setPen(QPen(palette().color(QPalette::Text), 1));
  p.drawText(QRectF(4, height() - 20, 200, 18), Qt::AlignLeft, tr("grid 0.5 m"));
  // The subject at the centre.
  p.setBrush(QColor(225, 185, 150));
  p.drawEllipse(map({0, 0}), 0.12 * scale, 0.12 * scale);
  p.setBrush(Qt::NoBrush);
  int legend = 0;
  for (const Path& path : paths_) {
    if (path.points.empty()) continue;
    QPainterPath line(map(path.points.front()));
    for (const QPointF& q : path.points)
      line.lineTo(map(q));
    p.setPen(QPen(path.colour, 2));
    p.drawPath(line);
    p.setBrush(path.colour);
    p.drawEllipse(map(path.points.back()), 4, 4);
    p.setBrush(Qt::NoBrush);
    p.drawLine(QPointF(12, 14 + 18 * legend), QPointF(36, 14 + 18 * legend));
    p.setPen(palette().color(QPalette::Text));
    p.drawText(QRectF(42, 5 + 18 * legend, width() - 50, 18), Qt::AlignLeft | Qt::AlignVCenter,
               path.name);
    ++legend;
  }
}

}  // namespace headscan::studio
