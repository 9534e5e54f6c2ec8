// SPDX-License-Identifier: GPL-3.0-or-later
#include "hf/widgets/curves_panel.h"

#include <QHBoxLayout>
#include <QHeaderView>
#include <QKeyEvent>
#include <QPainter>
#include <QPixmap>
#include <QPushButton>
#include <QSignalBlocker>
#include <QStyle>
#include <QTreeWidget>
#include <QVBoxLayout>
#include <array>
#include <cmath>

#include "hf/widgets/hair_scene.h"

namespace hf::widgets {
namespace {

enum Column { kColumnShown = 0, kColumnIndex, kColumnType, kColumnFit, kColumnReproduced, kColumnCount };

QColor toColor(const std::array<double, 3>& rgb) {
  return QColor::fromRgbF(rgb[0], rgb[1], rgb[2]);
}

/// A small round swatch in the colour the scene draws curves of `type` with.
/// A 12 px disc of `rgb` (round) or a square swatch of it.
QIcon swatch(const std::array<double, 3>& rgb, bool round = false) {
  QPixmap pixmap(12, 12);
  pixmap.fill(Qt::transparent);
  QPainter painter(&pixmap);
  painter.setRenderHint(QPainter::Antialiasing);
  painter.setPen(QPen(toColor(rgb).darker(160), 1.0));
  painter.setBrush(toColor(rgb));
  if (round) {
    painter.drawEllipse(QRectF(1.5, 1.5, 9.0, 9.0));
  } else {
    painter.drawRect(QRectF(1.5, 1.5, 9.0, 9.0));
  }
  return QIcon(pixmap);
}

QIcon typeIcon(CurveType type) {
  const HairSceneStyle style;
  const auto& rgb = type == CurveType::Straight   ? style.straightCurve
                    : type == CurveType::Ponytail ? style.ponytailCurve
                                                  : style.curlCurve;
  return swatch(rgb, true);
}

QString typeLabel(CurveType type) {
  switch (type) {
    case CurveType::Straight:
      return CurvesPanel::tr("Straight");
    case CurveType::Ponytail:
      return CurvesPanel::tr("Ponytail");
    case CurveType::Curl:
      return CurvesPanel::tr("Curl");
  }
  return {};
}

/// What was fitted to a curve, in the units a user reads (cm, mm, cycles per metre).
QString describeFit(const CurveGeometry& g) {
  switch (g.type) {
    case CurveType::Straight:
      return CurvesPanel::tr("%1 cm long").arg(100.0 * polylineLength(g.points), 0, 'f', 1);
    case CurveType::Ponytail:
      // Whole centimetres fit the column; the tooltip has the metres.
      return CurvesPanel::tr("O (%1, %2, %3) cm")
          .arg(std::round(100.0 * g.tiePoint.x()) + 0.0)
          .arg(std::round(100.0 * g.tiePoint.y()) + 0.0)
          .arg(std::round(100.0 * g.tiePoint.z()) + 0.0);
    case CurveType::Curl:
      return CurvesPanel::tr("A %1 mm · P %2/m")
          .arg(1000.0 * g.curl.amplitude, 0, 'f', 1)
          .arg(g.curl.frequency, 0, 'f', 0);
  }
  return {};
}

/// The fit with every digit, for the tooltip.
QString describeFitInFull(const CurveGeometry& g) {
  switch (g.type) {
    case CurveType::Straight:
      return CurvesPanel::tr("Length %1 m, %2 resampled points")
          .arg(polylineLength(g.points), 0, 'f', 4)
          .arg(g.points.size());
    case CurveType::Ponytail:
      return CurvesPanel::tr("Tie point O = (%1, %2, %3) m, circle of %4 points on the scalp")
          .arg(g.tiePoint.x(), 0, 'f', 4)
          .arg(g.tiePoint.y(), 0, 'f', 4)
          .arg(g.tiePoint.z(), 0, 'f', 4)
          .arg(g.circle.size());
    case CurveType::Curl:
      return CurvesPanel::tr(
                 "Equation (4): A = %1 m, P = %2 per metre (period %3 cm), %4 inflexions")
          .arg(g.curl.amplitude, 0, 'g', 4)
          .arg(g.curl.frequency, 0, 'g', 4)
          .arg(g.curl.frequency > 0.0 ? 100.0 / g.curl.frequency : 0.0, 0, 'f', 1)
          .arg(g.curl.inflexions.size());
  }
  return {};
}

/// How well the hair reproduced a curve, in the units a user reads.
QString describeFidelity(const CurveFidelity& f) {
  if (f.type == CurveType::Ponytail) {
    return CurvesPanel::tr("%1% through the tie").arg(std::round(100.0 * f.throughTie) + 0.0);
  }
  QString text = CurvesPanel::tr("%1 mm off · %2% followed")
                     .arg(1000.0 * f.meanDistance, 0, 'f', 1)
                     .arg(std::round(100.0 * f.followedShare) + 0.0);
  if (f.curl && f.curl->measured > 0) {
    text += CurvesPanel::tr(" · now A %1 mm · P %2/m")
                .arg(1000.0 * f.curl->realisedAmplitude, 0, 'f', 1)
                .arg(f.curl->realisedFrequency, 0, 'f', 0);
  }
  return text;
}

QString describeFidelityInFull(const CurveFidelity& f) {
  if (f.type == CurveType::Ponytail) {
    return CurvesPanel::tr("%1 of %2 masters pulled toward this tie pass within 2 cm of O")
        .arg(std::lround(f.throughTie * static_cast<double>(f.tieMasters)))
        .arg(f.tieMasters);
  }
  return CurvesPanel::tr("Master of wisp %1: mean distance %2 mm from the curve over its length; "
                         "hair runs within 5 mm in the same direction along %3% of it")
      .arg(f.wisp)
      .arg(1000.0 * f.meanDistance, 0, 'f', 2)
      .arg(100.0 * f.followedShare, 0, 'f', 1) +
         (f.curl ? QStringLiteral("\n") + QString::fromStdString(describeCurl(*f.curl)) : QString());
}

QString describeSource(const HairCurve& curve) {
  const std::size_t samples = curve.stroke ? curve.stroke->points.size() : curve.points.size();
  QString text = curve.stroke ? CurvesPanel::tr("Sketched stroke, %1 samples").arg(samples)
                              : CurvesPanel::tr("3D points, %1").arg(samples);
  if (curve.type == CurveType::Ponytail) {
    const std::size_t circle =
        curve.circleStroke ? curve.circleStroke->points.size() : curve.circle.size();
    text += CurvesPanel::tr("; circle of %1 samples").arg(circle);
  }
  return text;
}

}  // namespace

CurvesPanel::CurvesPanel(QWidget* parent) : QWidget(parent) {
  tree_ = new QTreeWidget;
  tree_->setObjectName("curves.list");
  tree_->setColumnCount(kColumnCount);
  tree_->setHeaderLabels({QString(), "#", tr("Type"), tr("Fitted"), tr("Reproduced")});
  tree_->headerItem()->setToolTip(kColumnReproduced,
                                  tr("How well the hair follows the curve: its master's mean "
                                     "distance and the share of the curve with hair along it; a "
                                     "ponytail's share of masters through its tie"));
  tree_->headerItem()->setToolTip(kColumnShown, tr("Shown in the view"));
  tree_->headerItem()->setToolTip(kColumnFit,
                                  tr("What was fitted: a straight curve's length, a ponytail's tie "
                                     "point O (metres), a curl's A and P of equation (4)"));
  tree_->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  tree_->setTextElideMode(Qt::ElideRight);
  tree_->setRootIsDecorated(false);
  tree_->setUniformRowHeights(true);
  tree_->setAlternatingRowColors(true);
  tree_->setSelectionMode(QAbstractItemView::SingleSelection);
  tree_->header()->setStretchLastSection(true);
  tree_->header()->setSectionResizeMode(kColumnShown, QHeaderView::ResizeToContents);
  tree_->header()->setSectionResizeMode(kColumnIndex, QHeaderView::ResizeToContents);
  tree_->header()->setSectionResizeMode(kColumnType, QHeaderView::ResizeToContents);

  delete_ = new QPushButton(style()->standardIcon(QStyle::SP_TrashIcon), tr("Delete"));
  delete_->setObjectName("curves.delete");
  delete_->setToolTip(tr("Delete the selected curve (Del)"));
  delete_->setEnabled(false);

  auto* buttons = new QHBoxLayout;
  buttons->addStretch(1);
  buttons->addWidget(delete_);
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(tree_, 1);
  layout->addLayout(buttons);

  connect(tree_, &QTreeWidget::currentItemChanged, this,
          [this](QTreeWidgetItem* item, QTreeWidgetItem*) {
            delete_->setEnabled(item != nullptr);
            if (!filling_) emit currentCurveChanged(currentCurve());
          });
  connect(tree_, &QTreeWidget::itemChanged, this, [this](QTreeWidgetItem* item, int column) {
    if (filling_ || column != kColumnShown) return;
    emit curveHiddenChanged(tree_->indexOfTopLevelItem(item),
                            item->checkState(kColumnShown) != Qt::Checked);
  });
  connect(delete_, &QPushButton::clicked, this, [this] {
    if (currentCurve() >= 0) emit deleteRequested(currentCurve());
  });
}

CurvesPanel::~CurvesPanel() = default;

void CurvesPanel::setCurves(const std::vector<HairCurve>& curves,
                            const std::vector<const CurveGeometry*>& fitted,
                            const std::vector<CurveFidelity>& fidelity) {
  filling_ = true;
  const int count = static_cast<int>(curves.size());
  const bool keepHidden = count == tree_->topLevelItemCount();
  const int selected = currentCurve();
  std::vector<bool> hidden(curves.size(), false);
  if (keepHidden) {
    for (int i = 0; i < count; ++i) hidden[static_cast<std::size_t>(i)] = curveHidden(i);
  }
  tree_->clear();
  for (int i = 0; i < count; ++i) {
    const auto index = static_cast<std::size_t>(i);
    const HairCurve& curve = curves[index];
    auto* item = new QTreeWidgetItem;
    item->setFlags(Qt::ItemIsSelectable | Qt::ItemIsEnabled | Qt::ItemIsUserCheckable);
    item->setCheckState(kColumnShown, hidden[index] ? Qt::Unchecked : Qt::Checked);
    item->setText(kColumnIndex, QString::number(i));
    item->setIcon(kColumnIndex, swatch(curveIdentityColor(index)));
    item->setIcon(kColumnType, typeIcon(curve.type));
    item->setText(kColumnType, typeLabel(curve.type));
    const CurveGeometry* geometry = index < fitted.size() ? fitted[index] : nullptr;
    item->setText(kColumnFit, geometry ? describeFit(*geometry) : tr("(not generated)"));
    if (!geometry)
      item->setForeground(kColumnFit, palette().brush(QPalette::Disabled, QPalette::Text));
    const QString source = describeSource(curve);
    for (int c = 0; c < kColumnCount; ++c) item->setToolTip(c, source);
    if (geometry)
      item->setToolTip(kColumnFit, describeFitInFull(*geometry) + QStringLiteral("\n") + source);
    if (geometry && index < fidelity.size()) {
      item->setText(kColumnReproduced, describeFidelity(fidelity[index]));
      item->setToolTip(kColumnReproduced, describeFidelityInFull(fidelity[index]));
    }
    tree_->addTopLevelItem(item);
  }
  if (selected >= 0 && selected < count) tree_->setCurrentItem(tree_->topLevelItem(selected));
  delete_->setEnabled(currentCurve() >= 0);
  filling_ = false;
}

int CurvesPanel::curveCount() const { return tree_->topLevelItemCount(); }

int CurvesPanel::currentCurve() const {
  QTreeWidgetItem* item = tree_->currentItem();
  return item ? tree_->indexOfTopLevelItem(item) : -1;
}

void CurvesPanel::selectCurve(int index) {
  if (index < 0 || index >= curveCount()) {
    tree_->setCurrentItem(nullptr);
    tree_->clearSelection();
  } else {
    tree_->setCurrentItem(tree_->topLevelItem(index));
  }
}

bool CurvesPanel::curveHidden(int index) const {
  if (index < 0 || index >= curveCount()) return false;
  return tree_->topLevelItem(index)->checkState(kColumnShown) != Qt::Checked;
}

QString CurvesPanel::fitText(int index) const {
  if (index < 0 || index >= curveCount()) return {};
  return tree_->topLevelItem(index)->text(kColumnFit);
}

QString CurvesPanel::reproducedText(int index) const {
  if (index < 0 || index >= curveCount()) return {};
  return tree_->topLevelItem(index)->text(kColumnReproduced);
}

void CurvesPanel::keyPressEvent(QKeyEvent* event) {
  if ((event->key() == Qt::Key_Delete || event->key() == Qt::Key_Backspace) &&
      currentCurve() >= 0) {
    emit deleteRequested(currentCurve());
    event->accept();
    return;
  }
  QWidget::keyPressEvent(event);
}

}  // namespace hf::widgets
