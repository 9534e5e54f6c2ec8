// SPDX-License-Identifier: GPL-3.0-or-later
// EditsPanel tests click its buttons and boxes with QTest. Like the viewport tests they share
// one QApplication and skip without an X display (ctest runs them under xvfb-run).
#include "hf/widgets/edits_panel.h"

#include <gtest/gtest.h>

#include <QApplication>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QSignalSpy>
#include <QSurfaceFormat>
#include <QTest>
#include <QTreeWidget>
#include <QVTKOpenGLNativeWidget.h>
#include <memory>
#include <vector>

#include "hf/widgets/virtual_display.h"
#include "qt_fixture.h"

namespace {

using hf::widgets::EditsPanel;

std::vector<hf::WispEdit> sampleEdits() {
  std::vector<hf::WispEdit> edits(3);
  edits[0].type = hf::EditType::Cut;
  edits[0].wisps = {1, 2, 3};
  edits[1].type = hf::EditType::Drag;
  edits[1].wisps = {5};
  edits[1].node = 7;
  edits[1].translation = Eigen::Vector3d(0.0, 0.01, 0.0);
  edits[2].type = hf::EditType::Curl;
  edits[2].wisps = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10};
  edits[2].enabled = false;
  return edits;
}

std::vector<hf::EditReport> sampleReports() {
  std::vector<hf::EditReport> reports(3);
  reports[0].applied = true;
  reports[1].message = "edits[1]: wisp 5 does not exist";
  return reports;
}

class EditsPanelTest : public hf::test::PanelTest<EditsPanel, 480, 320> {
 protected:
  QTreeWidget* tree() const { return panel_->findChild<QTreeWidget*>("edits.list"); }
  QPushButton* button(const char* name) const { return panel_->findChild<QPushButton*>(name); }

  /// Clicks the centre of column `column` of row `row`.
  void clickCell(int row, int column) {
    QTreeWidget* list = tree();
    const QRect rect = list->visualItemRect(list->topLevelItem(row));
    const int x = list->header()->sectionViewportPosition(column) + 4;
    QTest::mouseClick(list->viewport(), Qt::LeftButton, Qt::NoModifier,
                      QPoint(x, rect.center().y()));
  }

};

}  // namespace

TEST_F(EditsPanelTest, ShowsTheSelectionAndClearAsksToClearIt) {
  QSignalSpy cleared(panel_.get(), &EditsPanel::selectionClearRequested);
  EXPECT_EQ(panel_->selectionText(), "No wisps selected");
  EXPECT_FALSE(button("edits.clearSelection")->isEnabled());

  panel_->setSelection({4, 7, 9});
  EXPECT_EQ(panel_->selectionText(), "3 wisps: 4, 7, 9");
  panel_->setSelection({4});
  EXPECT_EQ(panel_->selectionText(), "1 wisp: 4");
  ASSERT_TRUE(button("edits.clearSelection")->isEnabled());
  QTest::mouseClick(button("edits.clearSelection"), Qt::LeftButton);
  EXPECT_EQ(cleared.count(), 1);
}

TEST_F(EditsPanelTest, WispListsAreAbbreviated) {
  EXPECT_EQ(EditsPanel::wispList({}), "");
  EXPECT_EQ(EditsPanel::wispList({3, 5}), "3, 5");
  EXPECT_EQ(EditsPanel::wispList({0, 1, 2, 3, 4, 5}, 4), QString::fromUtf8("0, 1, 2, … (+3)"));
}

TEST_F(EditsPanelTest, ListsEditsWithTypeWispsEnabledAndReport) {
  QSignalSpy toggled(panel_.get(), &EditsPanel::editEnabledToggled);
  QSignalSpy selected(panel_.get(), &EditsPanel::editSelected);
  panel_->setEdits(sampleEdits(), sampleReports());
  EXPECT_EQ(toggled.count(), 0);  // filling emits nothing
  EXPECT_EQ(selected.count(), 0);
  ASSERT_EQ(panel_->editCount(), 3);
  EXPECT_EQ(panel_->editText(0, 0), "0");
  EXPECT_EQ(panel_->editText(0, 1), "Cut");
  EXPECT_EQ(panel_->editText(0, 2), "1, 2, 3");
  EXPECT_EQ(panel_->editText(0, 4), "applied");
  EXPECT_EQ(panel_->editText(1, 1), "Drag");
  EXPECT_EQ(panel_->editText(1, 4), "edits[1]: wisp 5 does not exist");
  EXPECT_EQ(panel_->editText(2, 1), "Curl");
  EXPECT_TRUE(panel_->editText(2, 2).contains(QString::fromUtf8("…")));
  EXPECT_EQ(panel_->editText(2, 4), "disabled");
  EXPECT_TRUE(panel_->editEnabled(0));
  EXPECT_FALSE(panel_->editEnabled(2));
  EXPECT_EQ(panel_->editText(3, 0), "");
  // A skipped edit's reason is red.
  const QColor reason = tree()->topLevelItem(1)->foreground(4).color();
  EXPECT_GT(reason.red(), 150);
  EXPECT_LT(reason.green(), 80);

  // Missing reports: not run yet.
  panel_->setEdits(sampleEdits(), {});
  EXPECT_EQ(panel_->editText(0, 4), "not run yet");
}

