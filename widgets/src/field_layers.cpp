// SPDX-License-Identifier: GPL-3.0-or-later
#include "hf/widgets/field_layers.h"

#include <vtkActor.h>
#include <vtkArrowSource.h>
#include <vtkCallbackCommand.h>
#include <vtkCellArray.h>
#include <vtkColorTransferFunction.h>
#include <vtkCommand.h>
#include <vtkFloatArray.h>
#include <vtkGlyph3D.h>
#include <vtkLookupTable.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkSmartPointer.h>
#include <vtkSphereWidget.h>
#include <vtkTextProperty.h>
#include <vtkTubeFilter.h>
#include <vtkUnsignedCharArray.h>
#include <vtkWeakPointer.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <utility>

#include "hf/assert.h"
#include "hf/field/fill_layers.h"
#include "hf/strands/growth.h"
#include "hf/widgets/vtk_convert.h"

namespace hf::widgets {

namespace {

constexpr double kSeedRadiusCells = 3.0;       // default seed sphere radius
constexpr double kTubeRadiusCells = 0.12;      // streamline tubes: just wider than masters
constexpr int kTubeSides = 6;
constexpr double kWeakPointPixels = 6.0;       // weak-node points, screen pixels
constexpr double kWidgetTerminalSpeed = 1e-6;  // widget streamlines run until the field vanishes (s)
constexpr std::array<double, 3> kWeakGrey{0.47, 0.47, 0.50};
constexpr std::array<double, 3> kSliceFrameColour{0.25, 0.27, 0.32};
constexpr std::array<double, 3> kNoCurveColour{0.25, 0.25, 0.25};
constexpr std::array<double, 3> kWidgetColour{0.95, 0.45, 0.10};
// The newest fill layer: red (far from every viridis colour), drawn larger than the glyphs.
constexpr std::array<double, 3> kFrontColour{0.84, 0.15, 0.16};
constexpr double kFrontScale = 1.6;
constexpr double kFrontShortest = 0.8;  // shortest highlighted arrow per glyphScale, |v| units

/// Viridis (matplotlib, van der Walt and Smith 2015) at 0, 0.1, ..., 1: perceptually uniform,
/// readable in greyscale and by colour-blind users, and dark at the low end so the grey of the
/// weak nodes below it stays distinct.
constexpr std::array<std::uint32_t, 11> kViridis{0x440154, 0x482475, 0x414487, 0x355F8D,
                                                 0x2A788E, 0x21918C, 0x22A884, 0x44BF70,
                                                 0x7AD151, 0xBDDF26, 0xFDE725};
constexpr int kTableSize = 256;

std::size_t layerIndex(FieldLayer layer) { return static_cast<std::size_t>(layer); }

vtkIdType toId(std::size_t n) { return static_cast<vtkIdType>(n); }

void fillViridis(vtkLookupTable* table) {
  vtkNew<vtkColorTransferFunction> ramp;
  for (std::size_t i = 0; i < kViridis.size(); ++i) {
    const std::uint32_t rgb = kViridis[i];
    ramp->AddRGBPoint(static_cast<double>(i) / static_cast<double>(kViridis.size() - 1),
                      static_cast<double>((rgb >> 16) & 0xFF) / 255.0,
                      static_cast<double>((rgb >> 8) & 0xFF) / 255.0,
                      static_cast<double>(rgb & 0xFF) / 255.0);
  }
  table->SetNumberOfTableValues(kTableSize);
  for (int i = 0; i < kTableSize; ++i) {
    double rgb[3];
    ramp->GetColor(static_cast<double>(i) / (kTableSize - 1), rgb);
    table->SetTableValue(i, rgb[0], rgb[1], rgb[2], 1.0);
  }
  // |v| < s (hair stops there, §1.2) maps to the weak nodes' grey.
  table->UseBelowRangeColorOn();
  table->SetBelowRangeColor(kWeakGrey[0], kWeakGrey[1], kWeakGrey[2], 1.0);
  table->BuildSpecialColors();
}

/// `count` points filling a ball: Fibonacci-spiral directions at radii r (k / n)^(1/3), so seeds
/// are spread evenly by volume. Deterministic, no random numbers.
std::vector<Eigen::Vector3d> ballSeeds(const Eigen::Vector3d& centre, double radius, int count) {
  std::vector<Eigen::Vector3d> seeds;
  if (count <= 0) return seeds;
  seeds.reserve(static_cast<std::size_t>(count));
  const double golden = std::numbers::pi * (3.0 - std::sqrt(5.0));
  for (int k = 0; k < count; ++k) {
    const double t = (k + 0.5) / count;
    const double y = 1.0 - 2.0 * t;
    const double ring = std::sqrt(std::max(0.0, 1.0 - y * y));
    const double phi = golden * k;
    const Eigen::Vector3d direction(ring * std::cos(phi), y, ring * std::sin(phi));
    seeds.push_back(centre + radius * std::cbrt(t) * direction);
  }
  return seeds;
}

/// `field` with every vector negated: growing through it traces a streamline backwards.
std::shared_ptr<const VectorField> reversedField(const VectorField& field) {
  auto reversed = std::make_shared<VectorField>(field);
  for (Eigen::Vector3f& v : reversed->vectors) v = -v;
  return reversed;
}

vtkSmartPointer<vtkPoints> floatPoints(std::size_t reserve) {
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToFloat();
  points->Allocate(toId(reserve));
  return points;
}

/// An empty float array named `name` with `components` per tuple.
vtkSmartPointer<vtkFloatArray> namedFloats(const char* name, int components) {
  auto array = vtkSmartPointer<vtkFloatArray>::New();
  array->SetName(name);
  array->SetNumberOfComponents(components);
  return array;
}

vtkSmartPointer<vtkActor> actorFor(vtkPolyDataMapper* mapper) {
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->VisibilityOff();
  return actor;
}

/// "ERROR: In <file>, line <n>\n<class> (<address>): <message>\n" -> "<class>: <message>".
std::string conciseMessage(const std::string& text) {
  const auto lineEnd = text.find('\n');
  std::string body = lineEnd == std::string::npos ? text : text.substr(lineEnd + 1);
  const auto open = body.find(" (");
  const auto close = body.find("): ");
  if (open != std::string::npos && close != std::string::npos && open < close) {
    body = body.substr(0, open) + body.substr(close + 1);
  }
  while (!body.empty() && (body.back() == '\n' || body.back() == ' ')) body.pop_back();
  return body;
}

}  // namespace

struct FieldLayers::Impl {
  FieldLayerStyle style;

