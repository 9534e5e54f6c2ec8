// SPDX-License-Identifier: GPL-3.0-or-later
#include "hf/widgets/trace_view.h"

#include <vtkActor.h>
#include <vtkArrowSource.h>
#include <vtkBillboardTextActor3D.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCommand.h>
#include <vtkCellArray.h>
#include <vtkMatrix4x4.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkSphereSource.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <type_traits>
#include <vector>

#include "hf/widgets/vtk_convert.h"

namespace hf::widgets {
namespace {

constexpr int kMaxGridNodes = 8;  // equation (2) reads the 8 corners of p's cell
constexpr double kTinyArrow = 1e-9;
constexpr double kNodeVectorLength = 0.5;  ///< a grid node's V drawn this many cells long
constexpr int kSphereResolution = 16;
constexpr int kLabelFontSize = 14;
constexpr int kStopFontSize = 16;
/// A weight label's box in pixels ("0.25" in bold at kLabelFontSize, with a little air).
constexpr int kLabelWidth = 40;
constexpr int kLabelHeight = kLabelFontSize + 4;
constexpr int kLabelGap = 3;  ///< pixels between a node's sphere and its label

void setColour(vtkProperty* property, const std::array<double, 3>& rgb) {
  property->SetColor(rgb[0], rgb[1], rgb[2]);
}

/// An unpickable actor drawing `input`: a pipeline's output port or a polydata.
template <typename Input>
vtkSmartPointer<vtkActor> actorOf(Input* input) {
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  if constexpr (std::is_same_v<Input, vtkAlgorithmOutput>) {
    mapper->SetInputConnection(input);
  } else {
    mapper->SetInputData(input);
  }
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->PickableOff();
  return actor;
}

struct Sphere {
  vtkSmartPointer<vtkSphereSource> source = vtkSmartPointer<vtkSphereSource>::New();
  vtkSmartPointer<vtkActor> actor;

  Sphere(const std::array<double, 3>& rgb) {
    source->SetThetaResolution(kSphereResolution);
    source->SetPhiResolution(kSphereResolution);
    actor = actorOf(source->GetOutputPort());
    setColour(actor->GetProperty(), rgb);
    actor->GetProperty()->SetAmbient(0.35);
    actor->GetProperty()->SetSpecular(0.3);
  }
  void place(const Eigen::Vector3d& centre, double radius) {
    source->SetCenter(centre.x(), centre.y(), centre.z());
    source->SetRadius(radius);
  }
};

/// An arrow placed by its actor's matrix: vtkArrowSource's unit +X arrow scaled to `length`
/// along `direction` from `start`.
struct Arrow {
  vtkSmartPointer<vtkActor> actor;

  explicit Arrow(const std::array<double, 3>& rgb) {
    auto source = vtkSmartPointer<vtkArrowSource>::New();
    source->SetShaftRadius(0.04);
    source->SetTipRadius(0.11);
    source->SetTipLength(0.3);
    source->SetShaftResolution(12);
    source->SetTipResolution(16);
    actor = actorOf(source->GetOutputPort());
    setColour(actor->GetProperty(), rgb);
    actor->GetProperty()->SetAmbient(0.4);
  }
  /// Hides the arrow when it would be too short to see.
  void place(const Eigen::Vector3d& start, const Eigen::Vector3d& direction, double length) {
    const double norm = direction.norm();
    if (!(norm > kTinyArrow && length > kTinyArrow)) {
      actor->SetVisibility(0);
      return;
    }
    const Eigen::Vector3d d = direction / norm;
    const Eigen::Vector3d helper =
        std::abs(d.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
    const Eigen::Vector3d u = d.cross(helper).normalized();
    const Eigen::Vector3d w = d.cross(u);
    auto m = vtkSmartPointer<vtkMatrix4x4>::New();
    for (int r = 0; r < 3; ++r) {
      m->SetElement(r, 0, length * d[r]);
      m->SetElement(r, 1, length * u[r]);
      m->SetElement(r, 2, length * w[r]);
      m->SetElement(r, 3, start[r]);
    }
    actor->SetUserMatrix(m);
  }
};

template <typename Text = vtkBillboardTextActor3D>
vtkSmartPointer<Text> label(const std::array<double, 3>& rgb, int size) {
  auto text = vtkSmartPointer<Text>::New();
  auto* property = text->GetTextProperty();
  property->SetFontSize(size);
  property->SetColor(rgb[0], rgb[1], rgb[2]);
  property->BoldOn();
  property->ShadowOn();
  property->SetJustificationToLeft();
  property->SetVerticalJustificationToBottom();
  text->PickableOff();
  return text;
}

/// Segments from each of `starts` to the matching `ends`.
vtkSmartPointer<vtkPolyData> segments(const std::vector<Eigen::Vector3d>& starts,
                                      const std::vector<Eigen::Vector3d>& ends) {
  auto points = vtkSmartPointer<vtkPoints>::New();
  auto lines = vtkSmartPointer<vtkCellArray>::New();
  for (std::size_t i = 0; i < starts.size(); ++i) {
    const vtkIdType a = points->InsertNextPoint(starts[i].data());
    const vtkIdType b = points->InsertNextPoint(ends[i].data());
    const vtkIdType ids[2] = {a, b};
    lines->InsertNextCell(2, ids);
  }
  auto data = vtkSmartPointer<vtkPolyData>::New();
  data->SetPoints(points);
  data->SetLines(lines);
  return data;
}

std::string number(double value, const char* format) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, format, value);
  return buffer;
}

}  // namespace

