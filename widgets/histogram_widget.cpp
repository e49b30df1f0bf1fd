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
                              double lo_mm, double hi_mm) {
  counts_ = std::move(counts);
  lower_ = lower_mm;
  bin_ = bin_mm;
  lo_ = lo_mm;
  hi_ = hi_mm;
  update();
}

void HistogramWidget::paintEvent(QPaintEvent*) {
  QPainter p(this);
  const QFontMetrics fm = fontMetrics();
  const QRect area(fm.horizontalAdvance(QStringLiteral("00000")) + 8, fm.height() + 4,
                   width() - fm.horizontalAdvance(QStringLiteral("00000")) - 16,
                   height() - 2 * fm.height() - 14);
  p.fillRect(rect(), palette().color(QPalette::Base));
  p.setPen(palette().color(QPalette::Text));
  p.drawText(QRect(0, 0, width(), fm.height()), Qt::AlignHCenter,
             tr("Distance histogram (A → B), samples per bin"));
  if (counts_.empty() || area.width() < 10 || area.height() < 10) {
    p.drawText(area, Qt::AlignCenter, tr("No data yet"));
    return;
  }
  const std::size_t top =
      std::max<std::size_t>(1, *std::max_element(counts_.begin(), counts_.end()));
  const double w = double(area.width()) / counts_.size();
  for (std::size_t i = 0; i < counts_.size(); ++i) {
    const double h = double(counts_[i]) / top * area.height();
    const double centre = lower_ + (i + 0.5) * bin_;
    const Rgb8 c = compare::distanceColour(centre, lo_, hi_);
    p.fillRect(QRectF(area.left() + i * w, area.bottom() - h, std::max(1.0, w - 1), h),
               QColor(c.x(), c.y(), c.z()));
  }
  p.setPen(palette().color(QPalette::Text));
  p.drawLine(area.bottomLeft(), area.bottomRight());
  p.drawLine(area.bottomLeft(), area.topLeft());
  p.drawText(QRect(0, area.top() - fm.height() / 2, area.left() - 4, fm.height()), Qt::AlignRight,
             QLocale().toString(qulonglong(top)));
  p.drawText(QRect(0, area.bottom() - fm.height() / 2, area.left() - 4, fm.height()),
             Qt::AlignRight, QStringLiteral("0"));
  const double upper = lower_ + bin_ * counts_.size();
  auto fmt = [&](double v) {
    const double span = upper - lower_;
    return span < 0.01 ? QLocale().toString(v, 'g', 3)
                       : QLocale().toString(v, 'f', span < 1.0 ? 3 : 2);
  };
  p.drawText(QRect(area.left() - 20, area.bottom() + 3, 80, fm.height()), Qt::AlignLeft,
             fmt(lower_));
  p.drawText(QRect(area.right() - 200, area.bottom() + 3, 200, fm.height()), Qt::AlignRight,
             tr("%1 mm").arg(fmt(upper)));
}

}  // namespace headscan::studio
