// SPDX-License-Identifier: GPL-3.0-or-later
#include "hf/widgets/layers_binding.h"

#include "hf/widgets/field_layers.h"
#include "hf/widgets/hair_scene.h"
#include "hf/widgets/hair_viewport.h"
#include "hf/widgets/layers_panel.h"
#include "hf/widgets/statistics_panel.h"

namespace hf::widgets {
namespace {

/// Panel -> viewport: the initial state (check boxes from the viewport, style from the panel).
void syncLayers(LayersPanel& panel, HairViewport& viewport) {
  for (int i = 0; i < kLayerCount; ++i) {
    const auto layer = static_cast<Layer>(i);
    panel.setLayerChecked(layer, viewport.scene().layerVisible(layer));
  }
  for (int i = 0; i < kFieldLayerCount; ++i) {
    const auto layer = static_cast<FieldLayer>(i);
    panel.setFieldLayerChecked(layer, viewport.fieldLayers().layerVisible(layer));
  }
  // The panel's style controls start from their own defaults; make the field layers match.
  viewport.fieldLayers().setGlyphMode(panel.glyphMode());
  viewport.fieldLayers().setStride(panel.stride());
  viewport.fieldLayers().setSlice(panel.sliceAxis(), panel.slicePosition());
  viewport.fieldLayers().setSeedMode(panel.seedMode());
  viewport.setStrandColoring(panel.strandColoring());
  viewport.fieldLayers().setFillLayer(kAllLayers);
}

}  // namespace

void bindLayers(LayersPanel& panel, HairViewport& viewport) {
  syncLayers(panel, viewport);
  HairViewport* view = &viewport;
  QObject::connect(&panel, &LayersPanel::layerToggled, view, [view](Layer layer, bool on) {
    view->scene().setLayerVisible(layer, on);
    view->renderNow();
  });
  QObject::connect(&panel, &LayersPanel::headOpacityChanged, view, [view](double opacity) {
    view->scene().setHeadOpacity(opacity);
    view->renderNow();
  });
  QObject::connect(&panel, &LayersPanel::fieldLayerToggled, view,
                   [view](FieldLayer layer, bool on) {
                     view->fieldLayers().setLayerVisible(layer, on);
                     view->renderNow();
                   });
  QObject::connect(&panel, &LayersPanel::strandColoringChanged, view,
                   [view](StrandColoring coloring) { view->setStrandColoring(coloring); });
  QObject::connect(&panel, &LayersPanel::glyphModeChanged, view, [view](GlyphMode mode) {
    view->fieldLayers().setGlyphMode(mode);
    view->renderNow();
  });
  QObject::connect(&panel, &LayersPanel::sliceChanged, view, [view](int axis, double fraction) {
    view->fieldLayers().setSlice(axis, fraction);
    view->renderNow();
  });
  QObject::connect(&panel, &LayersPanel::strideChanged, view, [view](int stride) {
    view->fieldLayers().setStride(stride);
    view->renderNow();
  });
  QObject::connect(&panel, &LayersPanel::seedModeChanged, view, [view](SeedMode mode) {
    view->fieldLayers().setSeedMode(mode);
    view->renderNow();
  });
  QObject::connect(&panel, &LayersPanel::fillLayerChanged, view, [view](int layer) {
    view->fieldLayers().setFillLayer(layer);
    view->renderNow();
  });
}

void bindFillLayerPlot(LayersPanel& panel, StatisticsPanel& statistics) {
  StatisticsPanel* stats = &statistics;
  QObject::connect(&panel, &LayersPanel::fillLayerChanged, stats,
                   [stats](int layer) { stats->setCurrentFillLayer(layer); });
}

}  // namespace hf::widgets
