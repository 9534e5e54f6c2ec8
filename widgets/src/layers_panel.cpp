// SPDX-License-Identifier: GPL-3.0-or-later
#include "hf/widgets/layers_panel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QSignalBlocker>
#include <QSlider>
#include <QSpinBox>
#include <QVBoxLayout>

#include "hf/widgets/layer_player.h"

namespace hf::widgets {
namespace {

constexpr int kSliderSteps = 100;

struct LayerInfo {
  const char* name;
  const char* label;
  const char* tip;
};

constexpr std::array<LayerInfo, kLayerCount> kLayers{{
    {"layer.head", "Head", "The head mesh"},
    {"layer.scalp", "Scalp", "The scalp faces, where roots are planted"},
    {"layer.masters", "Master strands", "One master strand per wisp, grown along the field (§1.2)"},
    {"layer.members", "Member strands", "Strands built around each master (§1.3)"},
    {"layer.curves", "Hairstyle curves", "Straight, ponytail and curl curves (§2.1)"},
    {"layer.regions", "Scalp regions",
     "The scalp coloured by wisp region, one region per wisp (§1.3)"},
    {"layer.reference", "Reference strands",
     "Strands read with File > Open Reference Strands, drawn thin and grey"},
}};

constexpr std::array<LayerInfo, kFieldLayerCount> kFieldLayers{{
    {"field.constraints", "Constraints", "Grid nodes set by a curve, coloured by that curve"},
    {"field.glyphs", "Field glyphs", "Arrows of the field, scaled and coloured by |v|"},
    {"field.weak", "Weak nodes", "Nodes where |v| < s: hair stops growing there"},
    {"field.streamlines", "Streamlines", "Lines traced through the field"},
    {"field.colorbar", "Colour bar", "The |v| colour scale of the glyphs"},
}};

QWidget* indented(QLayout* layout) {
  auto* row = new QWidget;
  layout->setContentsMargins(22, 0, 0, 0);
  row->setLayout(layout);
  return row;
}

}  // namespace

LayersPanel::LayersPanel(QWidget* parent) : QWidget(parent) {
  QGroupBox* scene = createSceneGroup();
  QGroupBox* field = createFieldGroup();
  updateGlyphRows();

  auto* layout = new QVBoxLayout(this);
  layout->addWidget(scene);
  layout->addWidget(field);
  layout->addStretch(1);
}

QGroupBox* LayersPanel::createSceneGroup() {
  auto* scene = new QGroupBox(tr("Scene"));
  auto* sceneGrid = new QGridLayout(scene);
  sceneGrid->setColumnStretch(1, 1);
  for (int i = 0; i < kLayerCount; ++i) {
    auto* box = new QCheckBox(tr(kLayers[static_cast<std::size_t>(i)].label));
    box->setObjectName(kLayers[static_cast<std::size_t>(i)].name);
    box->setToolTip(tr(kLayers[static_cast<std::size_t>(i)].tip));
    box->setChecked(static_cast<Layer>(i) != Layer::Regions);
    const auto layer = static_cast<Layer>(i);
    // The strand colouring row goes under the strand layers, above the (last) reference layer.
    const int row = layer == Layer::Reference ? kLayerCount : i;
    sceneGrid->addWidget(box, row, 0);
    layerBoxes_[static_cast<std::size_t>(i)] = box;
    connect(box, &QCheckBox::toggled, this,
            [this, layer](bool on) { emit layerToggled(layer, on); });
    if (layer == Layer::Head) {
      auto* opacity = new QSlider(Qt::Horizontal);
      opacity->setObjectName("head.opacity");
      opacity->setRange(0, 100);
      opacity->setValue(100);
      opacity->setToolTip(tr("Head opacity: lower it to see curves and hair behind the head"));
      sceneGrid->addWidget(opacity, row, 1);
      connect(opacity, &QSlider::valueChanged, this,
              [this](int value) { emit headOpacityChanged(static_cast<double>(value) / 100.0); });
    }
  }
  static_assert(static_cast<int>(Layer::Reference) == kLayerCount - 1);
  addColoringRow(sceneGrid, kLayerCount - 1);
  return scene;
}

void LayersPanel::addColoringRow(QGridLayout* grid, int row) {
  coloring_ = new QComboBox;
  coloring_->setObjectName("strands.coloring");
  coloring_->addItem(tr("By wisp"), static_cast<int>(StrandColoring::Wisp));
  coloring_->addItem(tr("By stop reason"), static_cast<int>(StrandColoring::StopReason));
  coloring_->addItem(tr("By wisp, false colour"), static_cast<int>(StrandColoring::WispFalseColor));
  coloring_->addItem(tr("By parameter s"), static_cast<int>(StrandColoring::Parameter));
  coloring_->setToolTip(
      tr("How strands are coloured: natural per-wisp tint, by why growth stopped, one false colour "
         "per wisp (matching the scalp regions), or by s = k/(n-1) from root to tip"));
  auto* colorRow = new QHBoxLayout;
  colorRow->addWidget(new QLabel(tr("Colour")));
  colorRow->addWidget(coloring_, 1);
  grid->addWidget(indented(colorRow), row, 0, 1, 2);
  connect(coloring_, qOverload<int>(&QComboBox::currentIndexChanged), this,
          [this](int) { emit strandColoringChanged(strandColoring()); });
}

QGroupBox* LayersPanel::createFieldGroup() {
  auto* field = new QGroupBox(tr("Vector field"));
  auto* fieldGrid = new QGridLayout(field);
  fieldGrid->setColumnStretch(1, 1);
  int row = 0;
  for (int i = 0; i < kFieldLayerCount; ++i) {
    auto* box = new QCheckBox(tr(kFieldLayers[static_cast<std::size_t>(i)].label));
    box->setObjectName(kFieldLayers[static_cast<std::size_t>(i)].name);
    box->setToolTip(tr(kFieldLayers[static_cast<std::size_t>(i)].tip));
    fieldBoxes_[static_cast<std::size_t>(i)] = box;
    const auto layer = static_cast<FieldLayer>(i);
    connect(box, &QCheckBox::toggled, this,
            [this, layer](bool on) { emit fieldLayerToggled(layer, on); });
    fieldGrid->addWidget(box, row, 0);

    if (layer == FieldLayer::Glyphs) {
      row = addGlyphRows(fieldGrid, row);
    } else if (layer == FieldLayer::Streamlines) {
      seedMode_ = new QComboBox;
      seedMode_->setObjectName("streamlines.seeds");
      seedMode_->addItem(tr("Seed widget"), static_cast<int>(SeedMode::Widget));
      seedMode_->addItem(tr("Wisp roots"), static_cast<int>(SeedMode::WispRoots));
      seedMode_->setToolTip(tr("Start streamlines in a movable sphere or at every master root"));
      fieldGrid->addWidget(seedMode_, row++, 1);
      connect(seedMode_, qOverload<int>(&QComboBox::currentIndexChanged), this,
              [this](int) { emit seedModeChanged(seedMode()); });
    } else {
      ++row;
    }
  }
  // The fill of equation (1), layer by layer: what the glyphs and the slice show.
  player_ = new LayerPlayer;
  auto* fillLayout = new QHBoxLayout;
  auto* fillLabel = new QLabel(tr("Layer"));
  fillLabel->setToolTip(tr("The layers of equation (1): constrained nodes are layer 0, each "
                           "next layer the unset neighbours of the one before"));
  fillLayout->addWidget(fillLabel);
  fillLayout->addWidget(player_, 1);
  fieldGrid->addWidget(indented(fillLayout), row++, 0, 1, 2);
  connect(player_, &LayerPlayer::layerChanged, this,
          [this](int layer) { emit fillLayerChanged(layer); });
  return field;
}

int LayersPanel::addGlyphRows(QGridLayout* grid, int row) {
  glyphMode_ = new QComboBox;
  glyphMode_->setObjectName("glyphs.mode");
  glyphMode_->addItem(tr("Sub-sampled"), static_cast<int>(GlyphMode::Subsampled));
  glyphMode_->addItem(tr("Slice"), static_cast<int>(GlyphMode::Slice));
  grid->addWidget(glyphMode_, row++, 1);

  stride_ = new QSpinBox;
  stride_->setObjectName("glyphs.stride");
  stride_->setRange(1, 32);
  stride_->setValue(FieldLayerStyle{}.stride);
  stride_->setToolTip(tr("Draw every n-th grid node along each axis"));
  auto* strideLayout = new QHBoxLayout;
  strideLayout->addWidget(new QLabel(tr("Stride")));
  strideLayout->addWidget(stride_);
  strideLayout->addWidget(new QLabel(tr("nodes")), 1);
  strideRow_ = indented(strideLayout);
  grid->addWidget(strideRow_, row++, 0, 1, 2);

  sliceAxis_ = new QComboBox;
  sliceAxis_->setObjectName("slice.axis");
  sliceAxis_->addItems({"X", "Y", "Z"});
  sliceAxis_->setCurrentIndex(0);
  slicePosition_ = new QSlider(Qt::Horizontal);
  slicePosition_->setObjectName("slice.position");
  slicePosition_->setRange(0, kSliderSteps);
  slicePosition_->setValue(kSliderSteps / 2);
  slicePosition_->setToolTip(tr("Position of the slice plane across the grid"));
  auto* sliceLayout = new QHBoxLayout;
  sliceLayout->addWidget(new QLabel(tr("Axis")));
  sliceLayout->addWidget(sliceAxis_);
  sliceLayout->addWidget(slicePosition_, 1);
  sliceRow_ = indented(sliceLayout);
  grid->addWidget(sliceRow_, row++, 0, 1, 2);

  connect(glyphMode_, qOverload<int>(&QComboBox::currentIndexChanged), this, [this](int) {
    updateGlyphRows();
    emit glyphModeChanged(glyphMode());
  });
  connect(stride_, qOverload<int>(&QSpinBox::valueChanged), this,
          [this](int value) { emit strideChanged(value); });
  connect(sliceAxis_, qOverload<int>(&QComboBox::currentIndexChanged), this,
          [this](int) { emit sliceChanged(sliceAxis(), slicePosition()); });
  connect(slicePosition_, &QSlider::valueChanged, this,
          [this](int) { emit sliceChanged(sliceAxis(), slicePosition()); });
  return row;
}

LayersPanel::~LayersPanel() = default;

void LayersPanel::setLayerChecked(Layer layer, bool visible) {
  QCheckBox* box = layerBoxes_[static_cast<std::size_t>(layer)];
  const QSignalBlocker block(box);
  box->setChecked(visible);
}

void LayersPanel::setFieldLayerChecked(FieldLayer layer, bool visible) {
  QCheckBox* box = fieldBoxes_[static_cast<std::size_t>(layer)];
  const QSignalBlocker block(box);
  box->setChecked(visible);
}

bool LayersPanel::layerChecked(Layer layer) const {
  return layerBoxes_[static_cast<std::size_t>(layer)]->isChecked();
}

bool LayersPanel::fieldLayerChecked(FieldLayer layer) const {
  return fieldBoxes_[static_cast<std::size_t>(layer)]->isChecked();
}

StrandColoring LayersPanel::strandColoring() const {
  return static_cast<StrandColoring>(coloring_->currentData().toInt());
}

GlyphMode LayersPanel::glyphMode() const {
  return static_cast<GlyphMode>(glyphMode_->currentData().toInt());
}

int LayersPanel::sliceAxis() const { return sliceAxis_->currentIndex(); }

double LayersPanel::slicePosition() const {
  return static_cast<double>(slicePosition_->value()) / kSliderSteps;
}

int LayersPanel::stride() const { return stride_->value(); }

SeedMode LayersPanel::seedMode() const {
  return static_cast<SeedMode>(seedMode_->currentData().toInt());
}

void LayersPanel::setFillLayerCount(int count) { player_->setLayerCount(count); }

void LayersPanel::updateGlyphRows() {
  const bool slice = glyphMode() == GlyphMode::Slice;
  strideRow_->setVisible(!slice);
  sliceRow_->setVisible(slice);
}

}  // namespace hf::widgets
