// SPDX-License-Identifier: GPL-3.0-or-later
#include "hf/widgets/hair_scene.h"

#include "hf/assert.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellArrayIterator.h>
#include <vtkCellData.h>
#include <vtkCoordinate.h>
#include <vtkFloatArray.h>
#include <vtkIntArray.h>
#include <vtkLegendBoxActor.h>
#include <vtkLightKit.h>
#include <vtkLookupTable.h>
#include <vtkMapper.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkShaderProperty.h>
#include <vtkSmartPointer.h>
#include <vtkSphereSource.h>
#include <vtkTextProperty.h>
#include <vtkTubeFilter.h>
#include <vtkUnsignedCharArray.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <numbers>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "hf/io/statistics.h"
#include "hf/widgets/vtk_convert.h"

namespace hf::widgets {

namespace {

constexpr double kFrameMargin = 1.06;            // framed extent / tight extent
constexpr std::size_t kMaxFramePoints = 60000;   // points kept to frame views quickly
constexpr int kTubeSides = 10;                   // curves' tubes
constexpr int kMasterTubeSides = 6;              // 100s of thin masters: keep them light
constexpr double kRootShadeLength = 0.35;        // fraction of a strand darkened towards its root
constexpr double kHighlightThickening = 1.8;     // highlighted curve radius / normal radius
constexpr double kHighlightLift = 0.45;          // highlighted colour: this far towards white
constexpr double kHighlightGhostOpacity = 0.9;   // highlighted curve seen through the hair
constexpr double kSelectedGhostOpacity = 0.55;  // selected masters seen through the hair
constexpr double kWispFrameRadius = 0.06;       // metres framed around a wisp at least
constexpr int kPreviewRatio = 4;                // a preview draws one member in this many
constexpr double kPreviewWidening = 1.8;        // and draws them this much wider
constexpr int kParameterTableSize = 256;
constexpr double kGoldenAngleTurns = 0.38196601125010515;  // 1 - 1/phi of a turn

std::size_t layerIndex(Layer layer) { return static_cast<std::size_t>(layer); }

/// A deterministic value in [-1, 1] per (wisp, channel): splitmix64 of the pair.
double wispNoise(std::int32_t wisp, std::uint64_t channel) {
  const auto id = static_cast<std::uint64_t>(static_cast<std::uint32_t>(wisp));
  std::uint64_t z = id * 0x9E3779B97F4A7C15ULL + channel * 0xD1B54A32D192ED03ULL;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  z ^= z >> 31;
  return static_cast<double>(z >> 11) / static_cast<double>(1ULL << 53) * 2.0 - 1.0;
}

unsigned char toByte(double channel) {
  return static_cast<unsigned char>(std::lround(std::clamp(channel, 0.0, 1.0) * 255.0));
}

void setColour(vtkProperty* property, const std::array<double, 3>& rgb) {
  property->SetColor(rgb[0], rgb[1], rgb[2]);
}

vtkSmartPointer<vtkActor> actorFor(vtkAlgorithmOutput* port) {
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputConnection(port);
  mapper->ScalarVisibilityOff();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  return actor;
}

vtkSmartPointer<vtkActor> actorFor(vtkPolyData* polyData) {
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputData(polyData);
  mapper->ScalarVisibilityOff();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  return actor;
}

/// One drawn piece of a hairstyle curve (a tube or the tie-point sphere) and what highlighting
/// changes on it.
struct CurvePiece {
  vtkSmartPointer<vtkActor> actor;
  vtkSmartPointer<vtkActor> ghost;  ///< its see-through copy in the overlay
  vtkSmartPointer<vtkTubeFilter> tube;
  vtkSmartPointer<vtkSphereSource> sphere;
  double radius = 0.0;  ///< metres, unhighlighted
  std::array<double, 3> colour{};
};

void setCurveMaterial(vtkProperty* property, const std::array<double, 3>& rgb) {
  setColour(property, rgb);
  property->SetInterpolationToPhong();
  property->SetAmbient(0.25);
  property->SetDiffuse(0.8);
  property->SetSpecular(0.5);
  property->SetSpecularPower(40.0);
}

/// A lit tube around `polyline`, or nullopt when it has fewer than two points.
std::optional<CurvePiece> tubePiece(const std::vector<Eigen::Vector3d>& polyline, double radius,
                                    const std::array<double, 3>& rgb) {
  if (polyline.size() < 2) return std::nullopt;
  CurvePiece piece;
  piece.tube = vtkSmartPointer<vtkTubeFilter>::New();
  piece.tube->SetInputData(toPolyData(polyline));
  piece.tube->SetRadius(radius);
  piece.tube->SetNumberOfSides(kTubeSides);
  piece.tube->CappingOn();
  piece.actor = actorFor(piece.tube->GetOutputPort());
  setCurveMaterial(piece.actor->GetProperty(), rgb);
  piece.radius = radius;
  piece.colour = rgb;
  return piece;
}

/// A lit sphere (the ponytail's tie point).
CurvePiece spherePiece(const Eigen::Vector3d& centre, double radius,
                       const std::array<double, 3>& rgb) {
  CurvePiece piece;
  piece.sphere = vtkSmartPointer<vtkSphereSource>::New();
  piece.sphere->SetCenter(centre.data());
  piece.sphere->SetRadius(radius);
  piece.sphere->SetThetaResolution(24);
  piece.sphere->SetPhiResolution(16);
  piece.actor = actorFor(piece.sphere->GetOutputPort());
  setCurveMaterial(piece.actor->GetProperty(), rgb);
  piece.radius = radius;
  piece.colour = rgb;
  return piece;
}

/// `rgb` moved `amount` of the way towards white.
std::array<double, 3> lifted(const std::array<double, 3>& rgb, double amount) {
  return {rgb[0] + amount * (1.0 - rgb[0]), rgb[1] + amount * (1.0 - rgb[1]),
          rgb[2] + amount * (1.0 - rgb[2])};
}

/// HSV (all in [0, 1]) to RGB.
std::array<double, 3> hsvToRgb(double h, double s, double v) {
  const double h6 = 6.0 * (h - std::floor(h));
  const int sector = static_cast<int>(h6) % 6;
  const double f = h6 - std::floor(h6);
  const double p = v * (1.0 - s), q = v * (1.0 - s * f), t = v * (1.0 - s * (1.0 - f));
  switch (sector) {
    case 0: return {v, t, p};
    case 1: return {q, v, p};
    case 2: return {p, v, t};
    case 3: return {p, q, v};
    case 4: return {t, p, v};
    default: return {v, p, q};
  }
}

/// Adds `name`, an RGB cell array of `categoricalColor(wisp)`, to strands' polydata.
void addWispColours(vtkPolyData* strands, const char* name) {
  auto* wispArray = vtkIntArray::SafeDownCast(strands->GetCellData()->GetArray("wisp"));
  const vtkIdType n = strands->GetNumberOfCells();
  auto colours = vtkSmartPointer<vtkUnsignedCharArray>::New();
  colours->SetName(name);
  colours->SetNumberOfComponents(3);
  colours->SetNumberOfTuples(n);
  for (vtkIdType i = 0; i < n; ++i) {
    const std::int32_t wisp = wispArray != nullptr ? wispArray->GetValue(i) : 0;
    const auto rgb = categoricalColor(static_cast<std::size_t>(std::max(wisp, 0)));
    const unsigned char bytes[3] = {toByte(rgb[0]), toByte(rgb[1]), toByte(rgb[2])};
    colours->SetTypedTuple(i, bytes);
  }
  strands->GetCellData()->AddArray(colours);
}

/// Copies the point data of `source` at `points` (source ids, in order) into `target`'s.
void copyPointData(vtkPolyData* source, const std::vector<vtkIdType>& points, vtkPolyData* target) {
  vtkPointData* in = source->GetPointData();
  vtkPointData* out = target->GetPointData();
  out->Initialize();
  out->CopyAllocate(in, static_cast<vtkIdType>(points.size()));
  for (std::size_t i = 0; i < points.size(); ++i) {
    out->CopyData(in, points[i], static_cast<vtkIdType>(i));
  }
}

/// Every `n`-th line of `lines` (the first, the n+1-th, ...) with its own copy of their points,
/// point data and cell data; `points` receives the source id of each point kept (to copy point
/// arrays added to `lines` later, with `copyPointData`).
vtkSmartPointer<vtkPolyData> everyNthLine(vtkPolyData* lines, int n,
                                          std::vector<vtkIdType>& points) {
  auto subset = vtkSmartPointer<vtkPolyData>::New();
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  auto coordinates = vtkSmartPointer<vtkPoints>::New();
  coordinates->SetDataType(lines->GetPoints()->GetDataType());
  vtkCellData* in = lines->GetCellData();
  vtkCellData* out = subset->GetCellData();
  out->CopyAllocate(in, lines->GetNumberOfLines() / n + 1);
  points.clear();
  std::vector<vtkIdType> ids;
  auto iterator = vtk::TakeSmartPointer(lines->GetLines()->NewIterator());
  vtkIdType kept = 0;
  for (iterator->GoToFirstCell(); !iterator->IsDoneWithTraversal(); iterator->GoToNextCell()) {
    const vtkIdType id = iterator->GetCurrentCellId();
    if (id % n != 0) continue;
    vtkIdType size = 0;
    const vtkIdType* source = nullptr;
    iterator->GetCurrentCell(size, source);
    ids.resize(static_cast<std::size_t>(size));
    for (vtkIdType k = 0; k < size; ++k) {
      ids[static_cast<std::size_t>(k)] = static_cast<vtkIdType>(points.size());
      points.push_back(source[k]);
    }
    cells->InsertNextCell(size, ids.data());
    out->CopyData(in, id, kept++);
  }
  coordinates->SetNumberOfPoints(static_cast<vtkIdType>(points.size()));
  for (std::size_t i = 0; i < points.size(); ++i) {
    coordinates->SetPoint(static_cast<vtkIdType>(i), lines->GetPoint(points[i]));
  }
  subset->SetPoints(coordinates);
  subset->SetLines(cells);
  copyPointData(lines, points, subset);
  return subset;
}

/// The scalp faces of `scalp` coloured (cell array `regions`, RGB) by their region: the nearest
/// of `centres` to the face centroid, drawn in `categoricalColor(region)`.
/// \complexity O(faces x centres); a few million distance tests for the usual sizes.
void addRegionColours(vtkPolyData* scalp, const std::vector<Eigen::Vector3d>& centres) {
  const vtkIdType n = scalp->GetNumberOfCells();
  auto colours = vtkSmartPointer<vtkUnsignedCharArray>::New();
  colours->SetName("regions");
  colours->SetNumberOfComponents(3);
  colours->SetNumberOfTuples(n);
  auto iterator = vtk::TakeSmartPointer(scalp->GetPolys()->NewIterator());
  for (iterator->GoToFirstCell(); !iterator->IsDoneWithTraversal(); iterator->GoToNextCell()) {
    vtkIdType size = 0;
    const vtkIdType* ids = nullptr;
    iterator->GetCurrentCell(size, ids);
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    for (vtkIdType k = 0; k < size; ++k) {
      double p[3];
      scalp->GetPoint(ids[k], p);
      centroid += Eigen::Vector3d(p[0], p[1], p[2]);
    }
    if (size > 0) centroid /= static_cast<double>(size);
    std::size_t nearest = 0;
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t c = 0; c < centres.size(); ++c) {
      const double d = (centres[c] - centroid).squaredNorm();
      if (d < best) {
        best = d;
        nearest = c;
      }
    }
    const auto rgb = categoricalColor(nearest);
    const unsigned char bytes[3] = {toByte(rgb[0]), toByte(rgb[1]), toByte(rgb[2])};
    colours->SetTypedTuple(iterator->GetCurrentCellId(), bytes);
  }
  scalp->GetCellData()->AddArray(colours);
}

vtkSmartPointer<vtkLookupTable> stopReasonTable() {
  auto table = vtkSmartPointer<vtkLookupTable>::New();
  table->SetNumberOfTableValues(kStopReasonCount);
  // Code k maps to entry floor((k + 0.5) * count / count) = k.
  table->SetTableRange(-0.5, kStopReasonCount - 0.5);
  for (int k = 0; k < kStopReasonCount; ++k) {
    const auto rgb = stopReasonColor(static_cast<StopReason>(k));
    table->SetTableValue(k, rgb[0], rgb[1], rgb[2], 1.0);
    table->SetAnnotation(vtkVariant(k), stopReasonName(static_cast<StopReason>(k)));
  }
  return table;
}

vtkSmartPointer<vtkLookupTable> parameterTable() {
  auto table = vtkSmartPointer<vtkLookupTable>::New();
  table->SetNumberOfTableValues(kParameterTableSize);
  table->SetTableRange(0.0, 1.0);
  for (int i = 0; i < kParameterTableSize; ++i) {
    const auto rgb = parameterColor(static_cast<double>(i) / (kParameterTableSize - 1));
    table->SetTableValue(i, rgb[0], rgb[1], rgb[2], 1.0);
  }
  return table;
}

/// Points `mapper` at one colouring: `array` of `cells` or points, direct RGB or mapped through
/// `table`; a null `array` draws the actor's own colour.
void colourBy(vtkMapper* mapper, const char* array, bool cells, vtkLookupTable* table) {
  if (array == nullptr) {
    mapper->ScalarVisibilityOff();
    return;
  }
  mapper->ScalarVisibilityOn();
  if (cells) {
    mapper->SetScalarModeToUseCellFieldData();
  } else {
    mapper->SetScalarModeToUsePointFieldData();
  }
  mapper->SelectColorArray(array);
  if (table != nullptr) {
    mapper->SetColorModeToMapScalars();
    mapper->SetLookupTable(table);
    mapper->UseLookupTableScalarRangeOn();
  } else {
    mapper->SetColorModeToDirectScalars();
  }
}

constexpr double kLegendText[3] = {0.15, 0.15, 0.18};

/// The swatch of a legend entry: a square centred on the origin, as vtkLegendBoxActor expects
/// its symbols, carrying its colour as cell scalars (an entry colour would tint its text too).
vtkSmartPointer<vtkPolyData> swatch(const std::array<double, 3>& rgb) {
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->InsertNextPoint(-1.0, -1.0, 0.0);
  points->InsertNextPoint(1.0, -1.0, 0.0);
  points->InsertNextPoint(1.0, 1.0, 0.0);
  points->InsertNextPoint(-1.0, 1.0, 0.0);
  auto polys = vtkSmartPointer<vtkCellArray>::New();
  const vtkIdType square[4] = {0, 1, 2, 3};
  polys->InsertNextCell(4, square);
  auto data = vtkSmartPointer<vtkPolyData>::New();
  data->SetPoints(points);
  data->SetPolys(polys);
  auto colour = vtkSmartPointer<vtkUnsignedCharArray>::New();
  colour->SetNumberOfComponents(3);
  const unsigned char bytes[3] = {toByte(rgb[0]), toByte(rgb[1]), toByte(rgb[2])};
  colour->InsertNextTypedTuple(bytes);
  data->GetCellData()->SetScalars(colour);
  return data;
}

/// The bottom-left legend of `StrandColoring::StopReason`, empty until `fillStopLegend`.
vtkSmartPointer<vtkLegendBoxActor> stopLegendActor() {
  auto legend = vtkSmartPointer<vtkLegendBoxActor>::New();
  legend->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  legend->GetPositionCoordinate()->SetValue(0.015, 0.02);
  legend->BorderOff();
  legend->ScalarVisibilityOn();  // the swatches' own colours
  legend->UseBackgroundOn();
  legend->SetBackgroundColor(0.12, 0.12, 0.14);
  legend->SetBackgroundOpacity(0.75);
  legend->SetPadding(5);
  auto* text = legend->GetEntryTextProperty();
  text->SetColor(0.95, 0.95, 0.95);
  text->ShadowOff();
  text->BoldOff();
  legend->VisibilityOff();
  legend->PickableOff();
  return legend;
}

/// One entry per stop reason that ends at least one strand: "left grid  100".
void fillStopLegend(vtkLegendBoxActor* legend,
                    const std::array<std::size_t, kStopReasonCount>& counts) {
  int entries = 0;
  for (const std::size_t count : counts) entries += count > 0 ? 1 : 0;
  legend->SetNumberOfEntries(entries);
  int entry = 0;
  for (int k = 0; k < kStopReasonCount; ++k) {
    const auto index = static_cast<std::size_t>(k);
    if (counts[index] == 0) continue;
    std::string name = stopReasonName(static_cast<StopReason>(k));
    std::replace(name.begin(), name.end(), '_', ' ');
    const std::string label = name + "  " + std::to_string(counts[index]);
    double textColour[3] = {-1.0, -1.0, -1.0};  // negative: the entry text property's colour
    legend->SetEntry(entry, swatch(stopReasonColor(static_cast<StopReason>(k))), label.c_str(),
                     textColour);
    ++entry;
  }
  // About one line of text per entry, in normalised viewport units.
  legend->GetPosition2Coordinate()->SetCoordinateSystemToNormalizedViewport();
  legend->GetPosition2Coordinate()->SetValue(0.2, 0.035 * std::max(entries, 1));
}

/// The colour bar of `StrandColoring::Parameter`, on the left (the field's is on the right).
vtkSmartPointer<vtkScalarBarActor> parameterBarActor(vtkLookupTable* table) {
  auto bar = vtkSmartPointer<vtkScalarBarActor>::New();
  bar->SetLookupTable(table);
  bar->SetTitle("s (root 0, tip 1)");
  bar->SetNumberOfLabels(3);
  bar->SetPosition(0.015, 0.12);
  bar->SetWidth(0.08);
  bar->SetHeight(0.6);
  bar->UnconstrainedFontSizeOn();
  for (vtkTextProperty* text : {bar->GetTitleTextProperty(), bar->GetLabelTextProperty()}) {
    text->SetColor(kLegendText[0], kLegendText[1], kLegendText[2]);
    text->ShadowOff();
    text->ItalicOff();
    text->BoldOff();
    text->SetFontSize(12);
  }
  bar->VisibilityOff();
  bar->PickableOff();
  return bar;
}

/// The scalp faces of `head` (cell array `scalp` == 1) over the same points and normals.
vtkSmartPointer<vtkPolyData> scalpSubset(vtkPolyData* head) {
  auto* flags = vtkUnsignedCharArray::SafeDownCast(head->GetCellData()->GetArray("scalp"));
  auto polys = vtkSmartPointer<vtkCellArray>::New();
  if (flags != nullptr) {
    auto iterator = vtk::TakeSmartPointer(head->GetPolys()->NewIterator());
    for (iterator->GoToFirstCell(); !iterator->IsDoneWithTraversal(); iterator->GoToNextCell()) {
      if (flags->GetValue(iterator->GetCurrentCellId()) != 0) {
        polys->InsertNextCell(iterator->GetCurrentCell());
      }
    }
  }
  auto scalp = vtkSmartPointer<vtkPolyData>::New();
  scalp->SetPoints(head->GetPoints());
  scalp->GetPointData()->SetNormals(head->GetPointData()->GetNormals());
  scalp->SetPolys(polys);
  return scalp;
}

/// Adds what makes lines read as hair to member strands' polydata:
///  - `Normals`: the direction away from `centre`, made perpendicular to the strand tangent,
///    so the hair mass is shaded as a volume (lit on the side facing the light, darker beneath)
///    and the specular term draws a sheen band across it;
///  - `colours`: the hair colour with a per-wisp brightness and hue jitter, darkened towards the
///    root as a cheap stand-in for self-shadowing.
/// `strands` is `toPolyData(set)`: its point ids follow `set`.
void addHairShading(vtkPolyData* strands, const StrandSet& set, const Eigen::Vector3d& centre,
                    const HairSceneStyle& style) {
  HF_ASSERT(strands->GetNumberOfPoints() == static_cast<vtkIdType>(set.pointCount()),
            "the polydata must be toPolyData(set)");
  const vtkIdType nPoints = strands->GetNumberOfPoints();
  auto normals = vtkSmartPointer<vtkFloatArray>::New();
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  normals->SetNumberOfTuples(nPoints);
  auto colours = vtkSmartPointer<vtkUnsignedCharArray>::New();
  colours->SetName("colours");
  colours->SetNumberOfComponents(3);
  colours->SetNumberOfTuples(nPoints);
  float* normal = normals->GetPointer(0);
  unsigned char* rgb = colours->GetPointer(0);

  for (std::size_t i = 0; i < set.strandCount(); ++i) {
    const std::int32_t wisp = set.wisp[i];
    const double brightness = 1.0 + style.hairVariation * wispNoise(wisp, 1);
    const double warmth = 0.08 * wispNoise(wisp, 2);  // shifts red against green and blue
    const Eigen::Vector3d tint = brightness * Eigen::Vector3d(style.hair[0] * (1.0 + warmth),
                                                              style.hair[1],
                                                              style.hair[2] * (1.0 - warmth));
    const Eigen::Vector3d* p = set.begin(i);
    const std::size_t n = set.size(i);
    for (std::size_t k = 0; k < n; ++k) {
      Eigen::Vector3d tangent = p[std::min(k + 1, n - 1)] - p[k > 0 ? k - 1 : 0];
      Eigen::Vector3d out = p[k] - centre;
      if (tangent.squaredNorm() > 0.0) {
        tangent.normalize();
        out -= out.dot(tangent) * tangent;
      }
      const double length = out.norm();
      const Eigen::Vector3f unit =
          length > 0.0 ? Eigen::Vector3f((out / length).cast<float>()) : Eigen::Vector3f::UnitY();
      const std::size_t id = set.offsets[i] + k;
      std::copy(unit.data(), unit.data() + 3, normal + 3 * id);

      const double t = std::clamp(StrandSet::parameter(k, n) / kRootShadeLength, 0.0, 1.0);
      const double shade = style.rootShade + (1.0 - style.rootShade) * t * t * (3.0 - 2.0 * t);
      for (int c = 0; c < 3; ++c) rgb[3 * id + static_cast<std::size_t>(c)] = toByte(tint[c] * shade);
    }
  }
  strands->GetPointData()->SetNormals(normals);
  strands->GetPointData()->AddArray(colours);
}

struct ViewAxes {
  Eigen::Vector3d direction;  // from the camera towards the scene
  Eigen::Vector3d up;
};

std::optional<ViewAxes> viewAxes(const std::string& view) {
  if (view == "front") return ViewAxes{-Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitY()};
  if (view == "side") return ViewAxes{-Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY()};
  if (view == "back") return ViewAxes{Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitY()};
  if (view == "top") return ViewAxes{-Eigen::Vector3d::UnitY(), -Eigen::Vector3d::UnitZ()};
  return std::nullopt;
}

Eigen::Vector3d toVector(const double* v) { return Eigen::Vector3d(v[0], v[1], v[2]); }

/// The camera's unit view direction and its view up made perpendicular to it, as VTK itself
/// does when rendering.
std::pair<Eigen::Vector3d, Eigen::Vector3d> viewAxesOf(vtkCamera* camera) {
  Eigen::Vector3d d = toVector(camera->GetFocalPoint()) - toVector(camera->GetPosition());
  if (!(d.norm() > 0.0)) d = -Eigen::Vector3d::UnitZ();
  d.normalize();
  Eigen::Vector3d up = toVector(camera->GetViewUp());
  up -= up.dot(d) * d;
  if (!(up.norm() > 1e-9)) up = d.unitOrthogonal();
  return {d, up.normalized()};
}

}  // namespace

