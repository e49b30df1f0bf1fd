#include "widgets/histogram_widget.h"

#include <QLocale>
#include <QPainter>
#include <algorithm>

#include "engine/compare/colormap.h"

namespace headscan::studio {

HistogramWidget::HistogramWidget(QWidget* parent) : QWidget(parent) {
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
}

void HistogramWidget::setData(std::vector<std::size_t> counts, double lower_mm, double bin_mm,
                              const DistanceAxis& axis) {
  counts_ = std::move(counts);
  lower_ = lower_mm;
  bin_ = bin_mm;
  axis_ = axis;
  const int n = int(beyondAxis());
  // Two strings for the two English forms (no translator picks them in English).
  setToolTip(n == 0   ? QString()
             : n == 1 ? tr("%n sample beyond %1 (the last bar)", nullptr, n).arg(axisEndText())
                      : tr("%n samples beyond %1 (the last bar)", nullptr, n).arg(axisEndText()));
  update();
}

std::size_t HistogramWidget::beyondAxis() const {
  std::size_t n = 0;
  for (std::size_t i = 0; i < counts_.size(); ++i)
    if (lower_ + i * bin_ >= axis_.hi_mm * (1 - 1e-12)) n += counts_[i];
  return n;
}

QString HistogramWidget::axisEndText() const {
  return axis_.text(axis_.hi_mm, locale());
}

void HistogramWidget::paintEvent(QPaintEvent*) {
  QPainter p(this);
  const QFontMetrics fm = fontMetrics();
  const QLocale loc = locale();
  const std::size_t beyond = beyondAxis();
  std::size_t top = 1;
  for (std::size_t i = 0; i < counts_.size(); ++i)
    if (lower_ + i * bin_ < axis_.hi_mm * (1 - 1e-12)) top = std::max(top, counts_[i]);
  top = std::max(top, beyond);
  const int left = fm.horizontalAdvance(loc.toString(qulonglong(top))) + 10;
  const int overflowW = beyond ? 12 : 0;
  const int right = fm.horizontalAdvance(axisEndText()) / 2 + 8 + overflowW;
  const QRect area(left, fm.height() + 6, width() - left - right, height() - 2 * fm.height() - 16);
  p.fillRect(rect(), palette().color(QPalette::Base));
  p.setPen(palette().color(QPalette::Text));
  p.drawText(QRect(0, 0, width(), fm.height()), Qt::AlignHCenter,
             tr("Distance histogram (A → B), samples per bin"));
  if (counts_.empty() || area.width() < 10 || area.height() < 10 || !(bin_ > 0)) {
    p.drawText(area, Qt::AlignCenter, tr("No data yet"));
    return;
  }
  const double lo = axis_.lo_mm, hi = axis_.hi_mm;
  auto xOf = [&](double mm) { return area.left() + (mm - lo) / (hi - lo) * area.width(); };
  auto colour = [&](double mm) {
    const Rgb8 c = compare::distanceColour(mm, lo, hi);
    return QColor(c.x(), c.y(), c.z());
  };
  for (std::size_t i = 0; i < counts_.size(); ++i) {
    const double a = lower_ + i * bin_, b = std::min(hi, a + bin_);
    if (a >= hi * (1 - 1e-12)) continue;  // in the overflow bar
    const double h = double(counts_[i]) / top * area.height();
    const double x0 = xOf(std::max(lo, a)), x1 = xOf(b);
    p.fillRect(QRectF(x0, area.bottom() - h, std::max(1.0, x1 - x0 - 1), h), colour(0.5 * (a + b)));
  }
  if (beyond) {
    const double h = double(beyond) / top * area.height();
    p.fillRect(QRectF(area.right() + 4, area.bottom() - h, overflowW - 4, h), colour(hi));
  }
  p.setPen(palette().color(QPalette::Text));
  p.drawLine(area.bottomLeft(), area.bottomRight());
  p.drawLine(area.bottomLeft(), area.topLeft());
  p.drawText(QRect(0, area.top() - fm.height() / 2, area.left() - 4, fm.height()), Qt::AlignRight,
             loc.toString(qulonglong(top)));
  p.drawText(QRect(0, area.bottom() - fm.height() / 2, area.left() - 4, fm.height()),
             Qt::AlignRight, loc.toString(0));
  // Ticks at the ends and the middle, written as the colour bar writes them.
  const int mid = static_cast<int>(xOf(0.5 * (lo + hi)));
  p.drawLine(mid, area.bottom(), mid, area.bottom() + 3);
  p.drawLine(area.right(), area.bottom(), area.right(), area.bottom() + 3);
  const int w = area.width() / 2;
  p.drawText(QRect(area.left() - w / 2, area.bottom() + 4, w, fm.height()), Qt::AlignHCenter,
             axis_.number(lo, loc));
  p.drawText(QRect(mid - w / 2, area.bottom() + 4, w, fm.height()), Qt::AlignHCenter,
             axis_.number(0.5 * (lo + hi), loc));
  p.drawText(QRect(area.right() - w / 2, area.bottom() + 4, w, fm.height()), Qt::AlignHCenter,
             axisEndText());
}

}  // namespace headscan::studio