  // Inputs.
  std::shared_ptr<const VectorField> field;
  double stop = 0.0;
  std::vector<Eigen::Vector3d> roots;
  std::vector<Eigen::Vector3d> curveColors;
  std::shared_ptr<const HeadSamples> samples;  // the collision rule of streamlines
  GrowOptions grow;

  // Settings.
  std::array<bool, kFieldLayerCount> visible{};
  GlyphMode glyphMode = GlyphMode::Subsampled;
  int sliceAxis = 0;
  double sliceFraction = 0.5;
  SeedMode seedMode = SeedMode::Widget;
  Eigen::Vector3d seedCentre = Eigen::Vector3d::Zero();
  double seedRadius = 0.0;
  bool seedCentreChosen = false;  // by setSeedCentre or a drag: kept across fields
  bool seedRadiusChosen = false;  // by scaling the widget
  std::int32_t fillLayer = kAllLayers;
  // The field after `fillLayer` (fieldAfterLayer), or null for the whole field.
  std::shared_ptr<const VectorField> layered;

  // What is out of date; each is rebuilt on first need (a visible layer or a count).
  bool constraintsStale = true;
  bool sampleStale = true;  // glyph and weak-node points
  bool rangeStale = true;   // the colour map's |v| range
  bool seedsStale = true;  // the seeds and their streamlines
  bool seedPlacementStale = true;  // the default seed centre and radius for this field
  bool layeredStale = true;
  bool frontStale = true;  // the newest layer's highlighted arrows

  vtkWeakPointer<vtkRenderer> renderer;
  vtkWeakPointer<vtkRenderWindowInteractor> interactor;
  std::string error;

  // Constraints: arrows at constrained nodes, RGB scalars per node.
  vtkNew<vtkPolyData> constraintInput;
  vtkNew<vtkArrowSource> constraintArrow;
  vtkNew<vtkGlyph3D> constraintGlyphs;
  vtkNew<vtkPolyDataMapper> constraintMapper;
  vtkSmartPointer<vtkActor> constraintActor = actorFor(constraintMapper);

  // Glyphs: arrows coloured by |v|, and the colour bar.
  vtkNew<vtkPolyData> glyphInput;
  vtkNew<vtkArrowSource> glyphArrow;
  vtkNew<vtkGlyph3D> fieldGlyphs;
  vtkNew<vtkPolyDataMapper> glyphMapper;
  vtkSmartPointer<vtkActor> glyphActor = actorFor(glyphMapper);
  vtkNew<vtkLookupTable> table;
  vtkNew<vtkScalarBarActor> colorBar;
  // The slice plane's outline, with the glyphs in Slice mode.
  vtkNew<vtkPolyData> frameInput;
  vtkNew<vtkPolyDataMapper> frameMapper;
  vtkSmartPointer<vtkActor> frameActor = actorFor(frameMapper);

  // The newest fill layer: larger arrows in the highlight colour, with the glyphs.
  vtkNew<vtkPolyData> frontInput;
  vtkNew<vtkGlyph3D> frontGlyphs;
  vtkNew<vtkPolyDataMapper> frontMapper;
  vtkSmartPointer<vtkActor> frontActor = actorFor(frontMapper);

  // Weak nodes: grey points.
  vtkNew<vtkPolyData> weakInput;
  vtkNew<vtkPolyDataMapper> weakMapper;
  vtkSmartPointer<vtkActor> weakActor = actorFor(weakMapper);

  // Streamlines: core's growth from each seed -> polylines -> tubes coloured by |v|.
  std::shared_ptr<const VectorField> reversed;  // -v, for the widget's backward lines
  std::vector<std::vector<Eigen::Vector3d>> lines;
  vtkNew<vtkPolyData> streamInput;
  vtkNew<vtkTubeFilter> tubes;
  vtkNew<vtkPolyDataMapper> streamMapper;
  vtkSmartPointer<vtkActor> streamActor = actorFor(streamMapper);
  vtkNew<vtkSphereWidget> seedWidget;

  vtkNew<vtkCallbackCommand> errorCommand;
  vtkNew<vtkCallbackCommand> widgetCommand;

  Impl();
  ~Impl();
  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;

  double cell() const { return field ? field->grid.cell : 1.0; }
  std::array<vtkActor*, 6> actors() const {
    return {constraintActor.Get(), glyphActor.Get(), frameActor.Get(), weakActor.Get(),
            streamActor.Get(), frontActor.Get()};
  }
  int sliceIndex() const;
  /// Calls `visit(i, j, k, node)` for every sampled node of the glyph mode (a lattice of every
  /// `stride`-th node, or one whole node plane), in grid order.
  template <typename Visit>
  void forEachSampledNode(Visit&& visit) const;
  /// The field glyphs and weak nodes sample: the whole field, or the field after `fillLayer`.
  const VectorField* sampledField();
  void ensureConstraints();
  void ensureSample();
  void ensureFront();
  void ensureRange();
  void ensureStreamInputs();
  void ensureSeedPlacement();
  void placeWidget();
  /// Builds what visible layers need and shows exactly those actors.
  void sync();
  void syncWidget();

