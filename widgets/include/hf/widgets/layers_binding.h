// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

namespace hf::widgets {

class HairViewport;
class LayersPanel;
class StatisticsPanel;

// === Layers panel -> viewport

/// \brief Makes `viewport` follow `panel`: every layer toggle, the head's opacity, the strand
/// colouring and the field layers' style (glyph mode, stride, slice, seed mode) reach the
/// viewport's scene and field layers, which are re-rendered. View state only, never a document.
///
/// First the panel's check boxes take the viewport's current layer visibility, and the field
/// layers and strand colouring take the panel's style controls (whose defaults they keep).
/// The connections live as long as both objects.
void bindLayers(LayersPanel& panel, HairViewport& viewport);

/// \brief Marks the fill layer `panel` shows on `statistics`' layer plot.
void bindFillLayerPlot(LayersPanel& panel, StatisticsPanel& statistics);

}  // namespace hf::widgets
