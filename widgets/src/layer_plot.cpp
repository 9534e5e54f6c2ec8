// SPDX-License-Identifier: GPL-3.0-or-later
#include "hf/widgets/layer_plot.h"

#include <QPaintEvent>
#include <QPainter>
#include <QPainterPath>
#include <algorithm>
#include <utility>

#include "hf/widgets/layer_player.h"

namespace hf::widgets {
namespace {

const QColor kBarColour(170, 190, 215);
const QColor kCurveColour(40, 60, 130);
const QColor kStopColour(150, 150, 155);
const QColor kMarkColour(214, 39, 40);  // the field panel's highlight of the newest layer
constexpr double kMargin = 4.0;

}  // namespace

LayerPlot::LayerPlot(QWidget* parent) : QWidget(parent) {
  setObjectName("stats.layerPlot");
  setToolTip(tr("Bars: nodes set in each layer of equation (1). Curve: their mean |v|, "
                "falling by σ per layer. Dashed: s, where hair stops. Red: the layer shown."));
}

LayerPlot::~LayerPlot() = default;

QSize LayerPlot::sizeHint() const { return {260, 130}; }
QSize LayerPlot::minimumSizeHint() const { return {160, 90}; }

void LayerPlot::setLayers(std::vector<FillLayer> layers, double stop) {
  layers_ = std::move(layers);
  stop_ = stop;
  if (current_ >= pointCount()) current_ = -1;
  update();
}

void LayerPlot::setCurrentLayer(std::int32_t k) {
  current_ = (k < 0 || k == kAllLayers || k >= pointCount()) ? -1 : k;
  update();
}

QRectF LayerPlot::plotArea() const {
  const QFontMetrics metrics = fontMetrics();
  const double left = metrics.horizontalAdvance(QStringLiteral("00000")) + kMargin;
  const double right = metrics.horizontalAdvance(QStringLiteral("0.00")) + 2 * kMargin;
  const double top = metrics.height() + kMargin;
  const double bottom = metrics.height() + kMargin;
  return QRectF(left, top, std::max(1.0, width() - left - right),
                std::max(1.0, height() - top - bottom));
}

double LayerPlot::largestMagnitude() const {
  double largest = stop_;
  for (const FillLayer& layer : layers_) largest = std::max(largest, layer.meanMagnitude);
  return largest > 0.0 ? largest : 1.0;
}

std::vector<QPointF> LayerPlot::curvePoints() const {
  std::vector<QPointF> points;
  if (layers_.empty()) return points;
  const QRectF area = plotArea();
  const double slot = area.width() / static_cast<double>(layers_.size());
  const double top = largestMagnitude();
  points.reserve(layers_.size());
  for (std::size_t k = 0; k < layers_.size(); ++k) {
    const double x = area.left() + (static_cast<double>(k) + 0.5) * slot;
    const double y = area.bottom() - area.height() * layers_[k].meanMagnitude / top;
    points.emplace_back(x, y);
  }
  return points;
}

void LayerPlot::paintEvent(QPaintEvent* /*event*/) {
  QPainter painter(this);
  painter.setRenderHint(QPainter::Antialiasing);
  painter.fillRect(rect(), palette().base());
  const QRectF area = plotArea();
  painter.setPen(palette().mid().color());
  painter.drawRect(area);
  if (layers_.empty()) {
    painter.setPen(palette().placeholderText().color());
    painter.drawText(area, Qt::AlignCenter, tr("no field"));
    return;
  }
  const double slot = area.width() / static_cast<double>(layers_.size());
  std::int64_t most = 1;
  for (const FillLayer& layer : layers_) most = std::max(most, layer.nodes);

  // Nodes per layer: bars on the left axis.
  for (std::size_t k = 0; k < layers_.size(); ++k) {
    const double h = area.height() * static_cast<double>(layers_[k].nodes) /
                     static_cast<double>(most);
    const QRectF bar(area.left() + static_cast<double>(k) * slot + 0.1 * slot,
                     area.bottom() - h, std::max(1.0, 0.8 * slot), h);
    painter.fillRect(bar, kBarColour);
  }
  const double top = largestMagnitude();
  // s: the level below which hair stops.
  if (stop_ > 0.0 && stop_ <= top) {
    const double y = area.bottom() - area.height() * stop_ / top;
    painter.setPen(QPen(kStopColour, 1.0, Qt::DashLine));
    painter.drawLine(QPointF(area.left(), y), QPointF(area.right(), y));
    painter.drawText(QPointF(area.right() + kMargin, y + fontMetrics().ascent() / 2.0),
                     QStringLiteral("s"));
  }
  // The current layer.
  if (current_ >= 0) {
    const double x = area.left() + (current_ + 0.5) * slot;
    painter.setPen(QPen(kMarkColour, 2.0));
    painter.drawLine(QPointF(x, area.top()), QPointF(x, area.bottom()));
  }
  // Mean |v| per layer: the curve on the right axis.
  const std::vector<QPointF> points = curvePoints();
  QPainterPath path(points.front());
  for (std::size_t k = 1; k < points.size(); ++k) path.lineTo(points[k]);
  painter.setPen(QPen(kCurveColour, 1.8));
  painter.drawPath(path);
  painter.setBrush(kCurveColour);
  const double dot = std::clamp(slot * 0.25, 1.0, 2.5);
  for (const QPointF& p : points) painter.drawEllipse(p, dot, dot);

  // Axes: node count on the left, |v| on the right, layers below.
  painter.setPen(palette().text().color());
  const QFontMetrics metrics = fontMetrics();
  painter.drawText(QRectF(0, area.top() - metrics.height(), area.left() - kMargin, metrics.height()),
                   Qt::AlignRight | Qt::AlignVCenter, QString::number(most));
  painter.drawText(QRectF(0, area.bottom() - metrics.height(), area.left() - kMargin,
                          metrics.height()),
                   Qt::AlignRight | Qt::AlignVCenter, QStringLiteral("0"));
  painter.drawText(QRectF(area.left(), 0, area.width(), metrics.height()),
                   Qt::AlignLeft | Qt::AlignVCenter, tr("nodes"));
  painter.setPen(kCurveColour);
  painter.drawText(QRectF(area.left(), 0, area.width(), metrics.height()),
                   Qt::AlignRight | Qt::AlignVCenter, tr("mean |v|"));
  painter.drawText(QPointF(area.right() + kMargin, area.top() + metrics.ascent() / 2.0),
                   QString::number(top, 'f', 2));
  painter.setPen(palette().text().color());
  painter.drawText(QRectF(area.left(), area.bottom(), area.width(), metrics.height() + kMargin),
                   Qt::AlignLeft | Qt::AlignVCenter, QStringLiteral("0"));
  painter.drawText(QRectF(area.left(), area.bottom(), area.width(), metrics.height() + kMargin),
                   Qt::AlignRight | Qt::AlignVCenter,
                   tr("layer %1").arg(layers_.size() - 1));
}

}  // namespace hf::widgets
