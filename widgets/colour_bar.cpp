#include "widgets/colour_bar.h"

#include <QLocale>
#include <QPainter>

#include "engine/compare/colormap.h"

namespace headscan::studio {

ColourBar::ColourBar(QWidget* parent) : QWidget(parent) {
  setSizePolicy(QSizePolicy::Fixed, QSizePolicy::Expanding);
}

void ColourBar::setRange(double lo_mm, double hi_mm) {
  lo_ = lo_mm;
  hi_ = hi_mm > lo_mm ? hi_mm : lo_mm + 1e-9;
  update();
}

void ColourBar::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.setRenderHint(QPainter::Antialiasing, false);
  const QFontMetrics fm = fontMetrics();
  const int top = fm.height() + 4, bottom = height() - fm.height() / 2 - 4;
  const int barW = 22, x0 = 6;
  p.drawText(QRect(0, 0, width(), fm.height()), Qt::AlignLeft | Qt::AlignVCenter, tr("mm"));
  for (int y = top; y <= bottom; ++y) {
    const double t = 1.0 - double(y - top) / std::max(1, bottom - top);
    const double v = lo_ + t * (hi_ - lo_);
    const Rgb8 c = compare::distanceColour(v, lo_, hi_);
    p.setPen(QColor(c.x(), c.y(), c.z()));
    p.drawLine(x0, y, x0 + barW, y);
  }
  p.setPen(palette().color(QPalette::WindowText));
  p.drawRect(x0, top, barW, bottom - top);
  const int ticks = 5;
  for (int i = 0; i < ticks; ++i) {
    const double t = double(i) / (ticks - 1);
    const int y = static_cast<int>(bottom - t * (bottom - top));
    const double v = lo_ + t * (hi_ - lo_);
    p.drawLine(x0 + barW, y, x0 + barW + 4, y);
    const double span = hi_ - lo_;
    // Enough digits that neighbouring ticks differ, also for sub-micron ranges.
    const QString text = span < 0.01
                             ? QLocale().toString(v, 'g', 3)
                             : QLocale().toString(v, 'f', span < 1.0 ? 3 : (span < 10.0 ? 2 : 1));
    p.drawText(QRect(x0 + barW + 7, y - fm.height() / 2, width() - barW - x0 - 7, fm.height()),
               Qt::AlignLeft | Qt::AlignVCenter, text);
  }
}

}  // namespace headscan::studio
