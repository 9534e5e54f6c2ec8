// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QWidget>
#include <cstdint>

#include "hf/widgets/field_layers.h"

class QLabel;
class QSlider;
class QTimer;
class QToolButton;

namespace hf::widgets {

// === Layer player

/// \brief A slider over the layers of equation (1)'s fill (0 .. last layer) and a play button
/// that steps through them on a timer.
///
/// The slider's last position is the whole field ("all layers"); every other position k shows
/// the field after layer k. Play starts from layer 0 when at the end, advances one layer per
/// tick and stops at the end; pressing it while playing pauses. A plain Qt form: it emits
/// `layerChanged` and changes nothing else. Children are named `fill.layer` (the slider),
/// `fill.play` and `fill.label`.
class LayerPlayer : public QWidget {
  Q_OBJECT

 public:
  /// \brief No layers (disabled) until `setLayerCount`.
  explicit LayerPlayer(QWidget* parent = nullptr);
  ~LayerPlayer() override;

  /// \brief The fill has `count` layers: the slider spans 0 .. count - 1. The shown layer is
  /// kept when it still exists, else (and when it was "all") the slider goes to the end; emits
  /// `layerChanged` when the layer shown changes. Stops playing when `count` is 0.
  void setLayerCount(int count);
  /// \brief Layers of the fill (0 without a field).
  int layerCount() const noexcept { return count_; }
  /// \brief Shows layer `k` (clamped; the last layer or kAllLayers shows all), emitting
  /// `layerChanged` when it changes.
  void setLayer(std::int32_t k);
  /// \brief The layer shown: k, or kAllLayers at the slider's end (and without layers).
  std::int32_t layer() const;
  /// \brief Starts stepping (from layer 0 when at the end); no effect without layers.
  void play();
  /// \brief Stops stepping, keeping the layer shown.
  void pause();
  /// \brief Whether the timer steps through the layers.
  bool playing() const;
  /// \brief Advances one layer as a timer tick does; stops playing at the end.
  void step();
  /// \brief Milliseconds between two layers while playing (default 250).
  void setInterval(int milliseconds);
  /// \brief The slider (for tests and focus).
  QSlider* slider() const noexcept { return slider_; }

 signals:
  /// \brief The layer shown changed: k, or kAllLayers for the whole field.
  void layerChanged(int layer);
  /// \brief Playing started or stopped.
  void playingChanged(bool playing);

 private:
  void updateLabel();
  void setPlaying(bool on);

  int count_ = 0;
  QSlider* slider_ = nullptr;
  QToolButton* play_ = nullptr;
  QLabel* label_ = nullptr;
  QTimer* timer_ = nullptr;
};

}  // namespace hf::widgets
