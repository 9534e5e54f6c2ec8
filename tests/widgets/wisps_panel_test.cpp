// SPDX-License-Identifier: GPL-3.0-or-later
// WispsPanel tests click its rows and headers with QTest. Like the other widgets tests they share
// one QApplication and skip without an X display (ctest runs them under xvfb-run).
#include "hf/widgets/wisps_panel.h"

#include <gtest/gtest.h>

#include <QApplication>
#include <QHeaderView>
#include <QLineEdit>
#include <QSurfaceFormat>
#include <QTest>
#include <QTreeWidget>
#include <QVTKOpenGLNativeWidget.h>
#include <memory>
#include <vector>

#include "hf/widgets/virtual_display.h"
#include "qt_fixture.h"
#include "tiny_result.h"

namespace {

using hf::widgets::WispsPanel;
using Column = WispsPanel::Column;
using Wisps = std::vector<std::int32_t>;

/// Member counts of the 12 wisps of `variedResult`: 9, 10 and 11 sort apart from 1 and 0.
const std::vector<int> kMemberCounts{3, 10, 9, 1, 0, 12, 2, 11, 5, 4, 8, 7};

/// `tinyResult`'s 12 wisps with `kMemberCounts[w]` members in wisp w (copies of its master),
/// wisp 1 edited and wisps 2 and 3 curled by curl curve 0.
hf::PipelineResult variedResult() {
  hf::PipelineResult result = hf::test::tinyResult(12, 0);
  hf::StrandSet members;
  const hf::StrandSet& masters = *result.masters;
  for (std::size_t w = 0; w < masters.strandCount(); ++w) {
    const std::vector<Eigen::Vector3d> points(masters.begin(w), masters.begin(w) + masters.size(w));
    for (int m = 0; m < kMemberCounts[w]; ++m) {
      members.add(points, masters.wisp[w], false, hf::StopReason::MemberLength);
    }
  }
  result.members = std::make_shared<const hf::StrandSet>(std::move(members));
  std::vector<bool> edited(12, false);
  edited[1] = true;
  result.edited = std::make_shared<const std::vector<bool>>(std::move(edited));
  std::vector<std::int32_t> curlOwner(12, -1);
  curlOwner[2] = curlOwner[3] = 0;
  result.curlOwner = std::make_shared<const std::vector<std::int32_t>>(std::move(curlOwner));
  return result;
}

/// Every selection the panel requested, in order.
struct RequestLog {
  std::vector<Wisps> requests;
  explicit RequestLog(WispsPanel& panel) {
    QObject::connect(&panel, &WispsPanel::selectionRequested,
                     [this](const Wisps& wisps) { requests.push_back(wisps); });
  }
};

class WispsPanelTest : public hf::test::PanelTest<WispsPanel, 520, 480> {
 protected:
  QTreeWidget* tree() const { return panel_->findChild<QTreeWidget*>("wisps.list"); }

  /// Clicks the middle of the row shown at position `row`, holding `modifiers`.
  void clickRow(int row, Qt::KeyboardModifiers modifiers = Qt::NoModifier) {
    QTreeWidget* list = tree();
    const QRect rect = list->visualItemRect(list->topLevelItem(row));
    QTest::mouseClick(list->viewport(), Qt::LeftButton, modifiers, rect.center());
  }

  /// Clicks the header of `column`.
  void clickHeader(Column column) {
    QHeaderView* header = tree()->header();
    const int section = static_cast<int>(column);
    const int x = header->sectionViewportPosition(section) + header->sectionSize(section) / 2;
    QTest::mouseClick(header->viewport(), Qt::LeftButton, Qt::NoModifier,
                      QPoint(x, header->height() / 2));
  }

};

}  // namespace

TEST_F(WispsPanelTest, ListsOneRowPerWispWithItsMembersAndMaster) {
  const hf::PipelineResult result = variedResult();
  RequestLog log(*panel_);
  panel_->setWisps(result);
  EXPECT_TRUE(log.requests.empty());  // filling emits nothing
  ASSERT_EQ(panel_->wispCount(), static_cast<int>(result.masters->strandCount()));
  for (std::int32_t w = 0; w < panel_->wispCount(); ++w) {
    const auto counted = std::count(result.members->wisp.begin(), result.members->wisp.end(), w);
    EXPECT_EQ(panel_->wispText(w, Column::Wisp), QString::number(w));
    EXPECT_EQ(panel_->wispText(w, Column::Members), QString::number(counted)) << "wisp " << w;
    EXPECT_EQ(panel_->wispText(w, Column::Nodes), "30");
    EXPECT_EQ(panel_->wispText(w, Column::Length), "20.0");  // tinyResult's masters: 0.2 m
    EXPECT_EQ(panel_->wispText(w, Column::Stop), "max_nodes");
  }
  EXPECT_EQ(panel_->wispText(1, Column::Edited), "yes");
  EXPECT_EQ(panel_->wispText(0, Column::Edited), "");
  EXPECT_EQ(panel_->wispText(2, Column::Curl), "0");
  EXPECT_EQ(panel_->wispText(0, Column::Curl), QString::fromUtf8("–"));
  EXPECT_EQ(panel_->wispText(12, Column::Wisp), "");
  // Rows start in wisp order.
  for (int row = 0; row < panel_->wispCount(); ++row) EXPECT_EQ(panel_->wispAt(row), row);
  EXPECT_EQ(panel_->wispAt(12), -1);
}

