// SPDX-License-Identifier: GPL-3.0-or-later
#include "hf/widgets/layer_player.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QSignalBlocker>
#include <QSlider>
#include <QStyle>
#include <QTimer>
#include <QToolButton>
#include <algorithm>

namespace hf::widgets {
namespace {

constexpr int kDefaultIntervalMs = 250;

}  // namespace

LayerPlayer::LayerPlayer(QWidget* parent) : QWidget(parent) {
  play_ = new QToolButton;
  play_->setObjectName("fill.play");
  play_->setCheckable(true);
  play_->setIcon(style()->standardIcon(QStyle::SP_MediaPlay));
  play_->setToolTip(tr("Play the fill of equation (1) layer by layer; press again to pause"));
  slider_ = new QSlider(Qt::Horizontal);
  slider_->setObjectName("fill.layer");
  slider_->setRange(0, 0);
  slider_->setPageStep(1);
  slider_->setToolTip(
      tr("Show the field as equation (1) left it after this layer (the end shows all)"));
  label_ = new QLabel;
  label_->setObjectName("fill.label");
  label_->setMinimumWidth(label_->fontMetrics().horizontalAdvance(QStringLiteral("all 000")));
  timer_ = new QTimer(this);
  timer_->setInterval(kDefaultIntervalMs);

  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(play_);
  layout->addWidget(slider_, 1);
  layout->addWidget(label_);

  connect(slider_, &QSlider::valueChanged, this, [this](int) {
    updateLabel();
    emit layerChanged(layer());
  });
  connect(play_, &QToolButton::clicked, this, [this](bool on) {
    if (on) {
      play();
    } else {
      pause();
    }
  });
  connect(timer_, &QTimer::timeout, this, &LayerPlayer::step);
  setLayerCount(0);
}

LayerPlayer::~LayerPlayer() = default;

void LayerPlayer::setLayerCount(int count) {
  const std::int32_t before = layer();
  count_ = std::max(0, count);
  {
    const QSignalBlocker block(slider_);
    slider_->setRange(0, std::max(0, count_ - 1));
    slider_->setValue(before == kAllLayers ? slider_->maximum()
                                           : std::min(before, slider_->maximum()));
  }
  setEnabled(count_ > 0);
  if (count_ == 0) setPlaying(false);
  updateLabel();
  if (layer() != before) emit layerChanged(layer());
}

void LayerPlayer::setLayer(std::int32_t k) {
  slider_->setValue(k == kAllLayers ? slider_->maximum() : std::clamp(k, 0, slider_->maximum()));
}

std::int32_t LayerPlayer::layer() const {
  if (count_ == 0 || slider_->value() >= slider_->maximum()) return kAllLayers;
  return slider_->value();
}

void LayerPlayer::play() {
  if (count_ == 0) {
    setPlaying(false);
    return;
  }
  if (layer() == kAllLayers) slider_->setValue(0);
  setPlaying(true);
}

void LayerPlayer::pause() { setPlaying(false); }

bool LayerPlayer::playing() const { return timer_->isActive(); }

void LayerPlayer::step() {
  if (slider_->value() < slider_->maximum()) slider_->setValue(slider_->value() + 1);
  if (slider_->value() >= slider_->maximum()) setPlaying(false);
}

void LayerPlayer::setInterval(int milliseconds) { timer_->setInterval(std::max(1, milliseconds)); }

void LayerPlayer::setPlaying(bool on) {
  const bool was = timer_->isActive();
  if (on) {
    timer_->start();
  } else {
    timer_->stop();
  }
  {
    const QSignalBlocker block(play_);
    play_->setChecked(on);
  }
  play_->setIcon(style()->standardIcon(on ? QStyle::SP_MediaPause : QStyle::SP_MediaPlay));
  if (was != on) emit playingChanged(on);
}

void LayerPlayer::updateLabel() {
  if (count_ == 0) {
    label_->setText(QStringLiteral("–"));
  } else if (layer() == kAllLayers) {
    label_->setText(tr("all %1").arg(count_));
  } else {
    label_->setText(tr("%1 / %2").arg(layer()).arg(count_ - 1));
  }
}

}  // namespace hf::widgets