  // Construction, one VTK pipeline at a time.
  void setupConstraints();
  void setupGlyphs();
  void setupColorBar();
  void setupFrameAndWeakNodes();
  void setupFront();
  void setupStreamlines();
  void setupSeedWidget();
  void observeErrors();

  static void onError(vtkObject* caller, unsigned long event, void* clientData, void* callData);
  static void onWidgetInteraction(vtkObject* caller, unsigned long event, void* clientData,
                                  void* callData);
};

FieldLayers::Impl::Impl() {
  errorCommand->SetClientData(this);
  errorCommand->SetCallback(&Impl::onError);
  widgetCommand->SetClientData(this);
  widgetCommand->SetCallback(&Impl::onWidgetInteraction);

  setupConstraints();
  setupGlyphs();
  setupColorBar();
  setupFrameAndWeakNodes();
  setupFront();
  setupStreamlines();
  setupSeedWidget();
  observeErrors();
}

void FieldLayers::Impl::setupConstraints() {
  // Constraints: bolder arrows than the field glyphs, coloured by their curve.
  constraintArrow->SetTipResolution(12);
  constraintArrow->SetShaftResolution(10);
  constraintArrow->SetShaftRadius(0.06);
  constraintArrow->SetTipRadius(0.16);
  constraintArrow->SetTipLength(0.32);
  constraintGlyphs->SetInputData(constraintInput);
  constraintGlyphs->SetSourceConnection(constraintArrow->GetOutputPort());
  constraintGlyphs->OrientOn();
  constraintGlyphs->SetVectorModeToUseVector();
  constraintGlyphs->SetScaleModeToScaleByVector();
  constraintGlyphs->SetColorModeToColorByScalar();
  constraintGlyphs->ClampingOff();
  constraintMapper->SetInputConnection(constraintGlyphs->GetOutputPort());
  constraintMapper->ScalarVisibilityOn();
  constraintMapper->SetColorModeToDirectScalars();
  auto* constraintLook = constraintActor->GetProperty();
  constraintLook->SetInterpolationToPhong();
  constraintLook->SetAmbient(0.3);
  constraintLook->SetDiffuse(0.8);
  constraintLook->SetSpecular(0.3);
  constraintLook->SetSpecularPower(30.0);
}

void FieldLayers::Impl::setupGlyphs() {
  // Field glyphs: VTK's default arrow, tail at the node, coloured by |v| through viridis.
  glyphArrow->SetTipResolution(10);
  glyphArrow->SetShaftResolution(8);
  glyphArrow->SetShaftRadius(0.06);
  glyphArrow->SetTipRadius(0.17);
  glyphArrow->SetTipLength(0.38);
  fieldGlyphs->SetInputData(glyphInput);
  fieldGlyphs->SetSourceConnection(glyphArrow->GetOutputPort());
  fieldGlyphs->OrientOn();
  fieldGlyphs->SetVectorModeToUseVector();
  // Scaled by max(|v|, minGlyphLength), oriented by v, coloured by |v| (vtkGlyph3D's input
  // arrays 0, 1 and 3).
  fieldGlyphs->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS,
                                      "glyph length");
  fieldGlyphs->SetInputArrayToProcess(1, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS,
                                      "vectors");
  fieldGlyphs->SetInputArrayToProcess(3, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS,
                                      "magnitude");
  fieldGlyphs->SetScaleModeToScaleByScalar();
  fieldGlyphs->SetColorModeToColorByScalar();
  fieldGlyphs->ClampingOff();
  fillViridis(table);
  glyphMapper->SetInputConnection(fieldGlyphs->GetOutputPort());
  glyphMapper->ScalarVisibilityOn();
  glyphMapper->SetLookupTable(table);
  glyphMapper->UseLookupTableScalarRangeOn();
  auto* glyphLook = glyphActor->GetProperty();
  glyphLook->SetInterpolationToPhong();
  // Mostly diffuse, so the light end of the map still shows a shaded side on a light background.
  glyphLook->SetAmbient(0.12);
  glyphLook->SetDiffuse(0.9);
  glyphLook->SetSpecular(0.25);
  glyphLook->SetSpecularPower(25.0);
}

/// The |v| colour bar of the glyphs, on the right.
void FieldLayers::Impl::setupColorBar() {
  colorBar->SetLookupTable(table);
  colorBar->SetTitle("|v|");
  colorBar->SetNumberOfLabels(5);
  colorBar->SetLabelFormat("%.2f");
  colorBar->DrawBelowRangeSwatchOn();
  colorBar->SetBelowRangeAnnotation("< s: hair stops");
  colorBar->UnconstrainedFontSizeOn();
  colorBar->SetBarRatio(0.28);
  colorBar->SetPosition(0.88, 0.12);
  colorBar->SetWidth(0.10);
  colorBar->SetHeight(0.72);
  colorBar->SetMaximumWidthInPixels(170);
  colorBar->SetTextPad(4);
  for (vtkTextProperty* text : {colorBar->GetTitleTextProperty(), colorBar->GetLabelTextProperty(),
                                colorBar->GetAnnotationTextProperty()}) {
    text->SetColor(0.08, 0.08, 0.10);
    text->ShadowOff();
    text->ItalicOff();
    text->SetFontFamilyToArial();
  }
  colorBar->GetTitleTextProperty()->BoldOn();
  colorBar->GetTitleTextProperty()->SetFontSize(22);
  colorBar->GetLabelTextProperty()->BoldOff();
  colorBar->GetLabelTextProperty()->SetFontSize(16);
  colorBar->GetAnnotationTextProperty()->BoldOff();
  colorBar->GetAnnotationTextProperty()->SetFontSize(15);
  colorBar->VisibilityOff();
}