TEST_F(WispsPanelTest, NoResultListsNothing) {
  panel_->setWisps(hf::PipelineResult{});
  EXPECT_EQ(panel_->wispCount(), 0);
  panel_->setWisps(variedResult());
  panel_->setSelection({1, 2});
  RequestLog log(*panel_);
  panel_->setWisps(hf::PipelineResult{});
  EXPECT_EQ(panel_->wispCount(), 0);
  EXPECT_TRUE(panel_->selectedWisps().empty());
  EXPECT_TRUE(log.requests.empty());

  // Masters without members, edits or curl owners: zero members and blank columns.
  hf::PipelineResult mastersOnly;
  mastersOnly.masters = variedResult().masters;
  panel_->setWisps(mastersOnly);
  ASSERT_EQ(panel_->wispCount(), 12);
  EXPECT_EQ(panel_->wispText(5, Column::Members), "0");
  EXPECT_EQ(panel_->wispText(1, Column::Edited), "");
  EXPECT_EQ(panel_->wispText(2, Column::Curl), QString::fromUtf8("–"));
}

TEST_F(WispsPanelTest, ClickingARowRequestsItsWispAndCtrlClickTogglesAnother) {
  RequestLog log(*panel_);
  panel_->setWisps(variedResult());
  clickRow(4);
  ASSERT_EQ(log.requests.size(), 1u);
  EXPECT_EQ(log.requests.back(), Wisps({4}));

  clickRow(7, Qt::ControlModifier);
  ASSERT_EQ(log.requests.size(), 2u);
  EXPECT_EQ(log.requests.back(), Wisps({4, 7}));
  EXPECT_EQ(panel_->selectedWisps(), Wisps({4, 7}));
  clickRow(7, Qt::ControlModifier);
  ASSERT_EQ(log.requests.size(), 3u);
  EXPECT_EQ(log.requests.back(), Wisps({4}));

  // A plain click replaces the selection; Shift+click extends it from the clicked row.
  clickRow(2);
  EXPECT_EQ(log.requests.back(), Wisps({2}));
  clickRow(5, Qt::ShiftModifier);
  EXPECT_EQ(log.requests.back(), Wisps({2, 3, 4, 5}));
}

TEST_F(WispsPanelTest, SetSelectionSelectsRowsEmitsNothingAndIgnoresUnknownIds) {
  RequestLog log(*panel_);
  panel_->setWisps(variedResult());
  panel_->setSelection({9, 3, 40, -1, 3});
  EXPECT_EQ(panel_->selectedWisps(), Wisps({3, 9}));
  EXPECT_TRUE(tree()->topLevelItem(3)->isSelected());
  EXPECT_FALSE(tree()->topLevelItem(4)->isSelected());
  EXPECT_EQ(tree()->currentItem(), tree()->topLevelItem(3));
  panel_->setSelection({});
  EXPECT_TRUE(panel_->selectedWisps().empty());
  EXPECT_TRUE(log.requests.empty());

  // A click after setSelection starts from what it shows.
  panel_->setSelection({2});
  clickRow(5, Qt::ControlModifier);
  ASSERT_EQ(log.requests.size(), 1u);
  EXPECT_EQ(log.requests.back(), Wisps({2, 5}));
}

TEST_F(WispsPanelTest, SetSelectionScrollsTheFirstSelectedRowIntoView) {
  panel_->setWisps(hf::test::tinyResult(400, 1));
  panel_->setSelection({350, 380});
  QApplication::processEvents();
  const QRect row = tree()->visualItemRect(tree()->topLevelItem(350));
  EXPECT_TRUE(tree()->viewport()->rect().intersects(row));
}

