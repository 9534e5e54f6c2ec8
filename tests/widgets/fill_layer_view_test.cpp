// SPDX-License-Identifier: GPL-3.0-or-later
// The field panel's fill layers (§1 of issue 11): the glyphs and weak nodes after layer k, the
// newest layer highlighted, the layer slider and play button, and the plot of the layers.
#include <gtest/gtest.h>

#include <QSignalSpy>
#include <QSlider>
#include <QToolButton>
#include <algorithm>
#include <array>
#include <memory>
#include <vector>

#include "hf/field/fill_layers.h"
#include "hf/pipeline.h"
#include "hf/widgets/field_layers.h"
#include "hf/widgets/layer_player.h"
#include "hf/widgets/layer_plot.h"
#include "hf/widgets/layers_panel.h"
#include "qt_fixture.h"
#include "support/builders.h"

namespace {

using hf::VectorField;
using hf::widgets::FieldLayers;
using hf::widgets::GlyphMode;
using hf::widgets::kAllLayers;

constexpr double kStop = 0.05;  // the documents' growth.stop

/// One falling curve at the back of the mannequin head, through the whole pipeline.
std::shared_ptr<const VectorField> realField() {
  static const std::shared_ptr<const VectorField> field = [] {
    hf::Pipeline pipeline;
    auto result = pipeline.run(
        hf::test::documentWith({hf::test::fallingCurve(*hf::test::mannequinHeadModel(), 0.0)},
                               20, 5),
        ".");
    EXPECT_TRUE(result.has_value());
    return result.has_value() ? result.value().field : nullptr;
  }();
  return field;
}

struct Sampled {
  int strong = 0;  // 0 <= hops <= k, |v| >= stop: glyphs
  int weak = 0;    // 0 <= hops <= k, |v| < stop: grey points
  int front = 0;   // hops == k: the highlighted newest layer
};

/// Counts the sampled nodes reached by layer `k` by hand: the stride lattice (Subsampled) or
/// node plane `plane` of `axis` (Slice, when `axis` >= 0).
Sampled sampledNodes(const VectorField& field, std::int32_t k, int stride, int axis = -1,
                     int plane = 0) {
  Sampled s;
  const auto& dims = field.grid.dims;
  for (int z = 0; z < dims[2]; ++z) {
    for (int y = 0; y < dims[1]; ++y) {
      for (int x = 0; x < dims[0]; ++x) {
        const std::array<int, 3> ijk{x, y, z};
        const bool picked = axis >= 0 ? ijk[static_cast<std::size_t>(axis)] == plane
                                      : x % stride == 0 && y % stride == 0 && z % stride == 0;
        if (!picked) continue;
        const auto node = static_cast<std::size_t>(field.grid.index(x, y, z));
        const std::int32_t hops = field.hops[node];
        if (hops < 0 || hops > k) continue;
        const bool weak = field.vectors[node].cast<double>().norm() < kStop;
        (weak ? s.weak : s.strong) += 1;
        if (hops == k) ++s.front;
      }
    }
  }
  return s;
}

TEST(FillLayerView, GlyphsAtLayerKAreTheSampledNodesReachedByK) {
  const auto field = realField();
  ASSERT_TRUE(field);
  const auto layers = hf::fillLayers(*field);
  ASSERT_GT(layers.size(), 4u);
  FieldLayers view;
  view.setField(field, kStop, {}, {});
  EXPECT_EQ(view.fillLayer(), kAllLayers);
  EXPECT_EQ(view.frontCount(), 0);
  const auto last = static_cast<std::int32_t>(layers.size() - 1);
  for (const std::int32_t k : {0, 1, 3, last / 2, last}) {
    view.setFillLayer(k);
    const Sampled expected = sampledNodes(*field, k, view.stride());
    EXPECT_EQ(view.glyphCount(), expected.strong) << "layer " << k;
    EXPECT_EQ(view.weakNodeCount(), expected.weak) << "layer " << k;
    EXPECT_EQ(view.frontCount(), expected.front) << "layer " << k;
    EXPECT_GT(view.glyphCount() + view.weakNodeCount(), 0) << "layer " << k;
  }
  // Every layer is the whole field again, without a highlight.
  view.setFillLayer(kAllLayers);
  const Sampled all = sampledNodes(*field, kAllLayers, view.stride());
  EXPECT_EQ(view.glyphCount(), all.strong);
  EXPECT_EQ(view.weakNodeCount(), all.weak);
  EXPECT_EQ(view.frontCount(), 0);
  // Nodes reached by layer k grow with k, and the sample at the last layer is the whole field.
  EXPECT_EQ(sampledNodes(*field, last, view.stride()).strong, all.strong);
}

TEST(FillLayerView, TheSliceShowsOnlyNodesReachedByK) {
  const auto field = realField();
  ASSERT_TRUE(field);
  FieldLayers view;
  view.setField(field, kStop, {}, {});
  view.setGlyphMode(GlyphMode::Slice);
  view.setSlice(2, 0.4);
  const int plane = view.sliceIndex();
  int before = -1;
  for (const std::int32_t k : {0, 2, 5, 9}) {
    view.setFillLayer(k);
    const Sampled expected = sampledNodes(*field, k, 1, 2, plane);
    EXPECT_EQ(view.glyphCount(), expected.strong) << "layer " << k;
    EXPECT_EQ(view.weakNodeCount(), expected.weak) << "layer " << k;
    EXPECT_EQ(view.frontCount(), expected.front) << "layer " << k;
    const int shown = view.glyphCount() + view.weakNodeCount();
    EXPECT_GE(shown, before);
    before = shown;
  }
}

using LayerPlayerTest = hf::test::PanelTest<hf::widgets::LayerPlayer, 300, 40>;

TEST_F(LayerPlayerTest, SliderSpansTheLayersAndEndsOnAll) {
  EXPECT_FALSE(panel_->isEnabled());
  EXPECT_EQ(panel_->layer(), kAllLayers);
  panel_->setLayerCount(7);
  EXPECT_TRUE(panel_->isEnabled());
  QSlider* slider = panel_->slider();
  EXPECT_EQ(slider->maximum() - slider->minimum() + 1, 7);
  EXPECT_EQ(slider->minimum(), 0);
  EXPECT_EQ(panel_->layer(), kAllLayers);
  QSignalSpy changed(panel_.get(), &hf::widgets::LayerPlayer::layerChanged);
  slider->setValue(3);
  ASSERT_EQ(changed.count(), 1);
  EXPECT_EQ(changed.takeFirst().at(0).value<int>(), 3);
  // Fewer layers: the layer still exists and stays; then it does not, and the slider ends.
  panel_->setLayerCount(5);
  EXPECT_EQ(panel_->layer(), 3);
  EXPECT_EQ(changed.count(), 0);
  panel_->setLayerCount(3);
  EXPECT_EQ(panel_->layer(), kAllLayers);
  EXPECT_EQ(changed.count(), 1);
}

TEST_F(LayerPlayerTest, PlayAdvancesAndStopsAtTheEnd) {
  panel_->setLayerCount(5);
  QSignalSpy changed(panel_.get(), &hf::widgets::LayerPlayer::layerChanged);
  panel_->play();
  EXPECT_TRUE(panel_->playing());
  EXPECT_EQ(panel_->layer(), 0);  // from the end it starts over at layer 0
  for (std::int32_t k = 1; k <= 3; ++k) {
    panel_->step();
    EXPECT_EQ(panel_->layer(), k);
    EXPECT_TRUE(panel_->playing());
  }
  panel_->step();  // the end: every layer, and the timer stops
  EXPECT_EQ(panel_->layer(), kAllLayers);
  EXPECT_FALSE(panel_->playing());
  ASSERT_EQ(changed.count(), 5);
  EXPECT_EQ(changed.at(4).at(0).value<int>(), kAllLayers);
}

TEST_F(LayerPlayerTest, TheButtonPlaysOnTheTimerAndPausesWhenPressedAgain) {
  panel_->setLayerCount(4);
  panel_->setInterval(1);
  auto* button = panel_->findChild<QToolButton*>(QStringLiteral("fill.play"));
  ASSERT_NE(button, nullptr);
  button->click();
  EXPECT_TRUE(panel_->playing());
  button->click();
  EXPECT_FALSE(panel_->playing());
  const std::int32_t paused = panel_->layer();
  EXPECT_NE(paused, kAllLayers);
  button->click();
  // The timer alone reaches the end and stops.
  QTRY_VERIFY_WITH_TIMEOUT(!panel_->playing(), 10000);
  EXPECT_EQ(panel_->layer(), kAllLayers);
  EXPECT_FALSE(button->isChecked());
}

using LayerPlotTest = hf::test::PanelTest<hf::widgets::LayerPlot, 300, 140>;

TEST_F(LayerPlotTest, OnePointPerLayerFallingWithTheDecay) {
  const auto field = realField();
  ASSERT_TRUE(field);
  const auto layers = hf::fillLayers(*field);
  panel_->setLayers(layers, kStop);
  EXPECT_EQ(panel_->pointCount(), static_cast<int>(layers.size()));
  const auto points = panel_->curvePoints();
  ASSERT_EQ(points.size(), layers.size());
  for (std::size_t k = 1; k < points.size(); ++k) {
    EXPECT_GT(points[k].x(), points[k - 1].x());
    // Larger mean |v| is higher on screen (smaller y).
    EXPECT_EQ(points[k].y() < points[k - 1].y(),
              layers[k].meanMagnitude > layers[k - 1].meanMagnitude);
  }
  EXPECT_EQ(panel_->currentLayer(), -1);
  panel_->setCurrentLayer(2);
  EXPECT_EQ(panel_->currentLayer(), 2);
  panel_->setCurrentLayer(kAllLayers);
  EXPECT_EQ(panel_->currentLayer(), -1);
  const QImage image = panel_->grab().toImage();
  EXPECT_FALSE(image.isNull());
}

using LayersPanelFillTest = hf::test::PanelTest<hf::widgets::LayersPanel, 300, 700>;

TEST_F(LayersPanelFillTest, SliderFollowsTheLayerCountAndEmitsTheLayer) {
  panel_->setFillLayerCount(12);
  auto* slider = panel_->findChild<QSlider*>(QStringLiteral("fill.layer"));
  ASSERT_NE(slider, nullptr);
  EXPECT_EQ(slider->maximum() - slider->minimum() + 1, 12);
  QSignalSpy changed(panel_.get(), &hf::widgets::LayersPanel::fillLayerChanged);
  slider->setValue(4);
  ASSERT_EQ(changed.count(), 1);
  EXPECT_EQ(changed.at(0).at(0).value<int>(), 4);
  slider->setValue(slider->maximum());
  EXPECT_EQ(changed.at(1).at(0).value<int>(), kAllLayers);
}

}  // namespace