std::string stopExplanation(const GrowthTrace& trace) {
  const std::string name = stopReasonName(trace.stop);
  if (trace.steps.empty()) return name;
  const TraceStep& last = trace.steps.back();
  switch (trace.stop) {
    case StopReason::WeakField:
      return name + ": |v| " + number(last.magnitude, "%.3g") + " < s " +
             number(trace.options.stop, "%.3g");
    case StopReason::MaxNodes:
      return name + ": " + std::to_string(trace.steps.size()) + " nodes, the limit";
    case StopReason::LeftGrid:
      return name + ": the next node would leave the field grid";
    case StopReason::Collision:
      return name + ": the step could not stay outside the head";
    default:
      return name;
  }
}

struct TraceView::Impl {
  vtkSmartPointer<vtkRenderWindow> window;
  vtkSmartPointer<vtkRenderer> renderer = vtkSmartPointer<vtkRenderer>::New();
  TraceViewStyle style;
  std::shared_ptr<const GrowthTrace> trace;
  double cell = 0.01;
  std::size_t step = 0;
  bool visible = true;

  vtkSmartPointer<vtkActor> path;
  Sphere node{style.node};
  std::vector<Sphere> grid;
  /// Drawn in screen space over everything (a 3D label would be hidden by the sphere of a node
  /// in front of its own), placed each frame by layoutLabels at their anchors.
  std::vector<vtkSmartPointer<vtkTextActor>> weights;
  std::vector<Eigen::Vector3d> anchors;
  vtkSmartPointer<vtkActor> spokes;       ///< p to each surrounding node
  vtkSmartPointer<vtkActor> nodeVectors;  ///< each surrounding node's V
  Arrow velocity{style.velocity};
  Arrow before{style.before};
  Arrow after{style.after};
  Arrow normal{style.normal};
  vtkSmartPointer<vtkBillboardTextActor3D> stop;
  int gridShown = 0;
  int overlapping = 0;  ///< weight labels still overlapping another after the last layout
  int stacked = 0;      ///< weight labels the last layout moved off their anchor
  vtkSmartPointer<vtkCallbackCommand> beforeRender = vtkSmartPointer<vtkCallbackCommand>::New();

  explicit Impl(const TraceViewStyle& s) : style(s) {
    for (int i = 0; i < kMaxGridNodes; ++i) {
      grid.emplace_back(style.grid);
      weights.push_back(label<vtkTextActor>(style.grid, kLabelFontSize));
      anchors.emplace_back(Eigen::Vector3d::Zero());
    }
    stop = label(style.node, kStopFontSize);
  }

  std::vector<vtkProp*> props() {
    std::vector<vtkProp*> all{node.actor,  velocity.actor, before.actor,
                              after.actor, normal.actor,   stop};
    if (path) all.push_back(path);
    if (spokes) all.push_back(spokes);
    if (nodeVectors) all.push_back(nodeVectors);
    for (auto& sphere : grid) all.push_back(sphere.actor);
    for (auto& text : weights) all.push_back(text);
    return all;
  }

  void removeAll() {
    for (vtkProp* prop : props()) renderer->RemoveViewProp(prop);
    if (path) path = nullptr;
    if (spokes) spokes = nullptr;
    if (nodeVectors) nodeVectors = nullptr;
  }

  void addAll() {
    for (vtkProp* prop : props()) renderer->AddViewProp(prop);
  }