// === Palettes

std::array<double, 3> stopReasonColor(StopReason reason) {
  // Tableau 10 hues: the common, benign reasons (weak field, member length) in cool colours,
  // the ones worth a look (max nodes, left grid, collision, cut) in warm ones.
  switch (reason) {
    case StopReason::WeakField: return {0.306, 0.475, 0.655};     // blue
    case StopReason::MaxNodes: return {0.949, 0.557, 0.169};      // orange
    case StopReason::LeftGrid: return {0.882, 0.341, 0.349};      // red
    case StopReason::Collision: return {0.929, 0.788, 0.282};     // yellow
    case StopReason::MemberLength: return {0.349, 0.631, 0.310};  // green
    case StopReason::Cut: return {0.690, 0.478, 0.631};           // purple
  }
  return {0.5, 0.5, 0.5};
}

std::array<double, 3> curveIdentityColor(std::size_t index) {
  // Tableau 10.
  static constexpr std::array<std::array<int, 3>, 10> kTableau{{{31, 119, 180},
                                                                {255, 127, 14},
                                                                {44, 160, 44},
                                                                {214, 39, 40},
                                                                {148, 103, 189},
                                                                {140, 86, 75},
                                                                {227, 119, 194},
                                                                {127, 127, 127},
                                                                {188, 189, 34},
                                                                {23, 190, 207}}};
  const auto& rgb = kTableau[index % kTableau.size()];
  return {rgb[0] / 255.0, rgb[1] / 255.0, rgb[2] / 255.0};
}