/// The slice frame and the weak nodes (|v| < s) as grey points.
void FieldLayers::Impl::setupFrameAndWeakNodes() {
  frameMapper->SetInputData(frameInput);
  frameMapper->ScalarVisibilityOff();
  auto* frameLook = frameActor->GetProperty();
  frameLook->SetColor(kSliceFrameColour[0], kSliceFrameColour[1], kSliceFrameColour[2]);
  frameLook->SetLineWidth(2.0f);
  frameLook->LightingOff();

  weakMapper->SetInputData(weakInput);
  weakMapper->ScalarVisibilityOff();
  auto* weakLook = weakActor->GetProperty();
  weakLook->SetColor(kWeakGrey[0], kWeakGrey[1], kWeakGrey[2]);
  weakLook->SetPointSize(static_cast<float>(kWeakPointPixels));
  weakLook->RenderPointsAsSpheresOn();
  weakLook->SetAmbient(0.5);
  weakLook->SetDiffuse(0.6);
}

/// The newest fill layer: the glyphs' arrow, larger and in one highlight colour.
void FieldLayers::Impl::setupFront() {
  frontGlyphs->SetInputData(frontInput);
  frontGlyphs->SetSourceConnection(glyphArrow->GetOutputPort());
  frontGlyphs->OrientOn();
  frontGlyphs->SetVectorModeToUseVector();
  frontGlyphs->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS,
                                      "glyph length");
  frontGlyphs->SetInputArrayToProcess(1, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS,
                                      "vectors");
  frontGlyphs->SetScaleModeToScaleByScalar();
  frontGlyphs->ClampingOff();
  frontMapper->SetInputConnection(frontGlyphs->GetOutputPort());
  frontMapper->ScalarVisibilityOff();
  auto* look = frontActor->GetProperty();
  look->SetColor(kFrontColour[0], kFrontColour[1], kFrontColour[2]);
  look->SetInterpolationToPhong();
  look->SetAmbient(0.25);
  look->SetDiffuse(0.85);
  look->SetSpecular(0.3);
  look->SetSpecularPower(25.0);
}

/// Streamlines: core's growth loop through the field, drawn as tubes coloured by |v|.
void FieldLayers::Impl::setupStreamlines() {
  tubes->SetInputData(streamInput);
  tubes->SetNumberOfSides(kTubeSides);
  tubes->CappingOff();
  streamMapper->SetInputConnection(tubes->GetOutputPort());
  streamMapper->ScalarVisibilityOn();
  streamMapper->SetScalarModeToUsePointFieldData();
  streamMapper->SelectColorArray("magnitude");
  streamMapper->SetLookupTable(table);
  streamMapper->UseLookupTableScalarRangeOn();
  auto* streamLook = streamActor->GetProperty();
  streamLook->SetInterpolationToPhong();
  streamLook->SetAmbient(0.3);
  streamLook->SetDiffuse(0.8);
  streamLook->SetSpecular(0.25);
  streamLook->SetSpecularPower(25.0);
}

/// The movable sphere streamlines start in.
void FieldLayers::Impl::setupSeedWidget() {
  seedWidget->SetRepresentationToWireframe();
  seedWidget->SetThetaResolution(16);
  seedWidget->SetPhiResolution(10);
  seedWidget->TranslationOn();
  seedWidget->ScaleOn();
  seedWidget->SetPlaceFactor(1.0);
  seedWidget->GetSphereProperty()->SetColor(kWidgetColour[0], kWidgetColour[1], kWidgetColour[2]);
  seedWidget->GetSphereProperty()->SetLineWidth(1.5f);
  seedWidget->AddObserver(vtkCommand::InteractionEvent, widgetCommand);
}

void FieldLayers::Impl::observeErrors() {
  for (vtkObject* object : std::initializer_list<vtkObject*>{
           constraintGlyphs, fieldGlyphs, frontGlyphs, tubes, constraintMapper, glyphMapper,
           frontMapper, weakMapper, streamMapper}) {
    object->AddObserver(vtkCommand::ErrorEvent, errorCommand);
    // Tube warnings (a degenerate segment) are routine
    // here; observing them keeps VTK from printing them.
    object->AddObserver(vtkCommand::WarningEvent, errorCommand);
  }
}

FieldLayers::Impl::~Impl() {
  // VTK clears the widget's interactor when the interactor is deleted first.
  if (seedWidget->GetEnabled() != 0 && seedWidget->GetInteractor() != nullptr) {
    seedWidget->EnabledOff();
  }
  seedWidget->RemoveObserver(widgetCommand);
  if (renderer) {
    for (vtkActor* actor : actors()) renderer->RemoveActor(actor);
    renderer->RemoveActor2D(colorBar);
  }
}

void FieldLayers::Impl::onError(vtkObject* /*caller*/, unsigned long event, void* clientData,
                                void* callData) {
  auto* self = static_cast<Impl*>(clientData);
  if (event != vtkCommand::ErrorEvent || !self->error.empty()) return;
  const char* text = static_cast<const char*>(callData);
  self->error = conciseMessage(text != nullptr ? text : "");
  if (self->error.empty()) self->error = "VTK error";
}

void FieldLayers::Impl::onWidgetInteraction(vtkObject* /*caller*/, unsigned long /*event*/,
                                            void* clientData, void* /*callData*/) {
  // The widget renders right after this event, which shows the streamlines of the new seeds.
  auto* self = static_cast<Impl*>(clientData);
  double centre[3];
  self->seedWidget->GetCenter(centre);
  const double radius = self->seedWidget->GetRadius();
  if (std::abs(radius - self->seedRadius) > 1e-12) self->seedRadiusChosen = true;
  self->seedCentre = Eigen::Vector3d(centre[0], centre[1], centre[2]);
  self->seedRadius = radius;
  self->seedCentreChosen = true;
  self->seedsStale = true;
  self->ensureStreamInputs();
}

