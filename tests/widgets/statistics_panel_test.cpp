// SPDX-License-Identifier: GPL-3.0-or-later
// The statistics panel shows core's statisticsOf (hf/io/statistics.h): these numbers are
// counted by hand from tinyResult and a 12-node field.
#include "hf/widgets/statistics_panel.h"

#include <gtest/gtest.h>

#include <QLabel>
#include <QLocale>
#include <QProgressBar>
#include <memory>

#include "hf/widgets/field_layers.h"
#include "hf/widgets/layer_plot.h"
#include "qt_fixture.h"
#include "tiny_result.h"

namespace {

using hf::widgets::StatisticsPanel;
using StatisticsPanelTest = hf::test::PanelTest<StatisticsPanel, 320, 700>;

QString count(qulonglong n) { return QLocale().toString(n); }

/// tinyResult (12 wisps of 1 master and 8 members, 30 nodes each, 3 curves) with a 2 x 3 x 2
/// field: 2 nodes constrained, 5 reached, 4 inside the head, 3 unreached.
hf::PipelineResult resultWithField() {
  hf::PipelineResult result = hf::test::tinyResult(12, 8);
  hf::VectorField field;
  field.grid.dims = {2, 3, 2};
  field.grid.cell = 0.004;
  constexpr std::int32_t B = hf::VectorField::kBlocked, U = hf::VectorField::kUnreached;
  field.hops = {0, 0, 1, 2, 1, B, B, B, B, U, U, U};
  field.constrained = {1, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0};
  // |v| 1 at the constraints, 0.5 and 0.25 one and two layers out; zero elsewhere.
  field.vectors.assign(12, Eigen::Vector3f::Zero());
  field.vectors[0] = field.vectors[1] = Eigen::Vector3f(0.0f, -1.0f, 0.0f);
  field.vectors[2] = field.vectors[4] = Eigen::Vector3f(0.0f, -0.5f, 0.0f);
  field.vectors[3] = Eigen::Vector3f(0.0f, -0.25f, 0.0f);
  field.curve.assign(12, -1);
  result.field = std::make_shared<const hf::VectorField>(std::move(field));
  return result;
}

TEST_F(StatisticsPanelTest, ShowsTheCountsOfTheResult) {
  panel_->setResult(resultWithField(), 0.25);
  EXPECT_EQ(panel_->valueText("wisps"), count(12));
  EXPECT_EQ(panel_->valueText("masters"), count(12));
  EXPECT_EQ(panel_->valueText("members"), count(96));
  EXPECT_EQ(panel_->valueText("strands"), count(108));
  EXPECT_EQ(panel_->valueText("nodes"), count(108 * 30));
  EXPECT_EQ(panel_->valueText("curves"), count(3));
  EXPECT_EQ(panel_->valueText("grid"), QStringLiteral("2 × 3 × 2"));
  auto* grid = panel_->findChild<QLabel*>(QStringLiteral("stats.grid"));
  ASSERT_NE(grid, nullptr);
  EXPECT_EQ(grid->toolTip(), QStringLiteral("12 nodes, cell 4 mm"));
  EXPECT_EQ(panel_->valueText("constrained"), count(2));
  EXPECT_EQ(panel_->valueText("reached"), QStringLiteral("5 (42%)"));
  EXPECT_EQ(panel_->valueText("blocked"), count(4));
  EXPECT_EQ(panel_->valueText("stopcount.max_nodes"), count(12));
  EXPECT_EQ(panel_->valueText("stopcount.member_length"), count(96));
  EXPECT_EQ(panel_->valueText("stopcount.weak_field"), count(0));
  // The bars are shares in thousandths of every strand.
  auto* bar = panel_->findChild<QProgressBar*>(QStringLiteral("stats.stop.member_length"));
  ASSERT_NE(bar, nullptr);
  EXPECT_EQ(bar->value(), 1000 * 96 / 108);
  EXPECT_EQ(bar->toolTip(), QStringLiteral("%1 of %2 strands").arg(count(96), count(108)));
  EXPECT_EQ(panel_->valueText("wall"), QStringLiteral("250 ms"));
}

TEST_F(StatisticsPanelTest, PlotsTheFillLayersAndMarksTheCurrentOne) {
  panel_->setResult(resultWithField(), 0.25);
  const hf::widgets::LayerPlot* plot = panel_->layerPlot();
  ASSERT_NE(plot, nullptr);
  // hops 0, 0, 1, 2, 1: three layers of 2, 2 and 1 nodes, mean |v| 1, 0.5, 0.25.
  ASSERT_EQ(plot->pointCount(), 3);
  EXPECT_EQ(plot->layers()[0].nodes, 2);
  EXPECT_EQ(plot->layers()[1].nodes, 2);
  EXPECT_EQ(plot->layers()[2].nodes, 1);
  EXPECT_DOUBLE_EQ(plot->layers()[1].meanMagnitude, 0.5);
  EXPECT_EQ(plot->currentLayer(), -1);
  EXPECT_EQ(panel_->valueText("layer"),
            QStringLiteral("3 layers; mean |v| 1.000 at layer 0, 0.250 at layer 2"));
  panel_->setCurrentFillLayer(1);
  EXPECT_EQ(plot->currentLayer(), 1);
  EXPECT_EQ(panel_->valueText("layer"), QStringLiteral("Layer 1: 2 nodes, mean |v| 0.500"));
  // A new result keeps the mark while the layer exists.
  panel_->setResult(resultWithField(), 0.25);
  EXPECT_EQ(plot->currentLayer(), 1);
  panel_->setCurrentFillLayer(hf::widgets::kAllLayers);
  EXPECT_EQ(plot->currentLayer(), -1);
  panel_->clear();
  EXPECT_EQ(plot->pointCount(), 0);
}

}  // namespace