std::array<double, 3> categoricalColor(std::size_t index) {
  constexpr double kSaturation[3] = {0.70, 0.55, 0.85};
  constexpr double kValue[3] = {0.92, 0.72, 0.58};
  const double hue = static_cast<double>(index) * kGoldenAngleTurns;
  return hsvToRgb(hue - std::floor(hue), kSaturation[index % 3], kValue[index % 3]);
}

std::array<double, 3> parameterColor(double t) {
  // Viridis at nine evenly spaced stops, linearly interpolated.
  static constexpr double kStops[9][3] = {
      {0.267, 0.005, 0.329}, {0.283, 0.141, 0.458}, {0.254, 0.265, 0.530},
      {0.207, 0.372, 0.553}, {0.164, 0.471, 0.558}, {0.128, 0.567, 0.551},
      {0.135, 0.659, 0.518}, {0.478, 0.821, 0.318}, {0.993, 0.906, 0.144}};
  const double x = std::clamp(t, 0.0, 1.0) * 8.0;
  const auto i = std::min(static_cast<std::size_t>(x), std::size_t{7});
  const double f = x - static_cast<double>(i);
  return {kStops[i][0] + f * (kStops[i + 1][0] - kStops[i][0]),
          kStops[i][1] + f * (kStops[i + 1][1] - kStops[i][1]),
          kStops[i][2] + f * (kStops[i + 1][2] - kStops[i][2])};
}