int FieldLayers::Impl::sliceIndex() const {
  if (!field) return 0;
  const int n = field->grid.dims[static_cast<std::size_t>(sliceAxis)];
  if (n <= 1) return 0;
  return static_cast<int>(std::lround(sliceFraction * (n - 1)));
}

void FieldLayers::Impl::ensureConstraints() {
  if (!constraintsStale) return;
  constraintsStale = false;
  std::size_t count = 0;
  if (field) count = static_cast<std::size_t>(std::count_if(
                 field->constrained.begin(), field->constrained.end(),
                 [](std::uint8_t c) { return c != 0; }));
  auto points = floatPoints(count);
  auto vectors = vtkSmartPointer<vtkFloatArray>::New();
  vectors->SetName("vectors");
  vectors->SetNumberOfComponents(3);
  vectors->Allocate(toId(3 * count));
  auto colours = vtkSmartPointer<vtkUnsignedCharArray>::New();
  colours->SetName("curve colours");
  colours->SetNumberOfComponents(3);
  colours->Allocate(toId(3 * count));
  if (field) {
    const auto nodes = static_cast<std::size_t>(field->grid.nodeCount());
    for (std::size_t i = 0; i < nodes; ++i) {
      if (field->constrained[i] == 0) continue;
      const Eigen::Vector3d p = field->grid.position(static_cast<std::int64_t>(i));
      points->InsertNextPoint(p.data());
      vectors->InsertNextTypedTuple(field->vectors[i].data());
      const std::int32_t curve = field->curve[i];
      const bool known = curve >= 0 && static_cast<std::size_t>(curve) < curveColors.size();
      const Eigen::Vector3d rgb = known ? curveColors[static_cast<std::size_t>(curve)]
                                        : Eigen::Vector3d(kNoCurveColour[0], kNoCurveColour[1],
                                                          kNoCurveColour[2]);
      unsigned char bytes[3];
      for (int c = 0; c < 3; ++c) {
        bytes[c] = static_cast<unsigned char>(std::lround(std::clamp(rgb[c], 0.0, 1.0) * 255.0));
      }
      colours->InsertNextTypedTuple(bytes);
    }
  }
  constraintInput->Initialize();
  constraintInput->SetPoints(points);
  constraintInput->GetPointData()->SetVectors(vectors);
  constraintInput->GetPointData()->SetScalars(colours);
  constraintGlyphs->SetScaleFactor(style.constraintScale * cell());
}

void FieldLayers::Impl::ensureSample() {
  if (!sampleStale) return;
  sampleStale = false;
  auto glyphPoints = floatPoints(0);
  auto vectors = namedFloats("vectors", 3);
  auto magnitudes = namedFloats("magnitude", 1);
  auto lengths = namedFloats("glyph length", 1);
  const double shortest = std::max(0.0, style.minGlyphLength);
  auto weakPoints = floatPoints(0);

  if (const VectorField* sampled = sampledField()) {
    const Grid& grid = sampled->grid;
    forEachSampledNode([&](int i, int j, int k, std::size_t node) {
      if (sampled->hops[node] < 0) return;  // blocked (inside the head) or unreached
      const Eigen::Vector3f& v = sampled->vectors[node];
      const double magnitude = v.cast<double>().norm();
      const Eigen::Vector3d p = grid.position(i, j, k);
      if (magnitude < stop) {
        weakPoints->InsertNextPoint(p.data());
      } else {
        glyphPoints->InsertNextPoint(p.data());
        vectors->InsertNextTypedTuple(v.data());
        magnitudes->InsertNextValue(static_cast<float>(magnitude));
        lengths->InsertNextValue(static_cast<float>(std::max(magnitude, shortest)));
      }
    });
  }
  glyphInput->Initialize();
  glyphInput->SetPoints(glyphPoints);
  glyphInput->GetPointData()->SetVectors(vectors);
  glyphInput->GetPointData()->SetScalars(magnitudes);
  glyphInput->GetPointData()->AddArray(lengths);
  fieldGlyphs->SetScaleFactor(style.glyphScale * cell());

  // The slice's outline: the plane's rectangle across the whole grid.
  auto framePoints = floatPoints(4);
  auto frameLines = vtkSmartPointer<vtkCellArray>::New();
  if (field && glyphMode == GlyphMode::Slice) {
    const Grid& grid = field->grid;
    const Eigen::Index a = sliceAxis;
    const Eigen::Index u = (a + 1) % 3;
    const Eigen::Index w = (a + 2) % 3;
    const Eigen::Vector3d lo = grid.origin;
    const Eigen::Vector3d hi = grid.extent();
    // Corners in order (lo, lo), (hi, lo), (hi, hi), (lo, hi) along (u, w).
    for (int corner = 0; corner < 4; ++corner) {
      Eigen::Vector3d p = lo;
      p[a] = lo[a] + grid.cell * sliceIndex();
      p[u] = (corner == 1 || corner == 2) ? hi[u] : lo[u];
      p[w] = corner >= 2 ? hi[w] : lo[w];
      framePoints->InsertNextPoint(p.data());
    }
    const vtkIdType loop[5] = {0, 1, 2, 3, 0};
    frameLines->InsertNextCell(5, loop);
  }
  frameInput->Initialize();
  frameInput->SetPoints(framePoints);
  frameInput->SetLines(frameLines);

  auto vertices = vtkSmartPointer<vtkCellArray>::New();
  const vtkIdType weakCount = weakPoints->GetNumberOfPoints();
  vertices->AllocateExact(weakCount, weakCount);
  for (vtkIdType id = 0; id < weakCount; ++id) vertices->InsertNextCell(1, &id);
  weakInput->Initialize();
  weakInput->SetPoints(weakPoints);
  weakInput->SetVerts(vertices);
}

