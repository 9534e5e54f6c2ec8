// SPDX-License-Identifier: GPL-3.0-or-later
#include "hf/widgets/trace_inspector.h"

#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QStyle>
#include <QTableWidget>
#include <QVBoxLayout>
#include <cmath>

#include "hf/widgets/trace_view.h"
#include "value_text.h"

namespace hf::widgets {
namespace {

constexpr int kCellCorners = 8;  ///< equation (2) reads at most the 8 corners of p's cell

using detail::valueLabel;
using detail::vectorText;

QString nodeText(const Grid& grid, std::int64_t index) {
  if (index < 0 || grid.dims[0] <= 0 || grid.dims[1] <= 0) return QString::number(index);
  const std::int64_t nx = grid.dims[0];
  const std::int64_t ny = grid.dims[1];
  return QStringLiteral("(%1, %2, %3)")
      .arg(index % nx)
      .arg((index / nx) % ny)
      .arg(index / (nx * ny));
}

QPushButton* stepButton(QStyle::StandardPixmap icon, const QString& tip, const char* name,
                        const QWidget* owner) {
  auto* button = new QPushButton(owner->style()->standardIcon(icon), QString());
  button->setObjectName(name);
  button->setToolTip(tip);
  return button;
}

}  // namespace

TraceInspector::TraceInspector(QWidget* parent) : QWidget(parent) {
  hint_ =
      new QLabel(tr("Pick a master (Pick tool, I) or select a wisp in the Wisps panel, then "
                    "press ] to step through its growth."));
  hint_->setWordWrap(true);

  stepBox_ = new QGroupBox(tr("Step (equation 2)"));
  auto* form = new QFormLayout(stepBox_);
  form->addRow(tr("Master"), valueLabel("trace.wisp"));
  form->addRow(tr("Step"), valueLabel("trace.step"));
  form->addRow(tr("Node p"), valueLabel("trace.p"));
  form->addRow(tr("v(p)"), valueLabel("trace.v"));
  form->addRow(tr("|v(p)| vs s"), valueLabel("trace.magnitude"));
  form->addRow(tr("Stop"), valueLabel("trace.stop"));

  table_ = new QTableWidget(0, 3);
  table_->setObjectName("trace.weights");
  table_->setHorizontalHeaderLabels({tr("Node (i, j, k)"), tr("Weight"), tr("V")});
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  table_->horizontalHeader()->setStretchLastSection(true);
  table_->verticalHeader()->hide();
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->setSelectionMode(QAbstractItemView::NoSelection);
  // All 8 corners of p's cell without a scroll bar of its own (the dock scrolls when short).
  table_->setMinimumHeight(kCellCorners * table_->verticalHeader()->defaultSectionSize() +
                           table_->horizontalHeader()->sizeHint().height() + 2 * table_->frameWidth());
  auto* sumRow = new QFormLayout;
  sumRow->addRow(tr("Σ weights"), valueLabel("trace.sum"));

  projectionBox_ = new QGroupBox(tr("Collision rule"));
  auto* projection = new QFormLayout(projectionBox_);
  projection->addRow(tr("Projected"), valueLabel("trace.projected"));
  projection->addRow(tr("Scalp normal"), valueLabel("trace.normal"));
  projection->addRow(tr("Before"), valueLabel("trace.before"));
  projection->addRow(tr("After"), valueLabel("trace.after"));

  auto* buttons = new QHBoxLayout;
  auto* first = stepButton(QStyle::SP_MediaSkipBackward, tr("First step ({)"), "trace.first", this);
  auto* previous =
      stepButton(QStyle::SP_MediaSeekBackward, tr("Previous step ([)"), "trace.previous", this);
  auto* next = stepButton(QStyle::SP_MediaSeekForward, tr("Next step (])"), "trace.next", this);
  auto* last = stepButton(QStyle::SP_MediaSkipForward, tr("Last step (})"), "trace.last", this);
  for (QPushButton* b : {first, previous, next, last}) buttons->addWidget(b);
  connect(first, &QPushButton::clicked, this, &TraceInspector::firstRequested);
  connect(previous, &QPushButton::clicked, this, &TraceInspector::previousRequested);
  connect(next, &QPushButton::clicked, this, &TraceInspector::nextRequested);
  connect(last, &QPushButton::clicked, this, &TraceInspector::lastRequested);

  auto* layout = new QVBoxLayout(this);
  layout->addWidget(hint_);
  layout->addLayout(buttons);
  layout->addWidget(stepBox_);
  layout->addWidget(projectionBox_);
  layout->addWidget(new QLabel(tr("Surrounding nodes: v(p) = Σ w V")));
  layout->addWidget(table_, 1);
  layout->addLayout(sumRow);
  clear();
}

TraceInspector::~TraceInspector() = default;

QLabel* TraceInspector::value(const QString& key) const {
  return findChild<QLabel*>(QStringLiteral("trace.") + key);
}

QString TraceInspector::valueText(const QString& key) const {
  const QLabel* label = value(key);
  return label != nullptr ? label->text() : QString();
}

void TraceInspector::showStep(const GrowthTrace& trace, std::size_t step, std::int32_t wisp,
                              const Grid& grid) {
  const TraceStep& s = trace.steps[step];
  const bool last = step + 1 == trace.steps.size();
  hint_->hide();
  value("wisp")->setText(tr("wisp %1").arg(wisp));
  value("step")->setText(
      tr("%1 / %2 (%3 nodes)").arg(step).arg(trace.steps.size() - 1).arg(trace.steps.size()));
  value("p")->setText(vectorText(s.p, 4));
  value("v")->setText(vectorText(s.sample.vector, 4));
  const bool weak = s.magnitude < trace.options.stop;
  value("magnitude")
      ->setText(tr("%1 %2 s = %3")
                    .arg(s.magnitude, 0, 'f', 4)
                    .arg(weak ? QStringLiteral("<") : QStringLiteral("≥"))
                    .arg(trace.options.stop, 0, 'g', 4));
  value("stop")->setText(last ? QString::fromStdString(stopExplanation(trace)) : tr("growing"));
  value("projected")
      ->setText(s.projected ? tr("yes: onto the tangent plane")
                            : (s.sawSurface ? tr("no (head seen)") : tr("no")));
  value("normal")->setText(s.sawSurface ? vectorText(s.surface.normal, 3) : QStringLiteral("–"));
  value("before")->setText(vectorText(s.before, 3));
  value("after")->setText(vectorText(s.after, 3));

  table_->setRowCount(static_cast<int>(s.nodes.size()));
  double sum = 0.0;
  for (std::size_t i = 0; i < s.nodes.size(); ++i) {
    const TraceNode& n = s.nodes[i];
    const int row = static_cast<int>(i);
    table_->setItem(row, 0, new QTableWidgetItem(nodeText(grid, n.index)));
    auto* weight = new QTableWidgetItem(QString::number(n.weight, 'f', 4));
    weight->setData(Qt::UserRole, n.weight);
    weight->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
    table_->setItem(row, 1, weight);
    table_->setItem(row, 2, new QTableWidgetItem(vectorText(n.vector, 3)));
    sum += n.weight;
  }
  value("sum")->setText(s.nodes.empty() ? tr("no node: v(p) = 0") : QString::number(sum, 'f', 6));
  stepBox_->setEnabled(true);
  projectionBox_->setEnabled(true);
}

void TraceInspector::clear() {
  hint_->show();
  for (QLabel* label : findChildren<QLabel*>()) {
    if (label->objectName().startsWith(QStringLiteral("trace."))) {
      label->setText(QStringLiteral("–"));
    }
  }
  table_->setRowCount(0);
  stepBox_->setEnabled(false);
  projectionBox_->setEnabled(false);
}

double TraceInspector::tableWeightSum() const {
  double sum = 0.0;
  for (int row = 0; row < table_->rowCount(); ++row) {
    if (const QTableWidgetItem* item = table_->item(row, 1))
      sum += item->data(Qt::UserRole).toDouble();
  }
  return sum;
}

int TraceInspector::tableRows() const { return table_->rowCount(); }

}  // namespace hf::widgets