// === Scene

struct HairScene::Impl {
  HairSceneStyle style;
  vtkSmartPointer<vtkRenderer> renderer = vtkSmartPointer<vtkRenderer>::New();
  vtkSmartPointer<vtkRenderer> overlay = vtkSmartPointer<vtkRenderer>::New();
  std::array<std::vector<vtkSmartPointer<vtkActor>>, kLayerCount> actors;
  std::vector<vtkSmartPointer<vtkActor>> ghosts;  ///< see-through copies of the curve actors
  vtkSmartPointer<vtkActor> occluder;  ///< depth-only head in the overlay, hides ghosts behind it
  std::array<bool, kLayerCount> visible{true, true, true, true, true, false, true};
  double headOpacity = 1.0;

  /// Applies `headOpacity` to the head-surface layers; a see-through head no longer hides the
  /// curves' overlay copies.
  void applyHeadOpacity() {
    for (const Layer layer : {Layer::Head, Layer::Scalp, Layer::Regions}) {
      for (const auto& actor : actors[static_cast<std::size_t>(layer)]) actor->GetProperty()->SetOpacity(headOpacity);
    }
    if (occluder) occluder->SetVisibility(visible[static_cast<std::size_t>(Layer::Head)] && headOpacity > 0.99 ? 1 : 0);
  }
  std::vector<Eigen::Vector3d> framePoints;
  Box3 bounds;

  vtkSmartPointer<vtkActor> masters;
  vtkSmartPointer<vtkActor> members;
  vtkSmartPointer<vtkPolyData> memberData;    ///< the members' polydata, for selection tints
  /// Every kPreviewRatio-th member, drawn instead of all of them while `preview` is on.
  vtkSmartPointer<vtkActor> membersPreview;
  std::vector<vtkIdType> previewPoints;  ///< the member point of each preview point
  bool preview = false;

  /// Shows all members, or their preview subset, as the Members layer and `preview` say; the
  /// anti-aliasing pass is skipped in a preview.
  void applyPreview() {
    const bool shown = visible[layerIndex(Layer::Members)];
    if (members) members->SetVisibility(shown && !(preview && membersPreview) ? 1 : 0);
    if (membersPreview) membersPreview->SetVisibility(shown && preview ? 1 : 0);
    renderer->SetUseFXAA(!preview);
  }
  std::shared_ptr<const StrandSet> masterSet;  ///< the result's masters, for the selection
  std::shared_ptr<const StrandSet> reference;  ///< reference strands (Layer::Reference)
  std::vector<Eigen::Vector3d> referenceFrame;   ///< a subset of their points, framed with the result
  Box3 referenceBounds;
  std::vector<std::int32_t> selected;          ///< sorted, unique
  vtkSmartPointer<vtkActor> selectedMasters;   ///< thick tubes of the selected masters
  vtkSmartPointer<vtkActor> selectedGhost;     ///< their see-through copy in the overlay
  StrandColoring coloring = StrandColoring::Wisp;
  vtkSmartPointer<vtkLookupTable> stopTable = stopReasonTable();
  vtkSmartPointer<vtkLookupTable> sTable = parameterTable();
  vtkSmartPointer<vtkLegendBoxActor> stopLegend = stopLegendActor();
  vtkSmartPointer<vtkScalarBarActor> sBar = parameterBarActor(sTable);