template <typename Visit>
void FieldLayers::Impl::forEachSampledNode(Visit&& visit) const {
  if (!field) return;
  const Grid& grid = field->grid;
  std::array<int, 3> first{0, 0, 0};
  std::array<int, 3> end = grid.dims;
  std::array<int, 3> step{1, 1, 1};
  if (glyphMode == GlyphMode::Subsampled) {
    step.fill(std::max(1, style.stride));
  } else {
    const auto a = static_cast<std::size_t>(sliceAxis);
    first[a] = sliceIndex();
    end[a] = std::min(grid.dims[a], first[a] + 1);
  }
  for (int k = first[2]; k < end[2]; k += step[2]) {
    for (int j = first[1]; j < end[1]; j += step[1]) {
      for (int i = first[0]; i < end[0]; i += step[0]) {
        visit(i, j, k, static_cast<std::size_t>(grid.index(i, j, k)));
      }
    }
  }
}

const VectorField* FieldLayers::Impl::sampledField() {
  if (!field) return nullptr;
  if (fillLayer == kAllLayers) return field.get();
  if (layeredStale) {
    layeredStale = false;
    layered = std::make_shared<const VectorField>(fieldAfterLayer(*field, fillLayer));
  }
  return layered.get();
}

void FieldLayers::Impl::ensureFront() {
  if (!frontStale) return;
  frontStale = false;
  auto points = floatPoints(0);
  auto vectors = namedFloats("vectors", 3);
  auto lengths = namedFloats("glyph length", 1);
  const double shortest = std::max(kFrontShortest, style.minGlyphLength);
  if (field && fillLayer != kAllLayers) {
    const Grid& grid = field->grid;
    forEachSampledNode([&](int i, int j, int k, std::size_t node) {
      if (field->hops[node] != fillLayer) return;
      const Eigen::Vector3f& v = field->vectors[node];
      const Eigen::Vector3d p = grid.position(i, j, k);
      points->InsertNextPoint(p.data());
      vectors->InsertNextTypedTuple(v.data());
      lengths->InsertNextValue(static_cast<float>(std::max(v.cast<double>().norm(), shortest)));
    });
  }
  frontInput->Initialize();
  frontInput->SetPoints(points);
  frontInput->GetPointData()->SetVectors(vectors);
  frontInput->GetPointData()->SetScalars(lengths);
  frontGlyphs->SetScaleFactor(kFrontScale * style.glyphScale * cell());
}

void FieldLayers::Impl::ensureRange() {
  if (!rangeStale) return;
  rangeStale = false;
  double largest = 0.0;
  if (field) {
    for (std::size_t i = 0; i < field->vectors.size(); ++i) {
      if (field->hops[i] >= 0) largest = std::max(largest, field->vectors[i].cast<double>().norm());
    }
  }
  // The bar spans [s, max |v|]; everything below s is the below-range grey swatch.
  const double low = std::max(0.0, stop);
  const double high = std::max(largest, low + std::max(1e-6, 1e-3 * low));
  table->SetTableRange(low, high);
  table->BuildSpecialColors();
}

void FieldLayers::Impl::ensureSeedPlacement() {
  if (!seedPlacementStale || !field) return;
  seedPlacementStale = false;
  const Grid& grid = field->grid;
  if (!seedRadiusChosen) seedRadius = kSeedRadiusCells * grid.cell;
  if (seedCentreChosen) return;
  // The constrained node nearest the constrained nodes' centroid: outside the head, where the
  // field is strongest, and near the middle of the curves.
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  std::size_t count = 0;
  const auto nodes = static_cast<std::size_t>(grid.nodeCount());
  for (std::size_t i = 0; i < nodes; ++i) {
    if (field->constrained[i] == 0) continue;
    centroid += grid.position(static_cast<std::int64_t>(i));
    ++count;
  }
  if (count == 0) {
    seedCentre = 0.5 * (grid.origin + grid.extent());
    return;
  }
  centroid /= static_cast<double>(count);
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < nodes; ++i) {
    if (field->constrained[i] == 0) continue;
    const Eigen::Vector3d p = grid.position(static_cast<std::int64_t>(i));
    const double d = (p - centroid).squaredNorm();
    if (d < best) {
      best = d;
      seedCentre = p;
    }
  }
}

void FieldLayers::Impl::ensureStreamInputs() {
  if (!field) return;
  ensureSeedPlacement();
  tubes->SetRadius(kTubeRadiusCells * field->grid.cell);
  if (!seedsStale) return;
  seedsStale = false;
  lines.clear();
  if (samples) {
    if (seedMode == SeedMode::Widget) {
      // Both ways from each seed, by the growth loop with the masters' l, until the field
      // vanishes or the line is streamlineLength long.
      GrowOptions options = grow;
      options.stop = kWidgetTerminalSpeed;
      options.maxNodes = 1 + static_cast<int>(std::floor(style.streamlineLength / grow.step));
      if (!reversed) reversed = reversedField(*field);
      for (const Eigen::Vector3d& seed : ballSeeds(seedCentre, seedRadius, style.streamlineSeeds)) {
        for (const VectorField* through : {field.get(), reversed.get()}) {
          GrownStrand line = growStrand(*through, *samples, seed, options);
          if (line.points.size() >= 2) lines.push_back(std::move(line.points));
        }
      }
    } else {
      // Hair grows forward from its root until |v(p)| < s (§1.2): these are the masters.
      std::vector<std::int32_t> ids(roots.size());
      for (std::size_t i = 0; i < ids.size(); ++i) ids[i] = static_cast<std::int32_t>(i);
      const StrandSet grown = growMasters(*field, *samples, roots, ids, grow);
      for (std::size_t i = 0; i < grown.strandCount(); ++i) {
        if (grown.size(i) >= 2) lines.emplace_back(grown.begin(i), grown.begin(i) + grown.size(i));
      }
    }
  }
  // Polylines with |v(p)| per node for the colour map.
  std::size_t count = 0;
  for (const auto& line : lines) count += line.size();
  auto points = floatPoints(count);
  auto magnitudes = vtkSmartPointer<vtkFloatArray>::New();
  magnitudes->SetName("magnitude");
  magnitudes->Allocate(toId(count));
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  cells->AllocateExact(toId(lines.size()), toId(count));
  for (const auto& line : lines) {
    cells->InsertNextCell(static_cast<int>(line.size()));
    for (const Eigen::Vector3d& p : line) {
      cells->InsertCellPoint(points->InsertNextPoint(p.data()));
      magnitudes->InsertNextValue(static_cast<float>(field->sample(p, grow.sampling).norm()));
    }
  }
  streamInput->Initialize();
  streamInput->SetPoints(points);
  streamInput->SetLines(cells);
  streamInput->GetPointData()->AddArray(magnitudes);
}