TEST_F(EditsPanelTest, TheEnabledBoxEmitsItsRowAndState) {
  QSignalSpy toggled(panel_.get(), &EditsPanel::editEnabledToggled);
  panel_->setEdits(sampleEdits(), sampleReports());
  QTreeWidgetItem* item = tree()->topLevelItem(0);
  item->setCheckState(3, Qt::Unchecked);  // as a click on the box does
  EXPECT_EQ(toggled.count(), 0);          // queued
  QCoreApplication::processEvents();
  ASSERT_EQ(toggled.count(), 1);
  EXPECT_EQ(toggled[0][0].toInt(), 0);
  EXPECT_FALSE(toggled[0][1].toBool());
  tree()->topLevelItem(2)->setCheckState(3, Qt::Checked);
  QCoreApplication::processEvents();
  ASSERT_EQ(toggled.count(), 2);
  EXPECT_EQ(toggled[1][0].toInt(), 2);
  EXPECT_TRUE(toggled[1][1].toBool());
}

// The application answers a toggle by refilling the list; a click on the box must survive it.
TEST_F(EditsPanelTest, AReceiverMayRefillTheListWhenTheBoxIsClicked) {
  auto edits = sampleEdits();
  panel_->setEdits(edits, sampleReports());
  int toggles = 0;
  QObject::connect(panel_.get(), &EditsPanel::editEnabledToggled, [&](int index, bool enabled) {
    ++toggles;
    edits[static_cast<std::size_t>(index)].enabled = enabled;
    panel_->setEdits(edits, sampleReports());
  });
  clickCell(0, 3);
  QCoreApplication::processEvents();
  EXPECT_EQ(toggles, 1);
  EXPECT_FALSE(panel_->editEnabled(0));
  clickCell(0, 3);
  QCoreApplication::processEvents();
  EXPECT_EQ(toggles, 2);
  EXPECT_TRUE(panel_->editEnabled(0));
}

TEST_F(EditsPanelTest, ClickingARowSelectsItAndButtonsActOnIt) {
  QSignalSpy selected(panel_.get(), &EditsPanel::editSelected);
  QSignalSpy removed(panel_.get(), &EditsPanel::editRemoveRequested);
  QSignalSpy moved(panel_.get(), &EditsPanel::editMoveRequested);
  panel_->setEdits(sampleEdits(), sampleReports());
  EXPECT_FALSE(button("edits.remove")->isEnabled());

  clickCell(1, 1);
  ASSERT_EQ(selected.count(), 1);
  EXPECT_EQ(selected[0][0].toInt(), 1);
  EXPECT_EQ(panel_->currentEdit(), 1);

  QTest::mouseClick(button("edits.up"), Qt::LeftButton);
  ASSERT_EQ(moved.count(), 1);
  EXPECT_EQ(moved[0][0].toInt(), 1);
  EXPECT_EQ(moved[0][1].toInt(), 0);
  QTest::mouseClick(button("edits.down"), Qt::LeftButton);
  ASSERT_EQ(moved.count(), 2);
  EXPECT_EQ(moved[1][1].toInt(), 2);
  QTest::mouseClick(button("edits.remove"), Qt::LeftButton);
  ASSERT_EQ(removed.count(), 1);
  EXPECT_EQ(removed[0][0].toInt(), 1);

  // Refilling keeps the row without emitting; the first row cannot move up.
  panel_->setEdits(sampleEdits(), sampleReports());
  EXPECT_EQ(panel_->currentEdit(), 1);
  EXPECT_EQ(selected.count(), 1);
  panel_->selectEdit(0);
  EXPECT_EQ(selected.count(), 2);
  EXPECT_FALSE(button("edits.up")->isEnabled());
  QTest::keyClick(tree(), Qt::Key_Delete);
  EXPECT_EQ(removed.count(), 2);
}