  std::vector<std::vector<CurvePiece>> curves;  ///< the pieces of each result curve
  std::vector<bool> hiddenCurves;               ///< by curve index; may outgrow `curves`
  int highlighted = -1;

  void add(Layer layer, const vtkSmartPointer<vtkActor>& actor) {
    if (!actor) return;
    actor->SetVisibility(visible[layerIndex(layer)] ? 1 : 0);
    renderer->AddActor(actor);
    actors[layerIndex(layer)].push_back(actor);
  }

  /// Adds a piece of the last curve of `curves`, and a faint copy in the overlay so the curve
  /// stays visible where hair or the head hides it (like an "in front" guide in a modelling
  /// tool).
  void addCurvePiece(std::optional<CurvePiece> piece) {
    if (!piece || curves.empty()) return;
    add(Layer::Curves, piece->actor);
    piece->ghost = vtkSmartPointer<vtkActor>::New();
    piece->ghost->SetMapper(piece->actor->GetMapper());
    piece->ghost->GetProperty()->DeepCopy(piece->actor->GetProperty());
    piece->ghost->GetProperty()->SetOpacity(style.curveGhostOpacity);
    piece->ghost->GetProperty()->SetSpecular(0.0);
    overlay->AddActor(piece->ghost);
    ghosts.push_back(piece->ghost);
    curves.back().push_back(std::move(*piece));
  }

  bool isHidden(std::size_t curve) const {
    return curve < hiddenCurves.size() && hiddenCurves[curve];
  }

  /// Visibility, size and colour of every curve piece from the layer, hidden and highlight
  /// state.
  void applyCurveState() {
    const bool layerShown = visible[layerIndex(Layer::Curves)];
    for (std::size_t c = 0; c < curves.size(); ++c) {
      const bool shown = layerShown && !isHidden(c);
      const bool lit = static_cast<int>(c) == highlighted;
      for (CurvePiece& piece : curves[c]) {
        piece.actor->SetVisibility(shown ? 1 : 0);
        piece.ghost->SetVisibility(shown ? 1 : 0);
        const double radius = lit ? kHighlightThickening * piece.radius : piece.radius;
        if (piece.tube && piece.tube->GetRadius() != radius) piece.tube->SetRadius(radius);
        if (piece.sphere && piece.sphere->GetRadius() != radius) piece.sphere->SetRadius(radius);
        const auto rgb = lit ? lifted(piece.colour, kHighlightLift) : piece.colour;
        setColour(piece.actor->GetProperty(), rgb);
        setColour(piece.ghost->GetProperty(), rgb);
        piece.actor->GetProperty()->SetAmbient(lit ? 0.5 : 0.25);
        piece.ghost->GetProperty()->SetAmbient(lit ? 0.5 : 0.25);
        piece.ghost->GetProperty()->SetOpacity(lit ? kHighlightGhostOpacity
                                                   : style.curveGhostOpacity);
      }
    }
  }

  void applyColoring() {
    auto* stop = stopTable.Get();
    auto* s = sTable.Get();
    const bool strands = masters || members;
    const bool legends = style.strandLegend && strands;
    stopLegend->SetVisibility(legends && coloring == StrandColoring::StopReason ? 1 : 0);
    sBar->SetVisibility(legends && coloring == StrandColoring::Parameter ? 1 : 0);
    for (vtkActor* actor : {members.Get(), membersPreview.Get()}) {
      if (actor == nullptr) continue;
      vtkMapper* mapper = actor->GetMapper();
      switch (coloring) {
        case StrandColoring::Wisp:
          colourBy(mapper, hasSelectionColours() ? "selectionColours" : "colours", false,
                   nullptr);
          break;
        case StrandColoring::StopReason: colourBy(mapper, "stop", true, stop); break;
        case StrandColoring::Parameter: colourBy(mapper, "s", false, s); break;
        case StrandColoring::WispFalseColor: colourBy(mapper, "wispColours", true, nullptr); break;
      }
    }
    if (masters) {
      vtkMapper* mapper = masters->GetMapper();
      switch (coloring) {
        case StrandColoring::Wisp: colourBy(mapper, nullptr, false, nullptr); break;
        case StrandColoring::StopReason: colourBy(mapper, "stop", true, stop); break;
        case StrandColoring::Parameter: colourBy(mapper, "s", false, s); break;
        case StrandColoring::WispFalseColor: colourBy(mapper, "wispColours", true, nullptr); break;
      }
    }
  }

  bool isSelected(std::int32_t wisp) const {
    return std::binary_search(selected.begin(), selected.end(), wisp);
  }

  bool hasSelectionColours() const {
    return !selected.empty() && memberData &&
           memberData->GetPointData()->GetArray("selectionColours") != nullptr;
  }

  /// Rebuilds the selection's actors and the members' `selectionColours` (point RGB: selected
  /// wisps tinted towards the selection colour, the others dimmed), then the colouring.
  void applySelection() {
    if (selectedMasters) renderer->RemoveActor(selectedMasters);
    if (selectedGhost) overlay->RemoveActor(selectedGhost);
    selectedMasters = nullptr;
    selectedGhost = nullptr;
    if (memberData) memberData->GetPointData()->RemoveArray("selectionColours");
    if (!selected.empty() && masterSet) {
      StrandSet chosen;
      std::vector<int> index;
      for (std::size_t i = 0; i < masterSet->strandCount(); ++i) {
        if (!isSelected(masterSet->wisp[i])) continue;
        chosen.add(std::vector<Eigen::Vector3d>(masterSet->begin(i),
                                                masterSet->begin(i) + masterSet->size(i)),
                   masterSet->wisp[i], true, masterSet->stop[i]);
        index.push_back(static_cast<int>(i));
      }
      if (chosen.strandCount() > 0) {
        auto data = toPolyData(chosen);
        // Name the masters' own indices, not the subset's.
        if (auto* ids = vtkIntArray::SafeDownCast(data->GetCellData()->GetArray("strand"))) {
          for (vtkIdType c = 0; c < ids->GetNumberOfTuples(); ++c) {
            ids->SetValue(c, index[static_cast<std::size_t>(c)]);
          }
        }
        auto tube = vtkSmartPointer<vtkTubeFilter>::New();
        tube->SetInputData(data);
        tube->SetRadius(style.selectedTubeRadius);
        tube->SetNumberOfSides(kMasterTubeSides);
        tube->CappingOn();
        selectedMasters = actorFor(tube->GetOutputPort());
        auto* property = selectedMasters->GetProperty();
        setColour(property, style.selection);
        property->SetInterpolationToPhong();
        property->SetAmbient(0.45);
        property->SetDiffuse(0.8);
        property->SetSpecular(0.5);
        property->SetSpecularPower(40.0);
        selectedMasters->PickableOff();
        renderer->AddActor(selectedMasters);
        selectedGhost = vtkSmartPointer<vtkActor>::New();
        selectedGhost->SetMapper(selectedMasters->GetMapper());
        selectedGhost->GetProperty()->DeepCopy(property);
        selectedGhost->GetProperty()->SetOpacity(kSelectedGhostOpacity);
        selectedGhost->GetProperty()->SetSpecular(0.0);
        selectedGhost->PickableOff();
        overlay->AddActor(selectedGhost);
      }
    }
    if (!selected.empty() && memberData) {
      auto* base =
          vtkUnsignedCharArray::SafeDownCast(memberData->GetPointData()->GetArray("colours"));
      auto* wispArray = vtkIntArray::SafeDownCast(memberData->GetCellData()->GetArray("wisp"));
      if (base != nullptr && wispArray != nullptr) {
        auto colours = vtkSmartPointer<vtkUnsignedCharArray>::New();
        colours->SetName("selectionColours");
        colours->SetNumberOfComponents(3);
        colours->SetNumberOfTuples(base->GetNumberOfTuples());
        const double tint = std::clamp(style.selectionTint, 0.0, 1.0);
        auto iterator = vtk::TakeSmartPointer(memberData->GetLines()->NewIterator());
        for (iterator->GoToFirstCell(); !iterator->IsDoneWithTraversal();
             iterator->GoToNextCell()) {
          vtkIdType n = 0;
          const vtkIdType* ids = nullptr;
          iterator->GetCurrentCell(n, ids);
          const bool chosen = isSelected(wispArray->GetValue(iterator->GetCurrentCellId()));
          for (vtkIdType k = 0; k < n; ++k) {
            unsigned char rgb[3];
            base->GetTypedTuple(ids[k], rgb);
            for (std::size_t c = 0; c < 3; ++c) {
              const double v = rgb[c] / 255.0;
              rgb[c] = toByte(chosen ? v + tint * (style.selection[c] - v)
                                     : v * style.unselectedDim);
            }
            colours->SetTypedTuple(ids[k], rgb);
          }
        }
        memberData->GetPointData()->AddArray(colours);
      }
    }
    if (membersPreview && memberData) {
      auto* subset = vtkPolyData::SafeDownCast(membersPreview->GetMapper()->GetInput());
      if (subset != nullptr) copyPointData(memberData, previewPoints, subset);
    }
    applySelectionVisibility();
    applyColoring();
  }