void FieldLayers::Impl::placeWidget() {
  // PlaceWidget sizes the widget's handles from these bounds; the sphere is then set exactly.
  double bounds[6] = {seedCentre.x() - seedRadius, seedCentre.x() + seedRadius,
                      seedCentre.y() - seedRadius, seedCentre.y() + seedRadius,
                      seedCentre.z() - seedRadius, seedCentre.z() + seedRadius};
  seedWidget->PlaceWidget(bounds);
  seedWidget->SetCenter(seedCentre.x(), seedCentre.y(), seedCentre.z());
  seedWidget->SetRadius(seedRadius);
}

void FieldLayers::Impl::syncWidget() {
  const bool wanted = field && renderer && interactor &&
                      visible[layerIndex(FieldLayer::Streamlines)] &&
                      seedMode == SeedMode::Widget;
  const bool enabled = seedWidget->GetEnabled() != 0 && seedWidget->GetInteractor() != nullptr;
  if (wanted) {
    ensureSeedPlacement();
    placeWidget();
    if (!enabled) {
      seedWidget->SetInteractor(interactor);
      seedWidget->SetDefaultRenderer(renderer);
      seedWidget->EnabledOn();
    }
  } else if (enabled) {
    seedWidget->EnabledOff();
  }
}

void FieldLayers::Impl::sync() {
  const bool hasField = field != nullptr;
  auto shown = [&](FieldLayer layer) { return hasField && visible[layerIndex(layer)]; };
  if (shown(FieldLayer::Constraints)) ensureConstraints();
  if (shown(FieldLayer::Glyphs) || shown(FieldLayer::WeakNodes)) ensureSample();
  const bool front = shown(FieldLayer::Glyphs) && fillLayer != kAllLayers;
  if (front) ensureFront();
  if (shown(FieldLayer::Glyphs) || shown(FieldLayer::Streamlines) ||
      shown(FieldLayer::ColorBar)) {
    ensureRange();
  }
  if (shown(FieldLayer::Streamlines)) ensureStreamInputs();

  constraintActor->SetVisibility(shown(FieldLayer::Constraints) ? 1 : 0);
  glyphActor->SetVisibility(shown(FieldLayer::Glyphs) ? 1 : 0);
  frontActor->SetVisibility(front ? 1 : 0);
  frameActor->SetVisibility(shown(FieldLayer::Glyphs) && glyphMode == GlyphMode::Slice ? 1 : 0);
  weakActor->SetVisibility(shown(FieldLayer::WeakNodes) ? 1 : 0);
  streamActor->SetVisibility(shown(FieldLayer::Streamlines) && !lines.empty() ? 1 : 0);
  colorBar->SetVisibility(shown(FieldLayer::ColorBar) ? 1 : 0);
  syncWidget();
}

// === FieldLayers

FieldLayers::FieldLayers(const FieldLayerStyle& style) : impl_(std::make_unique<Impl>()) {
  impl_->style = style;
  impl_->style.stride = std::max(1, style.stride);
}

FieldLayers::~FieldLayers() = default;

void FieldLayers::attach(vtkRenderer* renderer, vtkRenderWindowInteractor* interactor) {
  HF_ASSERT(renderer != nullptr, "FieldLayers::attach needs a renderer");
  auto& impl = *impl_;
  if (impl.seedWidget->GetEnabled() != 0 && impl.seedWidget->GetInteractor() != nullptr) {
    impl.seedWidget->EnabledOff();
  }
  if (impl.renderer && impl.renderer != renderer) {
    for (vtkActor* actor : impl.actors()) impl.renderer->RemoveActor(actor);
    impl.renderer->RemoveActor2D(impl.colorBar);
  }
  if (impl.renderer != renderer) {
    for (vtkActor* actor : impl.actors()) renderer->AddActor(actor);
    renderer->AddActor2D(impl.colorBar);
  }
  impl.renderer = renderer;
  impl.interactor = interactor;
  impl.sync();
}

void FieldLayers::setField(std::shared_ptr<const VectorField> field, double stop,
                           std::vector<Eigen::Vector3d> roots,
                           std::vector<Eigen::Vector3d> curveColors) {
  if (field) {
    const auto nodes = static_cast<std::size_t>(field->grid.nodeCount());
    HF_ASSERT(field->vectors.size() == nodes && field->constrained.size() == nodes &&
                  field->hops.size() == nodes && field->curve.size() == nodes,
              "field arrays must have one entry per grid node");
  }
  auto& impl = *impl_;
  impl.field = std::move(field);
  impl.stop = stop;
  impl.roots = std::move(roots);
  impl.curveColors = std::move(curveColors);
  impl.error.clear();
  impl.constraintsStale = true;
  impl.sampleStale = true;
  impl.rangeStale = true;
  impl.seedsStale = true;
  impl.seedPlacementStale = true;
  impl.layeredStale = true;
  impl.frontStale = true;
  impl.layered = nullptr;
  impl.reversed = nullptr;
  impl.lines.clear();
  impl.sync();
}

