// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QWidget>
#include <cstdint>
#include <vector>

#include "hf/field/fill_layers.h"

namespace hf::widgets {

// === Layer plot

/// \brief A small plot of equation (1)'s fill, one point per layer: nodes set in the layer as
/// bars (left axis) and their mean |v| as a curve (right axis), where the σ decay of equation
/// (1) shows as a falling curve. A dashed line marks s (hair stops below it) and a vertical
/// line the layer the field panel shows.
///
/// Painted with QPainter; read-only. Its objectName is `stats.layerPlot`.
class LayerPlot : public QWidget {
  Q_OBJECT

 public:
  explicit LayerPlot(QWidget* parent = nullptr);
  ~LayerPlot() override;

  /// \brief Plots `layers` (layer 0 first) with the stop level `stop` (s of §1.2).
  void setLayers(std::vector<FillLayer> layers, double stop);
  /// \brief Marks layer `k` (kAllLayers or a negative `k`: no mark).
  void setCurrentLayer(std::int32_t k);
  /// \brief The marked layer, or -1.
  std::int32_t currentLayer() const noexcept { return current_; }
  /// \brief Points on the |v| curve: one per layer.
  int pointCount() const noexcept { return static_cast<int>(layers_.size()); }
  /// \brief The plotted layers.
  const std::vector<FillLayer>& layers() const noexcept { return layers_; }
  /// \brief The mean-|v| curve's points in widget pixels, layer 0 first.
  std::vector<QPointF> curvePoints() const;

  QSize sizeHint() const override;
  QSize minimumSizeHint() const override;

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  QRectF plotArea() const;
  double largestMagnitude() const;

  std::vector<FillLayer> layers_;
  double stop_ = 0.0;
  std::int32_t current_ = -1;
};

}  // namespace hf::widgets