  void applySelectionVisibility() {
    const int shown = visible[layerIndex(Layer::Masters)] ? 1 : 0;
    if (selectedMasters) selectedMasters->SetVisibility(shown);
    if (selectedGhost) selectedGhost->SetVisibility(shown);
  }

  void addFramePoints(const std::vector<Eigen::Vector3d>& points, std::size_t stride) {
    for (std::size_t i = 0; i < points.size(); i += stride) framePoints.push_back(points[i]);
    for (const auto& p : points) bounds.extend(p);
  }

  /// Points the camera along `d` with view up `up` and frames every frame point, the
  /// reference strands' with the result's.
  void frame(const Eigen::Vector3d& d, const Eigen::Vector3d& up) {
    if (referenceFrame.empty()) return frame(d, up, framePoints, bounds);
    std::vector<Eigen::Vector3d> points = framePoints;
    points.insert(points.end(), referenceFrame.begin(), referenceFrame.end());
    Box3 box = bounds;
    box.extend(referenceBounds.min);
    box.extend(referenceBounds.max);
    frame(d, up, points, box);
  }

  /// Points the camera along `d` with view up `up` and frames `points` (within `box`).
  void frame(const Eigen::Vector3d& d, const Eigen::Vector3d& up,
             const std::vector<Eigen::Vector3d>& points, const Box3& box) {
    vtkCamera* camera = renderer->GetActiveCamera();
    camera->ParallelProjectionOff();
    const Eigen::Vector3d right = d.cross(up);

    Eigen::Vector3d target = Eigen::Vector3d::Zero();
    double distance = 1.0;
    if (!points.empty()) {
      // Centre the view on the middle of the projected extent, then back off until every frame
      // point p satisfies |x| <= (D - z) tan(θ/2) aspect and |y| <= (D - z) tan(θ/2), where
      // (x, y, z) are p's right, up and towards-camera offsets from the target.
      const Eigen::Vector3d c = box.center();
      double xMin = 1e300, xMax = -1e300, yMin = 1e300, yMax = -1e300;
      for (const auto& p : points) {
        const Eigen::Vector3d rel = p - c;
        xMin = std::min(xMin, rel.dot(right));
        xMax = std::max(xMax, rel.dot(right));
        yMin = std::min(yMin, rel.dot(up));
        yMax = std::max(yMax, rel.dot(up));
      }
      target = c + 0.5 * (xMin + xMax) * right + 0.5 * (yMin + yMax) * up;

      double aspect = 4.0 / 3.0;
      const int* size = renderer->GetSize();
      if (size != nullptr && size[0] > 0 && size[1] > 0) {
        aspect = static_cast<double>(size[0]) / static_cast<double>(size[1]);
      }
      const double tanHalf =
          std::tan(0.5 * camera->GetViewAngle() * std::numbers::pi / 180.0) / kFrameMargin;
      distance = 0.0;
      for (const auto& p : points) {
        const Eigen::Vector3d rel = p - target;
        const double z = -rel.dot(d);
        distance = std::max(distance, z + std::abs(rel.dot(up)) / tanHalf);
        distance = std::max(distance, z + std::abs(rel.dot(right)) / (tanHalf * aspect));
      }
      distance = std::max(distance, 1e-3);
    }
    const Eigen::Vector3d position = target - distance * d;
    camera->SetFocalPoint(target.data());
    camera->SetPosition(position.data());
    camera->SetViewUp(up.data());
    renderer->ResetCameraClippingRange();
  }

  // --- A new result, piece by piece (setResult)

  /// Removes every actor of the last result (the reference strands are not the result's).
  void clear() {
    for (std::size_t l = 0; l < actors.size(); ++l) {
      if (l == layerIndex(Layer::Reference)) continue;
      for (const auto& actor : actors[l]) renderer->RemoveActor(actor);
      actors[l].clear();
    }
    for (const auto& ghost : ghosts) overlay->RemoveActor(ghost);
    ghosts.clear();
    curves.clear();
    masters = nullptr;
    members = nullptr;
    if (membersPreview) renderer->RemoveActor(membersPreview);
    membersPreview = nullptr;
    memberData = nullptr;
    masterSet = nullptr;
    if (occluder) overlay->RemoveActor(occluder);
    occluder = nullptr;
    framePoints.clear();
    bounds = Box3{};
  }

  /// The head, its scalp tint, the regions (when there are any) and the overlay's occluder;
  /// returns the centre the hair is shaded from.
  Eigen::Vector3d addHead(const HeadModel& head, const WispRegions* regions, std::size_t stride) {
    auto headData = toPolyData(head.mesh(), head.scalpFaces());
    auto headActor = actorFor(headData);
    auto* skin = headActor->GetProperty();
    setColour(skin, style.skin);
    skin->SetInterpolationToPhong();
    skin->SetAmbient(0.18);
    skin->SetDiffuse(0.85);
    skin->SetSpecular(0.12);
    skin->SetSpecularPower(20.0);
    add(Layer::Head, headActor);

    auto scalpData = scalpSubset(headData);
    auto scalpActor = actorFor(scalpData);
    // Drawn over the coincident head faces (VTK resolves coincident topology by polygon offset
    // by default), so hiding it shows the skin beneath.
    scalpActor->GetMapper()->SetRelativeCoincidentTopologyPolygonOffsetParameters(-1.0, -2.0);
    auto* scalp = scalpActor->GetProperty();
    setColour(scalp, style.scalp);
    scalp->SetInterpolationToPhong();
    scalp->SetAmbient(0.18);
    scalp->SetDiffuse(0.85);
    scalp->SetSpecular(0.05);
    add(Layer::Scalp, scalpActor);

    if (regions && !regions->centres.empty()) addRegions(headData, regions->centres);
    addOccluder(headData);

    addFramePoints(head.mesh().vertices, stride);
    // The scalp centroid, lowered to the bottom of the scalp: roughly the middle of the skull.
    Eigen::Vector3d hairCentre = head.scalpCentroid();
    hairCentre.y() = head.scalpBounds().min.y();
    return hairCentre;
  }

