// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QWidget>
#include <array>

#include "hf/widgets/field_layers.h"
#include "hf/widgets/hair_scene.h"

class QCheckBox;
class QComboBox;
class QGridLayout;
class QGroupBox;
class QSlider;
class QSpinBox;
class QWidget;

namespace hf::widgets {

class LayerPlayer;

// === Layers panel

/// \brief Check boxes for every layer of the scene (head, scalp, masters, members, curves, scalp
/// regions, reference strands) and of the field inspection (constraints, glyphs, weak nodes,
/// streamlines, colour bar), with each layer's style next to it: strand colouring, glyph mode
/// (sub-sampled stride or a slice plane with its axis and position), the streamline seeds, and
/// the fill layer the glyphs and slice show (a `LayerPlayer`: slider and play button, named
/// `fill.*`).
///
/// A plain Qt form: it owns no scene and changes nothing by itself. Every control emits an
/// intent signal; the application forwards it to the viewport. Each control's objectName is
/// its role (`layer.members`, `field.glyphs`, `glyphs.mode`, `slice.position`, ...).
class LayersPanel : public QWidget {
  Q_OBJECT

 public:
  /// \brief Scene layers checked (scalp regions unchecked), field layers unchecked, default styles.
  explicit LayersPanel(QWidget* parent = nullptr);
  ~LayersPanel() override;

  /// \brief Shows `visible` for a scene layer without emitting a signal.
  void setLayerChecked(Layer layer, bool visible);
  /// \brief Shows `visible` for a field layer without emitting a signal.
  void setFieldLayerChecked(FieldLayer layer, bool visible);
  /// \brief Whether the box of scene layer `layer` is checked.
  bool layerChecked(Layer layer) const;
  /// \brief Whether the box of field layer `layer` is checked.
  bool fieldLayerChecked(FieldLayer layer) const;
  /// \brief The colouring the combo box shows.
  StrandColoring strandColoring() const;
  /// \brief The glyph mode the combo box shows.
  GlyphMode glyphMode() const;
  /// \brief The slice axis shown (0, 1, 2 for x, y, z).
  int sliceAxis() const;
  /// \brief The slice position shown, a fraction in [0, 1] across the grid.
  double slicePosition() const;
  /// \brief The sub-sampling stride shown.
  int stride() const;
  /// \brief The streamline seed mode shown.
  SeedMode seedMode() const;
  /// \brief The fill of the field on screen has `count` layers (see `LayerPlayer::setLayerCount`).
  void setFillLayerCount(int count);
  /// \brief The fill layer's slider and play button.
  LayerPlayer* layerPlayer() const noexcept { return player_; }

 signals:
  /// \brief The user checked or unchecked a scene layer.
  void layerToggled(hf::widgets::Layer layer, bool visible);
  /// \brief The head opacity slider moved, in [0, 1].
  void headOpacityChanged(double opacity);
  /// \brief The user checked or unchecked a field layer.
  void fieldLayerToggled(hf::widgets::FieldLayer layer, bool visible);
  /// \brief The user chose how strands are coloured.
  void strandColoringChanged(hf::widgets::StrandColoring coloring);
  /// \brief The user switched between sub-sampled and slice glyphs.
  void glyphModeChanged(hf::widgets::GlyphMode mode);
  /// \brief The slice plane moved: `axis` 0, 1, 2 for x, y, z and `fraction` in [0, 1].
  void sliceChanged(int axis, double fraction);
  /// \brief The sub-sampling stride changed (nodes along each axis).
  void strideChanged(int stride);
  /// \brief The user chose where streamlines start.
  void seedModeChanged(hf::widgets::SeedMode mode);
  /// \brief The fill layer to show changed (a layer k, or kAllLayers), by the slider or play.
  void fillLayerChanged(int layer);

 private:
  QGroupBox* createSceneGroup();
  /// The strand colouring row under the scene layers, at `row` of `grid`.
  void addColoringRow(QGridLayout* grid, int row);
  QGroupBox* createFieldGroup();
  /// The glyph mode, stride and slice rows from `row` of `grid`; returns the next free row.
  int addGlyphRows(QGridLayout* grid, int row);
  void updateGlyphRows();

  std::array<QCheckBox*, kLayerCount> layerBoxes_{};
  std::array<QCheckBox*, kFieldLayerCount> fieldBoxes_{};
  QComboBox* coloring_ = nullptr;
  QComboBox* glyphMode_ = nullptr;
  QSpinBox* stride_ = nullptr;
  QComboBox* sliceAxis_ = nullptr;
  QSlider* slicePosition_ = nullptr;
  QComboBox* seedMode_ = nullptr;
  QWidget* strideRow_ = nullptr;
  QWidget* sliceRow_ = nullptr;
  LayerPlayer* player_ = nullptr;
};

}  // namespace hf::widgets

Q_DECLARE_METATYPE(hf::widgets::Layer)
Q_DECLARE_METATYPE(hf::widgets::FieldLayer)
