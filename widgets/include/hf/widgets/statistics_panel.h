// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QWidget>
#include <array>

#include "hf/field/vector_field.h"
#include "hf/pipeline.h"
#include "hf/widgets/hair_viewport.h"

class QGridLayout;
class QGroupBox;
class QLabel;
class QProgressBar;

namespace hf::widgets {

class LayerPlot;

// === Statistics panel

/// \brief What the last run produced and what it cost: wisp, strand and node counts, the grid
/// and how much of it the field reached, the layers of equation (1)'s fill (nodes and mean |v|
/// per layer as a `LayerPlot`, with the layer the field panel shows marked), a histogram of why
/// strands stopped, and the seconds of each stage (greyed when the stage came from the
/// pipeline's cache), plus the last frame time.
///
/// Read-only; it keeps no reference to the result. Value labels are named `stats.<what>`
/// (`stats.strands`, `stats.nodes`, `stats.stop.weak_field`, `stats.stage.field`, ...).
class StatisticsPanel : public QWidget {
  Q_OBJECT

 public:
  /// \brief Every value empty ("–").
  explicit StatisticsPanel(QWidget* parent = nullptr);
  ~StatisticsPanel() override;

  /// \brief Shows the counts and times of `result`, which took `wallSeconds` end to end.
  void setResult(const PipelineResult& result, double wallSeconds);
  /// \brief Marks fill layer `k` on the layer plot and describes it in `stats.layer`
  /// (kAllLayers: no mark, the layer count).
  void setCurrentFillLayer(std::int32_t k);
  /// \brief The plot of the fill's layers (empty without a field).
  LayerPlot* layerPlot() const noexcept { return layerPlot_; }
  /// \brief Shows the time of the last rendered frame, milliseconds.
  void setFrameTime(double milliseconds);
  /// \brief Empties every value.
  void clear();
  /// \brief The text shown for `key` ("strands", "nodes", "stop.weak_field", "stage.field",
  /// "total", ...), or an empty string for an unknown key.
  QString valueText(const QString& key) const;

 private:
  QLabel* value(const QString& key) const;

  std::array<QProgressBar*, kStopReasonCount> stopBars_{};
  std::array<QLabel*, kStageCount> stageLabels_{};
  QLabel* frame_ = nullptr;
  LayerPlot* layerPlot_ = nullptr;
};

// === Inspector panel

/// \brief Shows what the probe and pick tools report: the field at a point (v(p), |v|, the
/// nearest node's vector, whether a curve constrained it and which, its layer of equation (1)),
/// and a picked strand (its wisp, master or member, node count and stop reason).
///
/// Read-only; value labels are named `inspector.<what>` (`inspector.magnitude`,
/// `inspector.constrained`, `inspector.wisp`, ...).
class InspectorPanel : public QWidget {
  Q_OBJECT

 public:
  /// \brief Every value empty ("–").
  explicit InspectorPanel(QWidget* parent = nullptr);
  ~InspectorPanel() override;

  /// \brief Shows `probe`; `curveName` describes the constraining curve ("#2 straight"), if any.
  void showProbe(const FieldProbe& probe, const QString& curveName);
  /// \brief Shows a picked strand.
  void showStrand(const StrandReport& report);
  /// \brief Empties both sections.
  void clear();
  /// \brief The text shown for `key` ("magnitude", "vector", "constrained", "hops", "wisp",
  /// "nodes", "stop", ...), or an empty string for an unknown key.
  QString valueText(const QString& key) const;

 private:
  QLabel* value(const QString& key) const;

  QGroupBox* probeBox_ = nullptr;
  QGroupBox* strandBox_ = nullptr;
};

}  // namespace hf::widgets