  /// Stacks the weight labels in screen space so that none covers another: seen along a grid
  /// axis, two of a cell's corners fall on the same pixel, and their labels would be drawn over
  /// each other. Runs before every frame (the camera may have moved): each label, in order of
  /// its anchor's height on screen, moves down by a label's height until it is clear of the
  /// ones already placed.
  void layoutLabels() {
    overlapping = 0;
    stacked = 0;
    if (!trace || gridShown == 0) return;
    struct Box {
      int k;
      double x, y, depth;  ///< the label's corner in pixels, beside its node's sphere; the node's depth
    };
    const auto toDisplay = [this](const Eigen::Vector3d& p) {
      renderer->SetWorldPoint(p.x(), p.y(), p.z(), 1.0);
      renderer->WorldToDisplay();
      Eigen::Vector3d display;
      renderer->GetDisplayPoint(display.data());
      return display;
    };
    Eigen::Vector3d right;
    renderer->GetActiveCamera()->GetViewPlaneNormal(right.data());
    Eigen::Vector3d up;
    renderer->GetActiveCamera()->GetViewUp(up.data());
    right = up.cross(right).normalized();
    std::vector<Box> boxes;
    for (int i = 0; i < gridShown; ++i) {
      const auto k = static_cast<std::size_t>(i);
      const Eigen::Vector3d centre = toDisplay(anchors[k]);
      const double radius = (toDisplay(anchors[k] + grid[k].source->GetRadius() * right) - centre).head<2>().norm();
      boxes.push_back({i, centre.x() + std::min(radius, 100.0) + kLabelGap, centre.y(), centre.z()});
    }
    // Top to bottom; of two on one spot, the nearer one's label first.
    std::stable_sort(boxes.begin(), boxes.end(), [](const Box& a, const Box& b) {
      return std::lround(a.y) != std::lround(b.y) ? a.y > b.y : a.depth < b.depth;
    });
    const auto clash = [](double ax, double ay, double bx, double by) {
      return std::abs(ax - bx) < kLabelWidth && std::abs(ay - by) < kLabelHeight;
    };
    std::vector<Box> placed;
    for (Box box : boxes) {
      const double anchor = box.y;
      // Each placed label can push this one down at most twice.
      for (std::size_t tries = 0; tries <= 2 * placed.size(); ++tries) {
        const bool hit = std::any_of(placed.begin(), placed.end(), [&](const Box& other) {
          return clash(box.x, box.y, other.x, other.y);
        });
        if (!hit) break;
        box.y -= kLabelHeight;
      }
      const auto k = static_cast<std::size_t>(box.k);
      weights[k]->SetDisplayPosition(static_cast<int>(std::lround(box.x)),
                                     static_cast<int>(std::lround(box.y)));
      stacked += std::lround(box.y - anchor) != 0 ? 1 : 0;
      placed.push_back(box);
    }
    for (std::size_t a = 0; a < placed.size(); ++a) {
      for (std::size_t b = a + 1; b < placed.size(); ++b) {
        overlapping += clash(placed[a].x, placed[a].y, placed[b].x, placed[b].y) ? 1 : 0;
      }
    }
  }

  /// Shows step `step`: every actor placed, shown or hidden for it.
  void apply() {
    if (!trace || trace->steps.empty()) return;
    const TraceStep& s = trace->steps[step];
    const int on = visible ? 1 : 0;
    path->SetVisibility(on);
    node.place(s.p, style.nodeRadius * cell);
    node.actor->SetVisibility(on);

    // Equation (2): the surrounding nodes with their weights, joined to p, with their vectors.
    std::vector<Eigen::Vector3d> from, to, tails, heads;
    gridShown = static_cast<int>(std::min<std::size_t>(s.nodes.size(), kMaxGridNodes));
    for (int i = 0; i < kMaxGridNodes; ++i) {
      const auto k = static_cast<std::size_t>(i);
      const bool used = i < gridShown;
      grid[k].actor->SetVisibility(used ? on : 0);
      weights[k]->SetVisibility(used ? on : 0);
      if (!used) continue;
      const TraceNode& n = s.nodes[k];
      grid[k].place(n.position, style.gridRadius * cell * std::cbrt(std::max(n.weight, 0.0)));
      anchors[k] = n.position;
      weights[k]->SetInput(number(n.weight, "%.2f").c_str());
      from.push_back(s.p);
      to.push_back(n.position);
      tails.push_back(n.position);
      heads.push_back(n.position + kNodeVectorLength * cell * n.vector);
    }
    replaceLines(spokes, segments(from, to), 1.0, 0.55);
    replaceLines(nodeVectors, segments(tails, heads), 2.0, 1.0);

    velocity.place(s.p, s.sample.vector, style.arrowLength * cell * s.magnitude);
    velocity.actor->SetVisibility(on && s.magnitude > kTinyArrow ? 1 : 0);
    const int projection = on && s.projected ? 1 : 0;
    const double l = style.arrowLength * cell;
    before.place(s.p, s.before, l);
    after.place(s.p, s.after, l);
    normal.place(s.p, s.surface.normal, l);
    for (Arrow* arrow : {&before, &after, &normal}) arrow->actor->SetVisibility(projection);

    const bool last = step + 1 == trace->steps.size();
    stop->SetInput(stopExplanation(*trace).c_str());
    const Eigen::Vector3d at = s.p + 0.3 * cell * Eigen::Vector3d::UnitX();
    stop->SetPosition(at.x(), at.y(), at.z());
    stop->SetVisibility(last ? on : 0);
  }

