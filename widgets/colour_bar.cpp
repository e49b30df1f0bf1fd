#include "widgets/colour_bar.h"

#include <QPainter>
#include <algorithm>
#include <cmath>

#include "engine/compare/colormap.h"

namespace headscan::studio {

DistanceAxis DistanceAxis::forValue(double max_mm) {
  DistanceAxis a;
  const double m = std::abs(max_mm);
  if (std::isfinite(m) && m > 0.0 && m < 0.1) {
    a.micrometres = true;
    a.per_mm = 1000.0;
    // Three significant digits of the largest value: 0.0321 µm, 4.56 µm, 45.6 µm.
    const double um = m * 1000.0;
    a.decimals = std::clamp(2 - static_cast<int>(std::floor(std::log10(um))), 0, 6);
  }
  return a;
}

DistanceAxis DistanceAxis::forRange(double lo_mm, double hi_mm, int ticks) {
  if (!std::isfinite(lo_mm) || !std::isfinite(hi_mm) || !(hi_mm > lo_mm)) {
    lo_mm = 0.0;
    hi_mm = 1.0;
  }
  DistanceAxis a = forValue(std::max(std::abs(lo_mm), std::abs(hi_mm)));
  a.lo_mm = lo_mm;
  a.hi_mm = hi_mm;
  ticks = std::max(2, ticks);
  const double step = (hi_mm - lo_mm) * a.per_mm / (ticks - 1);
  // The fewest decimals at which every tick is written within 1% of the step
  // between ticks, so that neighbouring ticks differ and none is rounded away.
  for (int d = 0; d <= 8; ++d) {
    a.decimals = d;
    const double q = std::pow(10.0, d);
    bool exact = true;
    for (int i = 0; i < ticks && exact; ++i) {
      const double v = (lo_mm + (hi_mm - lo_mm) * i / (ticks - 1)) * a.per_mm;
      exact = std::abs(std::round(v * q) / q - v) <= 0.01 * step;
    }
    if (exact) break;
  }
  return a;
}

QString DistanceAxis::unit() const {
  return micrometres ? ColourBar::tr("µm") : ColourBar::tr("mm");
}

QString DistanceAxis::number(double mm, const QLocale& locale) const {
  return locale.toString(mm * per_mm, 'f', decimals);
}

QString DistanceAxis::text(double mm, const QLocale& locale) const {
  return QStringLiteral("%1 %2").arg(number(mm, locale), unit());
}

ColourBar::ColourBar(QWidget* parent) : QWidget(parent) {
  setSizePolicy(QSizePolicy::Fixed, QSizePolicy::Expanding);
  axis_ = DistanceAxis::forRange(lo_, hi_, kTicks);
}

void ColourBar::setRange(double lo_mm, double hi_mm) {
  axis_ = DistanceAxis::forRange(lo_mm, hi_mm, kTicks);
  lo_ = axis_.lo_mm;
  hi_ = axis_.hi_mm;
  updateGeometry();  // the labels' width follows the decimals
  update();
}

QSize ColourBar::sizeHint() const {
  const QFontMetrics fm = fontMetrics();
  int labels = fm.horizontalAdvance(axis_.unit());
  for (int i = 0; i < kTicks; ++i)
    labels = std::max(
        labels, fm.horizontalAdvance(axis_.number(lo_ + (hi_ - lo_) * i / (kTicks - 1), locale())));
  return {6 + 22 + 7 + labels + 6, 320};
}

QSize ColourBar::minimumSizeHint() const {
  return {sizeHint().width(), 160};
}

void ColourBar::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.setRenderHint(QPainter::Antialiasing, false);
  const QFontMetrics fm = fontMetrics();
  const int top = fm.height() + 4, bottom = height() - fm.height() / 2 - 4;
  const int barW = 22, x0 = 6;
  p.drawText(QRect(0, 0, width(), fm.height()), Qt::AlignLeft | Qt::AlignVCenter, axis_.unit());
  for (int y = top; y <= bottom; ++y) {
    const double t = 1.0 - double(y - top) / std::max(1, bottom - top);
    const double v = lo_ + t * (hi_ - lo_);
    const Rgb8 c = compare::distanceColour(v, lo_, hi_);
    p.setPen(QColor(c.x(), c.y(), c.z()));
    p.drawLine(x0, y, x0 + barW, y);
  }
  p.setPen(palette().color(QPalette::WindowText));
  p.drawRect(x0, top, barW, bottom - top);
  for (int i = 0; i < kTicks; ++i) {
    const double t = double(i) / (kTicks - 1);
    const int y = static_cast<int>(bottom - t * (bottom - top));
    p.drawLine(x0 + barW, y, x0 + barW + 4, y);
    p.drawText(QRect(x0 + barW + 7, y - fm.height() / 2, width() - barW - x0 - 7, fm.height()),
               Qt::AlignLeft | Qt::AlignVCenter, axis_.number(lo_ + t * (hi_ - lo_), locale()));
  }
}

}  // namespace headscan::studio