  /// The scalp faces again, flat-coloured by region and offset over the scalp tint.
  void addRegions(vtkPolyData* headData, const std::vector<Eigen::Vector3d>& centres) {
    auto regionData = scalpSubset(headData);
    addRegionColours(regionData, centres);
    auto regionActor = actorFor(regionData);
    auto* mapper = regionActor->GetMapper();
    mapper->SetRelativeCoincidentTopologyPolygonOffsetParameters(-2.0, -4.0);
    colourBy(mapper, "regions", true, nullptr);
    auto* property = regionActor->GetProperty();
    property->SetInterpolationToPhong();
    property->SetAmbient(0.3);
    property->SetDiffuse(0.75);
    property->SetSpecular(0.0);
    add(Layer::Regions, regionActor);
  }

  /// The overlay's copy of the head writes depth but (nearly) no colour, so the curve ghosts
  /// show through hair but not through the head. VTK blends every pass with the source alpha
  /// and discards fragments of alpha 0, hence the tiny alpha rather than zero.
  void addOccluder(vtkPolyData* headData) {
    occluder = actorFor(headData);
    occluder->GetShaderProperty()->AddFragmentShaderReplacement(
        "//VTK::Light::Impl", true,
        "//VTK::Light::Impl\n  gl_FragData[0] = vec4(0.0, 0.0, 0.0, 0.001);\n", false);
    occluder->SetVisibility(visible[layerIndex(Layer::Head)] ? 1 : 0);
    overlay->AddActor(occluder);
  }

  /// The members as shaded lines, and their preview subset.
  void addMembers(const StrandSet& set, const Eigen::Vector3d& hairCentre, std::size_t stride) {
    auto data = toPolyData(set);
    addHairShading(data, set, hairCentre, style);
    addWispColours(data, "wispColours");
    auto actor = actorFor(data);
    auto* hair = actor->GetProperty();
    hair->SetLineWidth(static_cast<float>(style.memberLineWidth));
    hair->SetAmbient(0.3);
    hair->SetDiffuse(0.85);
    hair->SetSpecular(0.35);
    hair->SetSpecularPower(30.0);
    hair->SetSpecularColor(1.0, 0.93, 0.85);
    add(Layer::Members, actor);
    members = actor;
    memberData = data;
    addFramePoints(set.points, stride);

    // The preview keeps every kPreviewRatio-th member (members come wisp by wisp, so each wisp
    // keeps that share) with its cell data, over the members' points and point data.
    membersPreview = actorFor(everyNthLine(data, kPreviewRatio, previewPoints));
    membersPreview->GetProperty()->DeepCopy(hair);
    // Thicker, so a quarter of the strands still covers roughly the same area.
    membersPreview->GetProperty()->SetLineWidth(static_cast<float>(kPreviewWidening * style.memberLineWidth));
    membersPreview->PickableOff();
    renderer->AddActor(membersPreview);
  }

  /// The masters as thin tubes.
  void addMasters(const StrandSet& set, std::size_t stride) {
    auto data = toPolyData(set);
    addWispColours(data, "wispColours");
    auto tube = vtkSmartPointer<vtkTubeFilter>::New();
    tube->SetInputData(data);
    tube->SetRadius(style.masterTubeRadius);
    tube->SetNumberOfSides(kMasterTubeSides);
    auto actor = actorFor(tube->GetOutputPort());
    auto* master = actor->GetProperty();
    setColour(master, style.master);
    master->SetInterpolationToPhong();
    master->SetAmbient(0.2);
    master->SetDiffuse(0.85);
    master->SetSpecular(0.4);
    master->SetSpecularPower(30.0);
    add(Layer::Masters, actor);
    masters = actor;
    addFramePoints(set.points, stride);
  }

  /// The pieces of one result curve: its tube, and a ponytail's circle and tie or a curl's
  /// wave.
  void addCurve(const CurveGeometry& curve) {
    curves.emplace_back();
    switch (curve.type) {
      case CurveType::Straight:
        addCurvePiece(tubePiece(curve.points, style.curveTubeRadius, style.straightCurve));
        break;
      case CurveType::Ponytail: {
        addCurvePiece(tubePiece(curve.points, style.curveTubeRadius, style.ponytailCurve));
        std::vector<Eigen::Vector3d> loop = curve.circle;
        if (loop.size() >= 3) loop.push_back(loop.front());
        addCurvePiece(tubePiece(loop, style.curveTubeRadius, style.ponytailCurve));
        addCurvePiece(spherePiece(curve.tiePoint, style.tieSphereRadius, style.ponytailCurve));
        bounds.extend(curve.tiePoint);
        addFramePoints(loop, 1);
        break;
      }
      case CurveType::Curl:
        addCurvePiece(tubePiece(curve.points, style.curveTubeRadius, style.curlCurve));
        addCurvePiece(tubePiece(curve.wavy, style.wavyTubeRadius, style.curlCurve));
        addFramePoints(curve.wavy, 1);
        break;
    }
    addFramePoints(curve.points, 1);
  }
};

HairScene::HairScene(const HairSceneStyle& style) : impl_(std::make_unique<Impl>()) {
  impl_->style = style;
  auto* renderer = impl_->renderer.Get();
  renderer->GradientBackgroundOn();
  renderer->SetBackground(style.backgroundBottom.data());
  renderer->SetBackground2(style.backgroundTop.data());
  renderer->UseFXAAOn();
  // A key light above and to the side, a soft fill and rim lights, all following the camera;
  // materials add a little ambient so the shadow side never goes black.
  renderer->AutomaticLightCreationOff();
  auto lights = vtkSmartPointer<vtkLightKit>::New();
  lights->SetKeyLightIntensity(0.85);
  lights->SetKeyLightElevation(45.0);
  lights->SetKeyLightAzimuth(20.0);
  lights->SetKeyToFillRatio(2.0);
  lights->SetKeyToHeadRatio(3.0);
  lights->SetKeyToBackRatio(3.0);
  lights->AddLightsToRenderer(renderer);

  // The overlay draws over the scene with its own depth buffer and the same camera and lights.
  auto* overlay = impl_->overlay.Get();
  overlay->SetLayer(1);
  overlay->InteractiveOff();
  overlay->SetActiveCamera(renderer->GetActiveCamera());
  overlay->AutomaticLightCreationOff();
  lights->AddLightsToRenderer(overlay);
  overlay->AddActor2D(impl_->stopLegend);
  overlay->AddActor2D(impl_->sBar);
}

HairScene::~HairScene() = default;

vtkRenderer* HairScene::renderer() const noexcept { return impl_->renderer.Get(); }

vtkRenderer* HairScene::overlayRenderer() const noexcept { return impl_->overlay.Get(); }

void HairScene::addToWindow(vtkRenderWindow* window) {
  window->SetNumberOfLayers(std::max(window->GetNumberOfLayers(), 2));
  window->AddRenderer(impl_->renderer);
  window->AddRenderer(impl_->overlay);
}