void FieldLayers::setGrowth(std::shared_ptr<const HeadSamples> samples, const GrowOptions& grow) {
  HF_ASSERT(grow.step > 0.0 && grow.maxNodes >= 1, "streamlines need a positive step and a node limit");
  auto& impl = *impl_;
  impl.samples = std::move(samples);
  impl.grow = grow;
  impl.seedsStale = true;
  impl.sync();
}

void FieldLayers::setLayerVisible(FieldLayer layer, bool visible) {
  impl_->visible[layerIndex(layer)] = visible;
  impl_->sync();
}

bool FieldLayers::layerVisible(FieldLayer layer) const {
  return impl_->visible[layerIndex(layer)];
}

void FieldLayers::setGlyphMode(GlyphMode mode) {
  if (impl_->glyphMode == mode) return;
  impl_->glyphMode = mode;
  impl_->sampleStale = true;
  impl_->frontStale = true;
  impl_->sync();
}

GlyphMode FieldLayers::glyphMode() const { return impl_->glyphMode; }

void FieldLayers::setSlice(int axis, double fraction) {
  HF_ASSERT(axis >= 0 && axis <= 2, "slice axis must be 0, 1 or 2");
  const double clamped = std::clamp(fraction, 0.0, 1.0);
  auto& impl = *impl_;
  if (impl.sliceAxis == axis && impl.sliceFraction == clamped) return;
  const int before = impl.sliceIndex();
  const int beforeAxis = impl.sliceAxis;
  impl.sliceAxis = axis;
  impl.sliceFraction = clamped;
  // Dragging a slider moves the fraction far more often than it changes the node plane.
  if (impl.glyphMode == GlyphMode::Slice && (beforeAxis != axis || before != impl.sliceIndex())) {
    impl.sampleStale = true;
    impl.frontStale = true;
    impl.sync();
  }
}

int FieldLayers::sliceAxis() const { return impl_->sliceAxis; }

int FieldLayers::sliceIndex() const { return impl_->sliceIndex(); }

void FieldLayers::setStride(int stride) {
  const int clamped = std::max(1, stride);
  if (impl_->style.stride == clamped) return;
  impl_->style.stride = clamped;
  if (impl_->glyphMode == GlyphMode::Subsampled) {
    impl_->sampleStale = true;
    impl_->frontStale = true;
    impl_->sync();
  }
}

int FieldLayers::stride() const { return impl_->style.stride; }

void FieldLayers::setFillLayer(std::int32_t k) {
  auto& impl = *impl_;
  if (impl.fillLayer == k) return;
  impl.fillLayer = k;
  impl.layeredStale = true;
  impl.layered = nullptr;
  impl.sampleStale = true;
  impl.frontStale = true;
  impl.sync();
}

std::int32_t FieldLayers::fillLayer() const { return impl_->fillLayer; }

int FieldLayers::frontCount() const {
  impl_->ensureFront();
  return static_cast<int>(impl_->frontInput->GetNumberOfPoints());
}

void FieldLayers::setSeedMode(SeedMode mode) {
  if (impl_->seedMode == mode) return;
  impl_->seedMode = mode;
  impl_->seedsStale = true;
  impl_->sync();
}

SeedMode FieldLayers::seedMode() const { return impl_->seedMode; }

void FieldLayers::setSeedCentre(const Eigen::Vector3d& centre) {
  auto& impl = *impl_;
  impl.ensureSeedPlacement();
  impl.seedCentre = centre;
  impl.seedCentreChosen = true;
  if (impl.seedRadius <= 0.0) impl.seedRadius = kSeedRadiusCells * impl.cell();
  if (impl.seedMode == SeedMode::Widget) impl.seedsStale = true;
  impl.sync();
}

Eigen::Vector3d FieldLayers::seedCentre() const {
  impl_->ensureSeedPlacement();
  return impl_->seedCentre;
}

double FieldLayers::seedRadius() const {
  impl_->ensureSeedPlacement();
  return impl_->seedRadius;
}

int FieldLayers::glyphCount() const {
  impl_->ensureSample();
  return static_cast<int>(impl_->glyphInput->GetNumberOfPoints());
}

int FieldLayers::constraintArrowCount() const {
  impl_->ensureConstraints();
  return static_cast<int>(impl_->constraintInput->GetNumberOfPoints());
}

std::vector<Eigen::Vector3d> FieldLayers::constraintArrowColors() const {
  impl_->ensureConstraints();
  std::vector<Eigen::Vector3d> colors;
  auto* bytes = vtkUnsignedCharArray::SafeDownCast(
      impl_->constraintInput->GetPointData()->GetArray("curve colours"));
  if (bytes == nullptr) return colors;
  colors.reserve(static_cast<std::size_t>(bytes->GetNumberOfTuples()));
  for (vtkIdType i = 0; i < bytes->GetNumberOfTuples(); ++i) {
    unsigned char rgb[3];
    bytes->GetTypedTuple(i, rgb);
    colors.emplace_back(rgb[0] / 255.0, rgb[1] / 255.0, rgb[2] / 255.0);
  }
  return colors;
}

int FieldLayers::weakNodeCount() const {
  impl_->ensureSample();
  return static_cast<int>(impl_->weakInput->GetNumberOfPoints());
}

int FieldLayers::streamlineCount() const { return static_cast<int>(streamlines().size()); }

std::vector<std::vector<Eigen::Vector3d>> FieldLayers::streamlines() const {
  auto& impl = *impl_;
  if (!impl.field) return {};
  impl.ensureStreamInputs();
  return impl.lines;
}

const std::string& FieldLayers::lastError() const noexcept { return impl_->error; }

}  // namespace hf::widgets