  void replaceLines(vtkSmartPointer<vtkActor>& actor, vtkPolyData* data, double width,
                    double opacity) {
    if (actor) renderer->RemoveViewProp(actor);
    actor = actorOf(data);
    setColour(actor->GetProperty(), style.grid);
    actor->GetProperty()->LightingOff();
    actor->GetProperty()->SetLineWidth(static_cast<float>(width));
    actor->GetProperty()->SetOpacity(opacity);
    actor->SetVisibility(visible ? 1 : 0);
    renderer->AddViewProp(actor);
  }
};

TraceView::TraceView(vtkRenderWindow* window, vtkRenderer* scene, const TraceViewStyle& style)
    : impl_(std::make_unique<Impl>(style)) {
  auto& impl = *impl_;
  impl.window = window;
  impl.renderer->SetLayer(2);
  impl.renderer->InteractiveOff();
  impl.renderer->SetActiveCamera(scene->GetActiveCamera());
  impl.beforeRender->SetClientData(&impl);
  impl.beforeRender->SetCallback([](vtkObject*, unsigned long, void* data, void*) {
    static_cast<Impl*>(data)->layoutLabels();
  });
  impl.renderer->AddObserver(vtkCommand::StartEvent, impl.beforeRender);
  window->SetNumberOfLayers(std::max(window->GetNumberOfLayers(), 3));
  window->AddRenderer(impl.renderer);
}

TraceView::~TraceView() {
  clear();
  impl_->renderer->RemoveObserver(impl_->beforeRender);
  impl_->window->RemoveRenderer(impl_->renderer);
}

vtkRenderer* TraceView::renderer() const { return impl_->renderer.Get(); }

void TraceView::setTrace(std::shared_ptr<const GrowthTrace> trace, double cell) {
  clear();
  if (!trace || trace->steps.empty()) return;
  auto& impl = *impl_;
  impl.trace = std::move(trace);
  impl.cell = cell > 0.0 ? cell : impl.cell;
  impl.step = 0;
  impl.path = actorOf(toPolyData(impl.trace->points()).Get());
  setColour(impl.path->GetProperty(), impl.style.path);
  impl.path->GetProperty()->LightingOff();
  impl.path->GetProperty()->SetLineWidth(static_cast<float>(impl.style.pathLineWidth));
  impl.addAll();
  impl.apply();
}

void TraceView::setStep(std::size_t step) {
  auto& impl = *impl_;
  if (!impl.trace) return;
  impl.step = std::min(step, impl.trace->steps.size() - 1);
  impl.apply();
}

void TraceView::clear() {
  auto& impl = *impl_;
  if (!impl.trace) return;
  impl.removeAll();
  impl.trace = nullptr;
  impl.step = 0;
  impl.gridShown = 0;
}

void TraceView::setVisible(bool visible) {
  impl_->visible = visible;
  impl_->apply();
}

void TraceView::centreCamera(vtkRenderer* renderer, bool zoom, double cellsAcross) const {
  const auto& impl = *impl_;
  if (!impl.trace || renderer == nullptr) return;
  vtkCamera* camera = renderer->GetActiveCamera();
  Eigen::Vector3d focal, position;
  camera->GetFocalPoint(focal.data());
  camera->GetPosition(position.data());
  Eigen::Vector3d back = position - focal;
  double distance = back.norm();
  if (!(distance > 0.0)) return;
  back /= distance;
  if (zoom) {
    const double halfAngle = 0.5 * camera->GetViewAngle() * std::numbers::pi / 180.0;
    distance = 0.5 * cellsAcross * impl.cell / std::tan(halfAngle);
  }
  const Eigen::Vector3d p = impl.trace->steps[impl.step].p;
  const Eigen::Vector3d eye = p + distance * back;
  camera->SetFocalPoint(p.data());
  camera->SetPosition(eye.data());
  renderer->ResetCameraClippingRange();
}

bool TraceView::active() const { return impl_->trace != nullptr; }

std::size_t TraceView::step() const { return impl_->step; }

Eigen::Vector3d TraceView::nodeMarker() const {
  if (!impl_->trace) return Eigen::Vector3d::Zero();
  const double* c = impl_->node.source->GetCenter();
  return {c[0], c[1], c[2]};
}

int TraceView::gridMarkers() const { return impl_->trace ? impl_->gridShown : 0; }

int TraceView::overlappingLabels() const { return impl_->trace ? impl_->overlapping : 0; }

int TraceView::stackedLabels() const { return impl_->trace ? impl_->stacked : 0; }

bool TraceView::projectionShown() const {
  return impl_->trace && impl_->normal.actor->GetVisibility() != 0;
}

bool TraceView::stopShown() const { return impl_->trace && impl_->stop->GetVisibility() != 0; }

}  // namespace hf::widgets
