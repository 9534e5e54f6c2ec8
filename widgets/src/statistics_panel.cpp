// SPDX-License-Identifier: GPL-3.0-or-later
#include "hf/widgets/statistics_panel.h"

#include <QFontDatabase>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QLabel>
#include <QLocale>
#include <QProgressBar>
#include <QVBoxLayout>
#include <algorithm>

#include "hf/field/fill_layers.h"
#include "hf/io/statistics.h"
#include "hf/widgets/field_layers.h"
#include "hf/widgets/layer_plot.h"
#include "value_text.h"

namespace hf::widgets {
namespace {

using detail::valueLabel;
using detail::vectorText;

QString readableStopReason(StopReason reason) {
  switch (reason) {
    case StopReason::WeakField:
      return StatisticsPanel::tr("Weak field (|v| < s)");
    case StopReason::MaxNodes:
      return StatisticsPanel::tr("Max nodes");
    case StopReason::LeftGrid:
      return StatisticsPanel::tr("Left the grid");
    case StopReason::Collision:
      return StatisticsPanel::tr("Collision");
    case StopReason::MemberLength:
      return StatisticsPanel::tr("Member length");
    case StopReason::Cut:
      return StatisticsPanel::tr("Cut");
  }
  return {};
}

QString readableStage(Stage stage) {
  QString name = QString::fromLatin1(stageName(stage));
  if (!name.isEmpty()) name[0] = name[0].toUpper();
  return name;
}

QString count(std::size_t n) { return QLocale().toString(static_cast<qulonglong>(n)); }

QString milliseconds(double seconds) {
  const double ms = 1000.0 * seconds;
  return ms < 10.0 ? QStringLiteral("%1 ms").arg(ms, 0, 'f', 2)
                   : QStringLiteral("%1 ms").arg(ms, 0, 'f', 0);
}

}  // namespace

StatisticsPanel::StatisticsPanel(QWidget* parent) : QWidget(parent) {
  auto* counts = new QGroupBox(tr("Hair"));
  auto* countForm = new QFormLayout(counts);
  countForm->addRow(tr("Wisps"), valueLabel("stats.wisps"));
  countForm->addRow(tr("Master strands"), valueLabel("stats.masters"));
  countForm->addRow(tr("Member strands"), valueLabel("stats.members"));
  countForm->addRow(tr("Strands"), valueLabel("stats.strands"));
  countForm->addRow(tr("Nodes"), valueLabel("stats.nodes"));
  countForm->addRow(tr("Curves"), valueLabel("stats.curves"));

  auto* grid = new QGroupBox(tr("Field grid"));
  auto* gridForm = new QFormLayout(grid);
  gridForm->addRow(tr("Nodes"), valueLabel("stats.grid"));
  gridForm->addRow(tr("Constrained"), valueLabel("stats.constrained"));
  gridForm->addRow(tr("Reached"), valueLabel("stats.reached"));
  gridForm->addRow(tr("Inside head"), valueLabel("stats.blocked"));

  auto* layers = new QGroupBox(tr("Layers of equation (1)"));
  auto* layerBox = new QVBoxLayout(layers);
  layerPlot_ = new LayerPlot;
  layerBox->addWidget(layerPlot_);
  auto* layerText = valueLabel("stats.layer");
  layerText->setAlignment(Qt::AlignLeft | Qt::AlignVCenter);
  layerText->setWordWrap(true);
  layerBox->addWidget(layerText);

  auto* stops = new QGroupBox(tr("Why strands stopped"));
  auto* stopGrid = new QGridLayout(stops);
  stopGrid->setColumnStretch(1, 1);
  for (int i = 0; i < kStopReasonCount; ++i) {
    const auto reason = static_cast<StopReason>(i);
    auto* bar = new QProgressBar;
    bar->setObjectName(QStringLiteral("stats.stop.") + stopReasonName(reason));
    bar->setRange(0, 1);
    bar->setValue(0);
    bar->setTextVisible(false);
    bar->setMaximumHeight(fontMetrics().height() - 2);
    stopBars_[static_cast<std::size_t>(i)] = bar;
    stopGrid->addWidget(new QLabel(readableStopReason(reason)), i, 0);
    stopGrid->addWidget(bar, i, 1);
    stopGrid->addWidget(valueLabel(QStringLiteral("stats.stopcount.") + stopReasonName(reason)), i,
                        2);
  }

  auto* times = new QGroupBox(tr("Last run"));
  auto* timeGrid = new QGridLayout(times);
  timeGrid->setColumnStretch(1, 1);
  for (int s = 0; s < kStageCount; ++s) {
    const auto stage = static_cast<Stage>(s);
    auto* name = new QLabel(readableStage(stage));
    stageLabels_[static_cast<std::size_t>(s)] = name;
    timeGrid->addWidget(name, s, 0);
    timeGrid->addWidget(valueLabel(QStringLiteral("stats.stage.") + stageName(stage)), s, 1);
  }
  auto* totalName = new QLabel(QStringLiteral("<b>%1</b>").arg(tr("Total")));
  timeGrid->addWidget(totalName, kStageCount, 0);
  timeGrid->addWidget(valueLabel("stats.total"), kStageCount, 1);
  timeGrid->addWidget(new QLabel(tr("Wall clock")), kStageCount + 1, 0);
  timeGrid->addWidget(valueLabel("stats.wall"), kStageCount + 1, 1);
  timeGrid->addWidget(new QLabel(tr("Frame")), kStageCount + 2, 0);
  frame_ = valueLabel("stats.frame");
  timeGrid->addWidget(frame_, kStageCount + 2, 1);
  times->setToolTip(tr("Seconds per stage of the last run; greyed stages came from the cache"));

  auto* layout = new QVBoxLayout(this);
  layout->addWidget(counts);
  layout->addWidget(grid);
  layout->addWidget(layers);
  layout->addWidget(stops);
  layout->addWidget(times);
  layout->addStretch(1);
}

StatisticsPanel::~StatisticsPanel() = default;

QLabel* StatisticsPanel::value(const QString& key) const {
  return findChild<QLabel*>(QStringLiteral("stats.") + key);
}

QString StatisticsPanel::valueText(const QString& key) const {
  const QLabel* label = value(key);
  return label ? label->text() : QString();
}

void StatisticsPanel::setResult(const PipelineResult& result, double wallSeconds) {
  const RunStatistics stats = statisticsOf(result);
  value("wisps")->setText(count(stats.wisps));
  value("masters")->setText(count(stats.masters));
  value("members")->setText(count(stats.members));
  value("strands")->setText(count(stats.strands));
  value("nodes")->setText(count(stats.nodes));
  value("curves")->setText(count(stats.curves));

  if (result.field) {
    const FieldStatistics& f = stats.field;
    const auto& d = f.dims;
    value("grid")->setText(QStringLiteral("%1 × %2 × %3").arg(d[0]).arg(d[1]).arg(d[2]));
    value("grid")->setToolTip(tr("%1 nodes, cell %2 mm").arg(count(f.nodes)).arg(1000.0 * f.cell));
    value("constrained")->setText(count(f.constrained));
    const double share =
        f.nodes == 0 ? 0.0 : 100.0 * static_cast<double>(f.reached) / static_cast<double>(f.nodes);
    value("reached")->setText(QStringLiteral("%1 (%2%)").arg(count(f.reached)).arg(share, 0, 'f', 0));
    value("blocked")->setText(count(f.blocked));
  }
  // A field without vectors (never one of the pipeline's) has no layers to plot.
  if (result.field && result.field->vectors.size() == result.field->hops.size()) {
    layerPlot_->setLayers(fillLayers(*result.field), result.grow.stop);
  } else {
    layerPlot_->setLayers({}, 0.0);
  }
  setCurrentFillLayer(layerPlot_->currentLayer() >= 0 ? layerPlot_->currentLayer() : kAllLayers);

  const std::size_t total = std::max<std::size_t>(1, stats.strands);
  for (int i = 0; i < kStopReasonCount; ++i) {
    const std::size_t n = stats.stops[static_cast<std::size_t>(i)];
    QProgressBar* bar = stopBars_[static_cast<std::size_t>(i)];
    bar->setRange(0, 1000);
    bar->setValue(static_cast<int>(1000 * n / total));
    const QString name = QString::fromLatin1(stopReasonName(static_cast<StopReason>(i)));
    value("stopcount." + name)->setText(count(n));
    bar->setToolTip(tr("%1 of %2 strands").arg(count(n)).arg(count(stats.strands)));
  }

  double sum = 0.0;
  for (int s = 0; s < kStageCount; ++s) {
    const auto index = static_cast<std::size_t>(s);
    const bool fresh = result.recomputed[index];
    QLabel* label = value(QStringLiteral("stage.") + stageName(static_cast<Stage>(s)));
    label->setText(fresh ? milliseconds(result.seconds[index]) : tr("cached"));
    label->setEnabled(fresh);
    stageLabels_[index]->setEnabled(fresh);
    sum += result.seconds[index];
  }
  value("total")->setText(QStringLiteral("<b>%1</b>").arg(milliseconds(sum)));
  value("wall")->setText(milliseconds(wallSeconds));
}

void StatisticsPanel::setCurrentFillLayer(std::int32_t k) {
  layerPlot_->setCurrentLayer(k);
  const auto& layers = layerPlot_->layers();
  const std::int32_t shown = layerPlot_->currentLayer();
  QLabel* text = value("layer");
  if (layers.empty()) {
    text->setText(QStringLiteral("–"));
  } else if (shown < 0) {
    text->setText(tr("%1 layers; mean |v| %2 at layer 0, %3 at layer %4")
                      .arg(layers.size())
                      .arg(layers.front().meanMagnitude, 0, 'f', 3)
                      .arg(layers.back().meanMagnitude, 0, 'f', 3)
                      .arg(layers.size() - 1));
  } else {
    const FillLayer& layer = layers[static_cast<std::size_t>(shown)];
    text->setText(tr("Layer %1: %2 nodes, mean |v| %3")
                      .arg(shown)
                      .arg(count(static_cast<std::size_t>(layer.nodes)))
                      .arg(layer.meanMagnitude, 0, 'f', 3));
  }
}

void StatisticsPanel::setFrameTime(double ms) {
  frame_->setText(QStringLiteral("%1 ms").arg(ms, 0, 'f', 1));
}

void StatisticsPanel::clear() {
  for (QLabel* label : findChildren<QLabel*>()) {
    if (label->objectName().startsWith(QStringLiteral("stats.")))
      label->setText(QStringLiteral("–"));
  }
  for (QProgressBar* bar : stopBars_) bar->setValue(0);
  layerPlot_->setLayers({}, 0.0);
}

InspectorPanel::InspectorPanel(QWidget* parent) : QWidget(parent) {
  probeBox_ = new QGroupBox(tr("Field probe"));
  auto* probe = new QFormLayout(probeBox_);
  probe->addRow(tr("Point (m)"), valueLabel("inspector.position"));
  probe->addRow(tr("v(p)"), valueLabel("inspector.vector"));
  probe->addRow(tr("|v(p)|"), valueLabel("inspector.magnitude"));
  probe->addRow(tr("Nearest node"), valueLabel("inspector.node"));
  probe->addRow(tr("Node V"), valueLabel("inspector.nodeVector"));
  probe->addRow(tr("Constrained"), valueLabel("inspector.constrained"));
  probe->addRow(tr("Hops (eq. 1)"), valueLabel("inspector.hops"));
  probeBox_->setToolTip(tr("Click in the view with the Probe tool (P)"));

  strandBox_ = new QGroupBox(tr("Strand"));
  auto* strand = new QFormLayout(strandBox_);
  strand->addRow(tr("Strand"), valueLabel("inspector.strand"));
  strand->addRow(tr("Kind"), valueLabel("inspector.kind"));
  strand->addRow(tr("Wisp"), valueLabel("inspector.wisp"));
  strand->addRow(tr("Its master"), valueLabel("inspector.master"));
  strand->addRow(tr("Nodes"), valueLabel("inspector.nodes"));
  strand->addRow(tr("Stop reason"), valueLabel("inspector.stop"));
  strandBox_->setToolTip(tr("Click a strand with the Pick tool (I)"));

  auto* layout = new QVBoxLayout(this);
  layout->addWidget(probeBox_);
  layout->addWidget(strandBox_);
  layout->addStretch(1);
}

InspectorPanel::~InspectorPanel() = default;

QLabel* InspectorPanel::value(const QString& key) const {
  return findChild<QLabel*>(QStringLiteral("inspector.") + key);
}

QString InspectorPanel::valueText(const QString& key) const {
  const QLabel* label = value(key);
  return label ? label->text() : QString();
}

void InspectorPanel::showProbe(const FieldProbe& p, const QString& curveName) {
  value("position")->setText(vectorText(p.position, 4));
  if (!p.insideGrid) {
    for (const char* key : {"vector", "magnitude", "node", "nodeVector", "constrained", "hops"}) {
      value(key)->setText(QStringLiteral("–"));
    }
    value("vector")->setText(tr("outside the grid"));
    return;
  }
  value("vector")->setText(vectorText(p.vector, 4));
  value("magnitude")->setText(QString::number(p.magnitude, 'f', 4));
  value("node")->setText(QStringLiteral("%1 at %2").arg(p.node).arg(vectorText(p.nodePosition, 3)));
  value("nodeVector")->setText(vectorText(p.nodeVector, 4));
  value("constrained")->setText(p.constrained ? tr("yes, by curve %1").arg(curveName) : tr("no"));
  QString hops;
  if (p.hops == VectorField::kBlocked) {
    hops = tr("inside the head");
  } else if (p.hops == VectorField::kUnreached) {
    hops = tr("not reached");
  } else {
    hops = QString::number(p.hops);
  }
  value("hops")->setText(hops);
}

void InspectorPanel::showStrand(const StrandReport& r) {
  value("strand")->setText(QString::number(r.strand));
  value("kind")->setText(r.master ? tr("master") : tr("member"));
  value("wisp")->setText(QString::number(r.wisp));
  // Masters come first in allStrands(), one per wisp in wisp order.
  value("master")->setText(r.wisp >= 0 ? tr("strand %1").arg(r.wisp) : QStringLiteral("–"));
  value("nodes")->setText(QString::number(r.nodes));
  value("stop")->setText(QString::fromLatin1(stopReasonName(r.stop)));
}

void InspectorPanel::clear() {
  for (QLabel* label : findChildren<QLabel*>()) {
    if (label->objectName().startsWith(QStringLiteral("inspector.")))
      label->setText(QStringLiteral("–"));
  }
}

}  // namespace hf::widgets
