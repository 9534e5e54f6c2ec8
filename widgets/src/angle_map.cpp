// SPDX-License-Identifier: GPL-3.0-or-later
#include "hf/widgets/angle_map.h"

#include <Eigen/Geometry>
#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkColorTransferFunction.h>
#include <vtkFloatArray.h>
#include <vtkLookupTable.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkSmartPointer.h>
#include <vtkTextProperty.h>
#include <vtkWeakPointer.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <utility>

#include "hf/assert.h"

namespace hf::widgets {
namespace {

constexpr double kMaxDegrees = 180.0;
constexpr int kTableSize = 256;
constexpr double kOpacity = 0.9;
constexpr double kGhostOpacity = 0.6;  // the copy drawn over the hair
/// Degrees and colour stops: pale where the fields agree, warmer and darker as they part.
struct Stop {
  double degrees;
  std::array<double, 3> rgb;
};
constexpr std::array<Stop, 5> kStops{{{0.0, {0.96, 0.96, 0.92}},
                                      {10.0, {0.99, 0.85, 0.46}},
                                      {30.0, {0.98, 0.55, 0.20}},
                                      {90.0, {0.80, 0.10, 0.15}},
                                      {180.0, {0.25, 0.02, 0.30}}}};

void fillTable(vtkLookupTable* table) {
  vtkNew<vtkColorTransferFunction> ramp;
  for (const Stop& stop : kStops) ramp->AddRGBPoint(stop.degrees, stop.rgb[0], stop.rgb[1], stop.rgb[2]);
  table->SetNumberOfTableValues(kTableSize);
  for (int i = 0; i < kTableSize; ++i) {
    double rgb[3];
    ramp->GetColor(kMaxDegrees * i / (kTableSize - 1), rgb);
    table->SetTableValue(i, rgb[0], rgb[1], rgb[2], 1.0);
  }
  table->SetTableRange(0.0, kMaxDegrees);
}

}  // namespace

std::vector<float> fieldAngles(const VectorField& a, const VectorField& b) {
  HF_ASSERT(a.grid.dims == b.grid.dims, "fieldAngles needs fields on one grid");
  std::vector<float> angles(a.vectors.size(), kNoAngle);
  for (std::size_t i = 0; i < angles.size(); ++i) {
    if (a.hops[i] < 0 || b.hops[i] < 0) continue;
    const Eigen::Vector3d u = a.vectors[i].cast<double>();
    const Eigen::Vector3d v = b.vectors[i].cast<double>();
    if (u.squaredNorm() == 0.0 || v.squaredNorm() == 0.0) continue;
    const double radians = std::atan2(u.cross(v).norm(), u.dot(v));
    angles[i] = static_cast<float>(std::clamp(radians * 180.0 / std::numbers::pi, 0.0, kMaxDegrees));
  }
  return angles;
}

struct AngleMapLayer::Impl {
  std::shared_ptr<const VectorField> a, b;
  std::vector<float> angles;
  int axis = 0;
  double fraction = 0.5;
  bool visible = false;
  vtkWeakPointer<vtkRenderer> renderer;
  vtkWeakPointer<vtkRenderer> overlay;
  vtkNew<vtkPolyData> squares;
  vtkNew<vtkLookupTable> table;
  vtkNew<vtkPolyDataMapper> mapper;
  vtkNew<vtkActor> actor;
  vtkNew<vtkActor> ghost;  ///< the same squares in the overlay, seen through the hair
  vtkNew<vtkScalarBarActor> bar;