void HairScene::setResult(const PipelineResult& result) {
  auto& impl = *impl_;
  impl.clear();
  impl.masterSet = result.masters;
  const RunStatistics stats = statisticsOf(result);
  const std::size_t headPoints = result.head ? result.head->mesh().vertexCount() : 0;
  const std::size_t stride = std::max<std::size_t>(1, (headPoints + stats.nodes) / kMaxFramePoints);

  Eigen::Vector3d hairCentre = Eigen::Vector3d::Zero();
  if (result.head) hairCentre = impl.addHead(*result.head, result.regions.get(), stride);
  if (result.members && result.members->strandCount() > 0) {
    impl.addMembers(*result.members, hairCentre, stride);
  }
  if (result.masters && result.masters->strandCount() > 0) impl.addMasters(*result.masters, stride);
  fillStopLegend(impl.stopLegend, stats.stops);
  impl.applySelection();  // also applies the colouring

  if (result.curves) {
    for (const CurveGeometry& curve : *result.curves) impl.addCurve(curve);
  }
  impl.applyCurveState();
  impl.applyHeadOpacity();
  impl.applyPreview();
}

Expected<void> HairScene::setView(const std::string& view) {
  const auto axes = viewAxes(view);
  if (!axes) {
    return makeError(ErrorCode::BadParameter,
                     "view: must be front, side, back or top, got '" + view + "'");
  }
  impl_->frame(axes->direction, axes->up);
  return {};
}

Expected<void> HairScene::frameWisp(std::int32_t wisp) {
  auto& impl = *impl_;
  const StrandSet* masters = impl.masterSet.get();
  std::vector<Eigen::Vector3d> points;
  Box3 box;
  if (masters != nullptr) {
    for (std::size_t i = 0; i < masters->strandCount(); ++i) {
      if (masters->wisp[i] != wisp) continue;
      points.assign(masters->begin(i), masters->begin(i) + masters->size(i));
    }
  }
  if (points.empty()) {
    return makeError(ErrorCode::BadParameter,
                     "frame: there is no wisp " + std::to_string(wisp) + " in the shown result");
  }
  for (const auto& p : points) box.extend(p);
  const auto [d, up] = viewAxesOf(impl.renderer->GetActiveCamera());
  // A wisp is a few millimetres wide: frame at least a hand's width around it.
  const Eigen::Vector3d c = box.center();
  for (const double r : {-kWispFrameRadius, kWispFrameRadius}) points.push_back(c + r * up);
  impl.frame(d, up, points, box);
  return {};
}

void HairScene::resetCamera() {
  const auto [d, up] = viewAxesOf(impl_->renderer->GetActiveCamera());
  impl_->frame(d, up);
}

void HairScene::setHeadOpacity(double opacity) {
  impl_->headOpacity = std::clamp(opacity, 0.0, 1.0);
  impl_->applyHeadOpacity();
}

double HairScene::headOpacity() const { return impl_->headOpacity; }

void HairScene::setLayerVisible(Layer layer, bool visible) {
  impl_->visible[layerIndex(layer)] = visible;
  if (layer == Layer::Curves) {
    impl_->applyCurveState();
  } else {
    for (const auto& actor : impl_->actors[layerIndex(layer)]) {
      actor->SetVisibility(visible ? 1 : 0);
    }
  }
  if (layer == Layer::Head) impl_->applyHeadOpacity();
  if (layer == Layer::Masters) impl_->applySelectionVisibility();
  if (layer == Layer::Members) impl_->applyPreview();
}

void HairScene::setPreview(bool preview) {
  impl_->preview = preview;
  impl_->applyPreview();
}

bool HairScene::preview() const { return impl_->preview; }

vtkActor* HairScene::membersPreviewActor() const { return impl_->membersPreview.Get(); }

bool HairScene::layerVisible(Layer layer) const { return impl_->visible[layerIndex(layer)]; }

void HairScene::setStrandColoring(StrandColoring coloring) {
  impl_->coloring = coloring;
  impl_->applyColoring();
}

StrandColoring HairScene::strandColoring() const { return impl_->coloring; }

void HairScene::highlightCurve(int index) {
  impl_->highlighted = index < 0 ? -1 : index;
  impl_->applyCurveState();
}

int HairScene::highlightedCurve() const { return impl_->highlighted; }

void HairScene::setCurveHidden(int index, bool hidden) {
  if (index < 0) return;
  auto& flags = impl_->hiddenCurves;
  const auto i = static_cast<std::size_t>(index);
  if (i >= flags.size()) flags.resize(i + 1, false);
  flags[i] = hidden;
  impl_->applyCurveState();
}

bool HairScene::curveHidden(int index) const {
  return index >= 0 && impl_->isHidden(static_cast<std::size_t>(index));
}

std::vector<vtkActor*> HairScene::curveActors(int index) const {
  std::vector<vtkActor*> actors;
  if (index < 0 || static_cast<std::size_t>(index) >= impl_->curves.size()) return actors;
  for (const CurvePiece& piece : impl_->curves[static_cast<std::size_t>(index)]) {
    actors.push_back(piece.actor.Get());
  }
  return actors;
}

void HairScene::setSelectedWisps(const std::vector<std::int32_t>& wisps) {
  std::vector<std::int32_t> sorted = wisps;
  std::sort(sorted.begin(), sorted.end());
  sorted.erase(std::unique(sorted.begin(), sorted.end()), sorted.end());
  if (sorted == impl_->selected) return;
  impl_->selected = std::move(sorted);
  impl_->applySelection();
}

const std::vector<std::int32_t>& HairScene::selectedWisps() const { return impl_->selected; }

vtkActor* HairScene::selectedMastersActor() const { return impl_->selectedMasters.Get(); }

vtkActor* HairScene::mastersActor() const { return impl_->masters.Get(); }

vtkActor* HairScene::membersActor() const { return impl_->members.Get(); }

void HairScene::setReferenceStrands(std::shared_ptr<const StrandSet> strands) {
  auto& impl = *impl_;
  auto& layer = impl.actors[layerIndex(Layer::Reference)];
  for (const auto& actor : layer) impl.renderer->RemoveActor(actor);
  layer.clear();
  impl.reference = nullptr;
  impl.referenceFrame.clear();
  impl.referenceBounds = Box3{};
  if (!strands || strands->strandCount() == 0) return;
  impl.reference = std::move(strands);
  const std::size_t stride = std::max<std::size_t>(1, impl.reference->points.size() / kMaxFramePoints);
  for (std::size_t i = 0; i < impl.reference->points.size(); i += stride) {
    impl.referenceFrame.push_back(impl.reference->points[i]);
  }
  for (const auto& p : impl.reference->points) impl.referenceBounds.extend(p);
  auto actor = actorFor(toPolyData(*impl.reference));
  auto* property = actor->GetProperty();
  setColour(property, impl.style.reference);
  property->SetLineWidth(static_cast<float>(impl.style.referenceLineWidth));
  property->SetOpacity(impl.style.referenceOpacity);
  property->LightingOff();  // flat grey: a reference, not hair
  actor->PickableOff();
  impl.add(Layer::Reference, actor);
}

std::shared_ptr<const StrandSet> HairScene::referenceStrands() const { return impl_->reference; }

vtkActor* HairScene::referenceActor() const {
  const auto& layer = impl_->actors[layerIndex(Layer::Reference)];
  return layer.empty() ? nullptr : layer.front().Get();
}

Box3 HairScene::bounds() const { return impl_->bounds; }

int HairScene::actorCount(Layer layer) const {
  return static_cast<int>(impl_->actors[layerIndex(layer)].size());
}

}  // namespace hf::widgets
