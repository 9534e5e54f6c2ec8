// SPDX-License-Identifier: GPL-3.0-or-later
#include "hf/widgets/edits_panel.h"

#include <QHBoxLayout>
#include <QHeaderView>
#include <QKeyEvent>
#include <QLabel>
#include <QPushButton>
#include <QStringList>
#include <QStyle>
#include <QTreeWidget>
#include <QVBoxLayout>
#include <algorithm>

namespace hf::widgets {
namespace {

enum Column {
  kColumnIndex = 0,
  kColumnType,
  kColumnWisps,
  kColumnEnabled,
  kColumnReport,
  kColumnCount
};

const QColor kSkippedColour(200, 30, 30);  // a skipped edit's reason
const QColor kAppliedColour(30, 130, 50);

QString typeLabel(EditType type) {
  switch (type) {
    case EditType::Cut: return EditsPanel::tr("Cut");
    case EditType::Curl: return EditsPanel::tr("Curl");
    case EditType::Drag: return EditsPanel::tr("Drag");
    case EditType::Regenerate: return EditsPanel::tr("Regenerate");
  }
  return {};
}

/// What an edit carries besides its wisps, for the tooltip.
QString describeEdit(const WispEdit& edit) {
  switch (edit.type) {
    case EditType::Cut:
    case EditType::Curl:
      return EditsPanel::tr("stroke of %1 samples").arg(edit.stroke.points.size());
    case EditType::Drag:
      return EditsPanel::tr("node %1 moved %2 cm")
          .arg(edit.node)
          .arg(100.0 * edit.translation.norm(), 0, 'f', 1);
    case EditType::Regenerate:
      return EditsPanel::tr("%1 new curve(s)").arg(edit.curves.size());
  }
  return {};
}

/// "1 wisp: 4" or "3 wisps: 4, 7, 9", the list abbreviated past `shown` ids.
QString countedWisps(const std::vector<std::int32_t>& wisps, int shown) {
  const QString list = EditsPanel::wispList(wisps, shown);
  return wisps.size() == 1 ? EditsPanel::tr("1 wisp: %1").arg(list)
                           : EditsPanel::tr("%1 wisps: %2").arg(wisps.size()).arg(list);
}

}  // namespace

EditsPanel::EditsPanel(QWidget* parent) : QWidget(parent) {
  selection_ = new QLabel;
  selection_->setObjectName("edits.selection");
  selection_->setWordWrap(true);
  selection_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  clear_ = new QPushButton(tr("Clear"));
  clear_->setObjectName("edits.clearSelection");
  clear_->setToolTip(tr("Deselect every wisp"));

  tree_ = new QTreeWidget;
  tree_->setObjectName("edits.list");
  tree_->setColumnCount(kColumnCount);
  tree_->setHeaderLabels({"#", tr("Edit"), tr("Wisps"), tr("On"), tr("Last run")});
  tree_->headerItem()->setToolTip(kColumnEnabled, tr("Disabled edits are kept but not applied"));
  tree_->setRootIsDecorated(false);
  tree_->setUniformRowHeights(true);
  tree_->setAlternatingRowColors(true);
  tree_->setSelectionMode(QAbstractItemView::SingleSelection);
  tree_->setTextElideMode(Qt::ElideRight);
  tree_->header()->setStretchLastSection(true);
  for (int c : {kColumnIndex, kColumnType, kColumnEnabled}) {
    tree_->header()->setSectionResizeMode(c, QHeaderView::ResizeToContents);
  }

  remove_ = new QPushButton(style()->standardIcon(QStyle::SP_TrashIcon), tr("Remove"));
  remove_->setObjectName("edits.remove");
  remove_->setToolTip(tr("Remove the selected edit (Del)"));
  up_ = new QPushButton(style()->standardIcon(QStyle::SP_ArrowUp), QString());
  up_->setObjectName("edits.up");
  up_->setToolTip(tr("Apply the selected edit earlier"));
  down_ = new QPushButton(style()->standardIcon(QStyle::SP_ArrowDown), QString());
  down_->setObjectName("edits.down");
  down_->setToolTip(tr("Apply the selected edit later"));

  auto* selectionRow = new QHBoxLayout;
  selectionRow->addWidget(selection_, 1);
  selectionRow->addWidget(clear_);
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(up_);
  buttons->addWidget(down_);
  buttons->addStretch(1);
  buttons->addWidget(remove_);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(selectionRow);
  layout->addWidget(tree_, 1);
  layout->addLayout(buttons);

  connect(clear_, &QPushButton::clicked, this, &EditsPanel::selectionClearRequested);
  connect(tree_, &QTreeWidget::itemChanged, this, &EditsPanel::onItemChanged);
  connect(tree_, &QTreeWidget::currentItemChanged, this, &EditsPanel::onCurrentChanged);
  connect(remove_, &QPushButton::clicked, this, [this] {
    if (currentEdit() >= 0) emit editRemoveRequested(currentEdit());
  });
  connect(up_, &QPushButton::clicked, this, [this] {
    if (currentEdit() > 0) emit editMoveRequested(currentEdit(), currentEdit() - 1);
  });
  connect(down_, &QPushButton::clicked, this, [this] {
    const int row = currentEdit();
    if (row >= 0 && row + 1 < editCount()) emit editMoveRequested(row, row + 1);
  });
  setSelection({});
  updateButtons();
}

EditsPanel::~EditsPanel() = default;

QString EditsPanel::wispList(const std::vector<std::int32_t>& wisps, int shown) {
  QStringList ids;
  const auto count = static_cast<int>(wisps.size());
  const int listed = count > shown ? std::max(shown - 1, 1) : count;
  for (int i = 0; i < listed; ++i) ids << QString::number(wisps[static_cast<std::size_t>(i)]);
  QString text = ids.join(QStringLiteral(", "));
  if (listed < count) text += QStringLiteral(", … (+%1)").arg(count - listed);
  return text;
}

void EditsPanel::setSelection(const std::vector<std::int32_t>& wisps) {
  if (wisps.empty()) {
    selection_->setText(tr("No wisps selected"));
  } else {
    selection_->setText(countedWisps(wisps, 12));
  }
  selection_->setToolTip(wispList(wisps, static_cast<int>(wisps.size())));
  clear_->setEnabled(!wisps.empty());
}

QString EditsPanel::selectionText() const { return selection_->text(); }

void EditsPanel::setEdits(const std::vector<WispEdit>& edits,
                          const std::vector<EditReport>& reports) {
  filling_ = true;
  const int current = currentEdit();
  tree_->clear();
  const int count = static_cast<int>(edits.size());
  for (int i = 0; i < count; ++i) {
    const auto index = static_cast<std::size_t>(i);
    const WispEdit& edit = edits[index];
    auto* item = new QTreeWidgetItem;
    item->setFlags(Qt::ItemIsSelectable | Qt::ItemIsEnabled | Qt::ItemIsUserCheckable);
    item->setText(kColumnIndex, QString::number(i));
    item->setText(kColumnType, typeLabel(edit.type));
    item->setText(kColumnWisps, wispList(edit.wisps, 6));
    item->setToolTip(kColumnWisps,
                     countedWisps(edit.wisps, static_cast<int>(edit.wisps.size())));
    item->setToolTip(kColumnType, describeEdit(edit));
    item->setCheckState(kColumnEnabled, edit.enabled ? Qt::Checked : Qt::Unchecked);
    QString report;
    if (!edit.enabled) {
      report = tr("disabled");
      item->setForeground(kColumnReport, palette().brush(QPalette::Disabled, QPalette::Text));
    } else if (index >= reports.size()) {
      report = tr("not run yet");
      item->setForeground(kColumnReport, palette().brush(QPalette::Disabled, QPalette::Text));
    } else if (reports[index].applied) {
      // A curl says what it fitted and what its wisps now have (EditReport::message).
      report = reports[index].message.empty() ? tr("applied")
                                              : tr("applied: %1").arg(QString::fromStdString(reports[index].message));
      item->setForeground(kColumnReport, kAppliedColour);
    } else {
      report = reports[index].message.empty() ? tr("skipped")
                                              : QString::fromStdString(reports[index].message);
      item->setForeground(kColumnReport, kSkippedColour);
    }
    item->setText(kColumnReport, report);
    item->setToolTip(kColumnReport, report);
    tree_->addTopLevelItem(item);
  }
  if (current >= 0 && current < count) tree_->setCurrentItem(tree_->topLevelItem(current));
  filling_ = false;
  updateButtons();
}

int EditsPanel::editCount() const { return tree_->topLevelItemCount(); }

int EditsPanel::currentEdit() const {
  QTreeWidgetItem* item = tree_->currentItem();
  return item ? tree_->indexOfTopLevelItem(item) : -1;
}

void EditsPanel::selectEdit(int index) {
  if (index < 0 || index >= editCount()) {
    tree_->setCurrentItem(nullptr);
    tree_->clearSelection();
  } else {
    tree_->setCurrentItem(tree_->topLevelItem(index));
  }
}

bool EditsPanel::editEnabled(int index) const {
  if (index < 0 || index >= editCount()) return false;
  return tree_->topLevelItem(index)->checkState(kColumnEnabled) == Qt::Checked;
}

QString EditsPanel::editText(int index, int column) const {
  if (index < 0 || index >= editCount() || column < 0 || column >= kColumnCount) return {};
  return tree_->topLevelItem(index)->text(column);
}

void EditsPanel::keyPressEvent(QKeyEvent* event) {
  if ((event->key() == Qt::Key_Delete || event->key() == Qt::Key_Backspace) &&
      currentEdit() >= 0) {
    emit editRemoveRequested(currentEdit());
    event->accept();
    return;
  }
  QWidget::keyPressEvent(event);
}

void EditsPanel::onItemChanged(QTreeWidgetItem* item, int column) {
  if (filling_ || column != kColumnEnabled) return;
  // Queued: the receiver refills the list (setEdits), which must not delete the item while the
  // view is still handling the click on its box.
  const int row = tree_->indexOfTopLevelItem(item);
  const bool enabled = item->checkState(kColumnEnabled) == Qt::Checked;
  QMetaObject::invokeMethod(
      this, [this, row, enabled] { emit editEnabledToggled(row, enabled); }, Qt::QueuedConnection);
}

void EditsPanel::onCurrentChanged() {
  updateButtons();
  if (!filling_ && currentEdit() >= 0) emit editSelected(currentEdit());
}

void EditsPanel::updateButtons() {
  const int row = currentEdit();
  remove_->setEnabled(row >= 0);
  up_->setEnabled(row > 0);
  down_->setEnabled(row >= 0 && row + 1 < editCount());
}

}  // namespace hf::widgets