  Impl() {
    fillTable(table);
    mapper->SetInputData(squares);
    mapper->SetLookupTable(table);
    mapper->UseLookupTableScalarRangeOn();
    mapper->SetScalarModeToUseCellData();
    mapper->ScalarVisibilityOn();
    actor->SetMapper(mapper);
    actor->GetProperty()->LightingOff();
    actor->GetProperty()->SetOpacity(kOpacity);
    actor->VisibilityOff();
    ghost->SetMapper(mapper);
    ghost->GetProperty()->LightingOff();
    ghost->GetProperty()->SetOpacity(kGhostOpacity);
    ghost->VisibilityOff();
    bar->SetLookupTable(table);
    bar->SetTitle("angle A-B\n(degrees)");
    bar->SetNumberOfLabels(7);
    bar->SetLabelFormat("%.0f");
    bar->UnconstrainedFontSizeOn();
    bar->SetBarRatio(0.28);
    bar->SetPosition(0.015, 0.12);
    bar->SetWidth(0.10);
    bar->SetHeight(0.72);
    bar->SetMaximumWidthInPixels(170);
    bar->SetTextPositionToSucceedScalarBar();
    for (vtkTextProperty* text : {bar->GetTitleTextProperty(), bar->GetLabelTextProperty()}) {
      text->SetColor(0.08, 0.08, 0.10);
      text->ShadowOff();
      text->ItalicOff();
      text->SetFontFamilyToArial();
    }
    bar->GetTitleTextProperty()->SetFontSize(20);
    bar->GetLabelTextProperty()->BoldOff();
    bar->GetLabelTextProperty()->SetFontSize(16);
    bar->VisibilityOff();
  }

  int sliceIndex() const {
    if (!a) return 0;
    const int n = a->grid.dims[static_cast<std::size_t>(axis)];
    return n <= 1 ? 0 : static_cast<int>(std::lround(fraction * (n - 1)));
  }

  /// Calls `visit(i, j, k, node)` for every node of the plane with an angle.
  template <typename Visit>
  void forEachSliceNode(Visit&& visit) const {
    if (!a || angles.empty()) return;
    const Grid& grid = a->grid;
    std::array<int, 3> first{0, 0, 0};
    std::array<int, 3> end = grid.dims;
    const auto ax = static_cast<std::size_t>(axis);
    first[ax] = sliceIndex();
    end[ax] = std::min(grid.dims[ax], first[ax] + 1);
    for (int k = first[2]; k < end[2]; ++k) {
      for (int j = first[1]; j < end[1]; ++j) {
        for (int i = first[0]; i < end[0]; ++i) {
          const auto node = static_cast<std::size_t>(grid.index(i, j, k));
          if (angles[node] != kNoAngle) visit(i, j, k, node);
        }
      }
    }
  }

  void rebuild() {
    auto points = vtkSmartPointer<vtkPoints>::New();
    points->SetDataTypeToFloat();
    auto cells = vtkSmartPointer<vtkCellArray>::New();
    auto scalars = vtkSmartPointer<vtkFloatArray>::New();
    scalars->SetName("angle");
    if (a) {
      const Grid& grid = a->grid;
      const Eigen::Index u = (axis + 1) % 3;
      const Eigen::Index w = (axis + 2) % 3;
      const double half = 0.5 * grid.cell;
      forEachSliceNode([&](int i, int j, int k, std::size_t node) {
        const Eigen::Vector3d centre = grid.position(i, j, k);
        vtkIdType ids[4];
        for (int corner = 0; corner < 4; ++corner) {
          Eigen::Vector3d p = centre;
          p[u] += (corner == 1 || corner == 2) ? half : -half;
          p[w] += corner >= 2 ? half : -half;
          ids[corner] = points->InsertNextPoint(p.data());
        }
        cells->InsertNextCell(4, ids);
        scalars->InsertNextValue(angles[node]);
      });
    }
    squares->Initialize();
    squares->SetPoints(points);
    squares->SetPolys(cells);
    squares->GetCellData()->SetScalars(scalars);
    sync();
  }

  /// Takes `piece` and the colour bar out of `from`, when there is one.
  void remove(vtkRenderer* from, vtkActor* piece) {
    if (!from) return;
    from->RemoveActor(piece);
    from->RemoveActor2D(bar);
  }

