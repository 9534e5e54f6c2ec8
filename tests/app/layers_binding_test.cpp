// SPDX-License-Identifier: GPL-3.0-or-later
// widgets::bindLayers: the layers panel drives a viewport's scene and field layers (the
// viewport needs an X display; without one the tests skip).
#include <QCheckBox>
#include <QComboBox>
#include <QSpinBox>
#include <QTest>
#include <memory>

#include "app/app_test.h"
#include "hf/widgets/field_layers.h"
#include "hf/widgets/hair_scene.h"
#include "hf/widgets/hair_viewport.h"
#include "hf/widgets/layers_binding.h"
#include "hf/widgets/layers_panel.h"

namespace {

using hf::widgets::FieldLayer;
using hf::widgets::Layer;

class LayersBindingTest : public QObject {
  Q_OBJECT

 private slots:
  void init();
  void cleanup();
  void panelStartsFromTheViewportsLayers();
  void togglesReachTheSceneAndTheFieldLayers();
  void styleControlsReachTheFieldLayers();

 private:
  std::unique_ptr<hf::widgets::LayersPanel> panel_;
  std::unique_ptr<hf::widgets::HairViewport> viewport_;
};

void LayersBindingTest::init() {
  if (!hf::test::haveDisplay()) QSKIP("no X display");
  panel_ = std::make_unique<hf::widgets::LayersPanel>();
  viewport_ = std::make_unique<hf::widgets::HairViewport>();
}

void LayersBindingTest::cleanup() {
  panel_.reset();
  viewport_.reset();
}

void LayersBindingTest::panelStartsFromTheViewportsLayers() {
  // The viewport's state differs from the panel's before binding.
  viewport_->scene().setLayerVisible(Layer::Scalp, !panel_->layerChecked(Layer::Scalp));
  viewport_->fieldLayers().setLayerVisible(FieldLayer::WeakNodes,
                                           !panel_->fieldLayerChecked(FieldLayer::WeakNodes));
  hf::widgets::bindLayers(*panel_, *viewport_);
  for (int i = 0; i < hf::widgets::kLayerCount; ++i) {
    const auto layer = static_cast<Layer>(i);
    QCOMPARE(panel_->layerChecked(layer), viewport_->scene().layerVisible(layer));
  }
  for (int i = 0; i < hf::widgets::kFieldLayerCount; ++i) {
    const auto layer = static_cast<FieldLayer>(i);
    QCOMPARE(panel_->fieldLayerChecked(layer), viewport_->fieldLayers().layerVisible(layer));
  }
  QCOMPARE(viewport_->fieldLayers().glyphMode(), panel_->glyphMode());
  QCOMPARE(viewport_->fieldLayers().stride(), panel_->stride());
  QCOMPARE(viewport_->fieldLayers().sliceAxis(), panel_->sliceAxis());
  QCOMPARE(viewport_->fieldLayers().seedMode(), panel_->seedMode());
  QCOMPARE(viewport_->strandColoring(), panel_->strandColoring());
}

void LayersBindingTest::togglesReachTheSceneAndTheFieldLayers() {
  hf::widgets::bindLayers(*panel_, *viewport_);
  auto* members = panel_->findChild<QCheckBox*>("layer.members");
  auto* glyphs = panel_->findChild<QCheckBox*>("field.glyphs");
  QVERIFY(members && glyphs);
  const bool wasMembers = viewport_->scene().layerVisible(Layer::Members);
  members->click();
  QCOMPARE(viewport_->scene().layerVisible(Layer::Members), !wasMembers);
  members->click();
  QCOMPARE(viewport_->scene().layerVisible(Layer::Members), wasMembers);
  const bool wasGlyphs = viewport_->fieldLayers().layerVisible(FieldLayer::Glyphs);
  glyphs->click();
  QCOMPARE(viewport_->fieldLayers().layerVisible(FieldLayer::Glyphs), !wasGlyphs);
}

void LayersBindingTest::styleControlsReachTheFieldLayers() {
  hf::widgets::bindLayers(*panel_, *viewport_);
  auto* mode = panel_->findChild<QComboBox*>("glyphs.mode");
  auto* coloring = panel_->findChild<QComboBox*>("strands.coloring");
  auto* axis = panel_->findChild<QComboBox*>("slice.axis");
  QVERIFY(mode && coloring && axis);
  mode->setCurrentIndex((mode->currentIndex() + 1) % mode->count());
  QCOMPARE(viewport_->fieldLayers().glyphMode(), panel_->glyphMode());
  coloring->setCurrentIndex((coloring->currentIndex() + 1) % coloring->count());
  QCOMPARE(viewport_->strandColoring(), panel_->strandColoring());
  axis->setCurrentIndex((axis->currentIndex() + 1) % axis->count());
  QCOMPARE(viewport_->fieldLayers().sliceAxis(), panel_->sliceAxis());
  if (auto* stride = panel_->findChild<QSpinBox*>("glyphs.stride")) {
    stride->setValue(stride->value() + 1);
    QCOMPARE(viewport_->fieldLayers().stride(), panel_->stride());
  }
}

}  // namespace

HF_APP_TEST(LayersBindingTest);

#include "layers_binding_test.moc"