TEST_F(WispsPanelTest, SortingByMembersIsNumeric) {
  panel_->setWisps(variedResult());
  panel_->setSelection({1, 5});
  clickHeader(Column::Members);
  ASSERT_EQ(tree()->sortColumn(), static_cast<int>(Column::Members));
  std::vector<int> shown;
  for (int row = 0; row < panel_->wispCount(); ++row) {
    shown.push_back(panel_->wispText(panel_->wispAt(row), Column::Members).toInt());
  }
  std::vector<int> expected = kMemberCounts;
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(shown, expected);  // 9, 10, 11, 12: not 1, 10, 11, 12, 2, ...
  EXPECT_EQ(panel_->selectedWisps(), Wisps({1, 5}));  // sorting keeps the selection

  // A new result keeps the sort order and the wisps that still exist.
  clickHeader(Column::Members);  // descending
  panel_->setWisps(variedResult());
  EXPECT_EQ(panel_->wispAt(0), 5);  // 12 members
  EXPECT_EQ(panel_->wispAt(11), 4);  // none
  EXPECT_EQ(panel_->selectedWisps(), Wisps({1, 5}));
}

TEST_F(WispsPanelTest, DoubleClickActivatesTheWisp) {
  Wisps activated;  // std::int32_t is no Qt metatype, so a lambda records it, not a QSignalSpy
  QObject::connect(panel_.get(), &WispsPanel::wispActivated,
                   [&](std::int32_t wisp) { activated.push_back(wisp); });
  panel_->setWisps(variedResult());
  const QRect rect = tree()->visualItemRect(tree()->topLevelItem(3));
  // On a widget QTest::mouseDClick sends the double-click event alone; the view acts on it
  // only after a press on the same row, as a real double click starts.
  QTest::mousePress(tree()->viewport(), Qt::LeftButton, Qt::NoModifier, rect.center());
  QTest::mouseDClick(tree()->viewport(), Qt::LeftButton, Qt::NoModifier, rect.center());
  EXPECT_EQ(activated, Wisps({3}));
}

TEST_F(WispsPanelTest, FilterMatchesIdsRangesOrText) {
  const QStringList texts{"7", "3", "30", "20.0", "cut", QString::fromUtf8("–"), "yes"};
  EXPECT_TRUE(WispsPanel::matchesFilter("", 7, texts));
  EXPECT_TRUE(WispsPanel::matchesFilter("3, 7-12", 7, texts));
  EXPECT_TRUE(WispsPanel::matchesFilter("12 - 7", 9, texts));
  EXPECT_FALSE(WispsPanel::matchesFilter("3, 8-12", 7, texts));
  EXPECT_FALSE(WispsPanel::matchesFilter("30", 7, texts));  // ids, not the node count
  EXPECT_TRUE(WispsPanel::matchesFilter("CUT", 7, texts));
  EXPECT_FALSE(WispsPanel::matchesFilter("max_nodes", 7, texts));

  RequestLog log(*panel_);
  panel_->setWisps(variedResult());
  panel_->setSelection({0, 5});
  panel_->findChild<QLineEdit*>("wisps.filter")->setText("4-6, 9");
  EXPECT_EQ(panel_->visibleWispCount(), 4);
  EXPECT_TRUE(tree()->topLevelItem(0)->isHidden());
  EXPECT_EQ(panel_->selectedWisps(), Wisps({0, 5}));  // hidden rows stay selected
  panel_->setFilter("yes");
  EXPECT_EQ(panel_->filter(), "yes");
  EXPECT_EQ(panel_->visibleWispCount(), 1);  // the edited wisp
  panel_->setWisps(variedResult());           // the filter applies to new rows
  EXPECT_EQ(panel_->visibleWispCount(), 1);
  panel_->setFilter("");
  EXPECT_EQ(panel_->visibleWispCount(), 12);
  EXPECT_TRUE(log.requests.empty());
}

// A thousand wisps (K = 1000, the largest example size) fill and select whole; timing is left to
// measurements, the machines being shared.
TEST_F(WispsPanelTest, FillsAndSelectsAThousandWisps) {
  const hf::PipelineResult result = hf::test::tinyResult(1000, 4);
  panel_->setSelection({1, 2, 3});
  panel_->setWisps(result);
  EXPECT_EQ(panel_->wispCount(), 1000);
  EXPECT_EQ(panel_->wispText(999, Column::Members), "4");
  Wisps all(1000);
  for (std::int32_t w = 0; w < 1000; ++w) all[static_cast<std::size_t>(w)] = w;
  panel_->setSelection(all);
  EXPECT_EQ(panel_->selectedWisps().size(), 1000u);
}