  void sync() {
    const bool shown = visible && a && b;
    actor->SetVisibility(shown ? 1 : 0);
    ghost->SetVisibility(shown ? 1 : 0);
    bar->SetVisibility(shown ? 1 : 0);
  }
};

AngleMapLayer::AngleMapLayer() : impl_(std::make_unique<Impl>()) {}

AngleMapLayer::~AngleMapLayer() {
  impl_->remove(impl_->renderer, impl_->actor);
  impl_->remove(impl_->overlay, impl_->ghost);
}

void AngleMapLayer::attachOverlay(vtkRenderer* overlay) {
  HF_ASSERT(overlay != nullptr, "AngleMapLayer::attachOverlay needs a renderer");
  auto& impl = *impl_;
  if (impl.overlay == overlay) return;
  impl.remove(impl.overlay, impl.ghost);
  // The colour bar moves to the overlay too, so that the copy is not drawn over it.
  if (impl.renderer) impl.renderer->RemoveActor2D(impl.bar);
  overlay->AddActor(impl.ghost);
  overlay->AddActor2D(impl.bar);
  impl.overlay = overlay;
}

bool AngleMapLayer::seenThroughHair() const noexcept {
  return impl_->overlay && impl_->overlay->HasViewProp(impl_->ghost) && impl_->ghost->GetVisibility() != 0;
}

void AngleMapLayer::attach(vtkRenderer* renderer) {
  HF_ASSERT(renderer != nullptr, "AngleMapLayer::attach needs a renderer");
  auto& impl = *impl_;
  if (impl.renderer == renderer) return;
  impl.remove(impl.renderer, impl.actor);
  renderer->AddActor(impl.actor);
  if (!impl.overlay) renderer->AddActor2D(impl.bar);
  impl.renderer = renderer;
}

void AngleMapLayer::setFields(std::shared_ptr<const VectorField> a,
                              std::shared_ptr<const VectorField> b) {
  auto& impl = *impl_;
  impl.a = std::move(a);
  impl.b = std::move(b);
  if (impl.a && impl.b) {
    impl.angles = fieldAngles(*impl.a, *impl.b);
  } else {
    impl.a = nullptr;
    impl.b = nullptr;
    impl.angles.clear();
  }
  impl.rebuild();
}

void AngleMapLayer::setSlice(int axis, double fraction) {
  HF_ASSERT(axis >= 0 && axis <= 2, "slice axis must be 0, 1 or 2");
  auto& impl = *impl_;
  const double clamped = std::clamp(fraction, 0.0, 1.0);
  const int before = impl.sliceIndex();
  const int beforeAxis = impl.axis;
  impl.axis = axis;
  impl.fraction = clamped;
  if (beforeAxis != axis || before != impl.sliceIndex()) impl.rebuild();
}

int AngleMapLayer::sliceIndex() const { return impl_->sliceIndex(); }

void AngleMapLayer::setVisible(bool visible) {
  impl_->visible = visible;
  impl_->sync();
}

bool AngleMapLayer::visible() const noexcept { return impl_->visible; }

const std::vector<float>& AngleMapLayer::angles() const noexcept { return impl_->angles; }

std::vector<float> AngleMapLayer::sliceAngles() const {
  std::vector<float> out;
  impl_->forEachSliceNode(
      [&](int, int, int, std::size_t node) { out.push_back(impl_->angles[node]); });
  return out;
}

double AngleMapLayer::meanAngle() const {
  double sum = 0.0;
  std::size_t n = 0;
  for (const float angle : impl_->angles) {
    if (angle == kNoAngle) continue;
    sum += angle;
    ++n;
  }
  return n == 0 ? 0.0 : sum / static_cast<double>(n);
}

double AngleMapLayer::maxAngle() const {
  double largest = 0.0;
  for (const float angle : impl_->angles) largest = std::max(largest, static_cast<double>(angle));
  return largest;
}

}  // namespace hf::widgets
