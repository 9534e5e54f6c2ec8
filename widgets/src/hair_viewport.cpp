// SPDX-License-Identifier: GPL-3.0-or-later
#include "hf/widgets/hair_viewport.h"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QTimer>
#include <QVTKInteractor.h>
#include <vtkActor.h>
#include <vtkActor2D.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCellPicker.h>
#include <vtkCommand.h>
#include <vtkDataSet.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkIntArray.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper2D.h>
#include <vtkProperty2D.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <exception>
#include <iterator>
#include <limits>
#include <string>
#include <utility>

#include "hf/constraints/curve_geometry.h"
#include "hf/strands/edits.h"

namespace hf::widgets {

namespace {

constexpr double kStrokeWidth = 2.5;         // pixels
constexpr double kStrokeOutlineWidth = 5.0;  // pixels, dark edge so the stroke reads on hair
constexpr double kStrokeStartSize = 8.0;     // pixels, the dot at the stroke's first sample
constexpr double kProbePickPixels = 0.5;     // probe: how near a surface must pass, pixels
constexpr double kStrandPickPixels = 3.0;    // pick: how near a strand must pass, pixels
constexpr double kNodeGrabPixels = 10.0;     // drag: how near a master node must be, pixels
constexpr std::array<double, 3> kCutStroke{1.0, 0.25, 0.20};  // a cutting red
constexpr std::array<double, 3> kOutline{0.08, 0.08, 0.10};
constexpr int kStillDelayMs = 150;  // after this long without motion, the full frame
constexpr std::array<double, 3> kPendingCircle{1.0, 0.55, 0.90};  // a paler ponytail magenta

/// `rgb` halfway to white: a stroke waiting for its result.
std::array<double, 3> paler(const std::array<double, 3>& rgb) {
  return {0.5 + 0.5 * rgb[0], 0.5 + 0.5 * rgb[1], 0.5 + 0.5 * rgb[2]};
}

Eigen::Vector3d toVector(const double* v) { return Eigen::Vector3d(v[0], v[1], v[2]); }

std::array<double, 3> strokeColour(Tool tool, const HairSceneStyle& style) {
  switch (tool) {
    case Tool::Ponytail: return style.ponytailCurve;
    case Tool::Curl:
    case Tool::CurlEdit: return style.curlCurve;
    case Tool::Cut: return kCutStroke;
    case Tool::Lasso:
    case Tool::Drag: return style.selection;
    default: return style.straightCurve;
  }
}

/// Whether `tool` edits the selected wisps, so needs a selection before it starts.
bool needsSelection(Tool tool) {
  return tool == Tool::Cut || tool == Tool::CurlEdit || tool == Tool::Regenerate;
}

/// Even-odd test of `p` against the closed polygon `polygon`.
bool insidePolygon(const std::vector<Eigen::Vector2d>& polygon, const Eigen::Vector2d& p) {
  bool inside = false;
  for (std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
    const Eigen::Vector2d& a = polygon[i];
    const Eigen::Vector2d& b = polygon[j];
    if ((a.y() > p.y()) != (b.y() > p.y()) &&
        p.x() < a.x() + (p.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y())) {
      inside = !inside;
    }
  }
  return inside;
}

/// How a click or lasso combines with the selection: Shift adds, Ctrl removes (or toggles).
enum class Combine { Replace, Add, Remove, Toggle };

Combine combineFor(Qt::KeyboardModifiers modifiers, Combine ctrl) {
  if (modifiers & Qt::ControlModifier) return ctrl;
  if (modifiers & Qt::ShiftModifier) return Combine::Add;
  return Combine::Replace;
}

/// `current` (sorted) combined with `wisps` (sorted) by `how`.
std::vector<std::int32_t> combined(const std::vector<std::int32_t>& current,
                                   const std::vector<std::int32_t>& wisps, Combine how) {
  std::vector<std::int32_t> out;
  switch (how) {
    case Combine::Replace: return wisps;
    case Combine::Add:
      std::set_union(current.begin(), current.end(), wisps.begin(), wisps.end(),
                     std::back_inserter(out));
      break;
    case Combine::Remove:
      std::set_difference(current.begin(), current.end(), wisps.begin(), wisps.end(),
                          std::back_inserter(out));
      break;
    case Combine::Toggle:
      std::set_symmetric_difference(current.begin(), current.end(), wisps.begin(), wisps.end(),
                                    std::back_inserter(out));
      break;
  }
  return out;
}

QString toolHint(Tool tool) {
  switch (tool) {
    case Tool::Navigate: return QStringLiteral("Navigate: drag to rotate, right-drag to zoom");
    case Tool::Straight: return QStringLiteral("Straight curve: drag from the scalp");
    case Tool::Ponytail: return QStringLiteral("Ponytail: draw the circle on the scalp");
    case Tool::Curl: return QStringLiteral("Curl curve: draw a wavy stroke from the scalp");
    case Tool::Probe: return QStringLiteral("Probe: click to read the field");
    case Tool::Pick:
      return QStringLiteral("Pick: click a strand to select its wisp (Shift adds, Ctrl toggles)");
    case Tool::Lasso:
      return QStringLiteral("Lasso: draw around wisps to select them (Shift adds, Ctrl removes)");
    case Tool::Cut: return QStringLiteral("Cut: draw a stroke across the selected wisps");
    case Tool::CurlEdit: return QStringLiteral("Curl: draw a wavy stroke along the selected wisps");
    case Tool::Drag: return QStringLiteral("Drag: grab a node of a selected master and move it");
    case Tool::Regenerate:
      return QStringLiteral("Regenerate: draw a straight stroke from the scalp near the selection");
  }
  return {};
}

QString failure(const char* what, const std::exception& error) {
  return QStringLiteral("%1 failed: %2").arg(QLatin1String(what), QString::fromUtf8(error.what()));
}

/// One pixel polyline drawn over the scene in display coordinates: a bright line over a dark
/// outline, with a dot on its first sample.
class StrokeOverlay {
 public:
  StrokeOverlay() {
    data_->SetPoints(vtkSmartPointer<vtkPoints>::New());
    auto mapper = vtkSmartPointer<vtkPolyDataMapper2D>::New();
    mapper->SetInputData(data_);
    mapper->ScalarVisibilityOff();
    for (auto* actor : {outline_.Get(), line_.Get()}) {
      actor->SetMapper(mapper);
      actor->VisibilityOff();
      actor->PickableOff();
    }
    // Opaque: a sketch frame draws the stroke again over the last one (see `renderSketch`).
    auto* outline = outline_->GetProperty();
    outline->SetColor(kOutline[0], kOutline[1], kOutline[2]);
    outline->SetLineWidth(static_cast<float>(kStrokeOutlineWidth));
    outline->SetPointSize(static_cast<float>(kStrokeStartSize + 2.0));
    line_->GetProperty()->SetLineWidth(static_cast<float>(kStrokeWidth));
    line_->GetProperty()->SetPointSize(static_cast<float>(kStrokeStartSize));
  }

  void addTo(vtkRenderer* renderer) {
    renderer->AddActor2D(outline_);  // first, so the line draws over it
    renderer->AddActor2D(line_);
  }

  void setColour(const std::array<double, 3>& rgb) {
    line_->GetProperty()->SetColor(rgb[0], rgb[1], rgb[2]);
  }

  /// Draws `display` (display coordinates: pixels, y up), closed into a loop when `closed`,
  /// with the dot on sample `dot`.
  void show(const std::vector<Eigen::Vector2d>& display, bool closed, std::size_t dot = 0) {
    auto points = vtkSmartPointer<vtkPoints>::New();
    points->SetNumberOfPoints(static_cast<vtkIdType>(display.size()));
    for (std::size_t i = 0; i < display.size(); ++i) {
      points->SetPoint(static_cast<vtkIdType>(i), display[i].x(), display[i].y(), 0.0);
    }
    auto lines = vtkSmartPointer<vtkCellArray>::New();
    if (display.size() >= 2) {
      std::vector<vtkIdType> ids(display.size());
      for (std::size_t i = 0; i < ids.size(); ++i) ids[i] = static_cast<vtkIdType>(i);
      if (closed && display.size() >= 3) ids.push_back(0);
      lines->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
    }
    auto verts = vtkSmartPointer<vtkCellArray>::New();
    if (dot < display.size()) {
      const auto first = static_cast<vtkIdType>(dot);
      verts->InsertNextCell(1, &first);
    }
    data_->SetPoints(points);
    data_->SetLines(lines);
    data_->SetVerts(verts);
    outline_->VisibilityOn();
    line_->VisibilityOn();
  }

  /// Draws several open polylines (display coordinates) at once, with the dot on sample `dot`
  /// of polyline `dotLine`.
  void showLines(const std::vector<std::vector<Eigen::Vector2d>>& lines, std::size_t dotLine, std::size_t dot) {
    auto points = vtkSmartPointer<vtkPoints>::New();
    auto cells = vtkSmartPointer<vtkCellArray>::New();
    auto verts = vtkSmartPointer<vtkCellArray>::New();
    for (std::size_t l = 0; l < lines.size(); ++l) {
      std::vector<vtkIdType> ids;
      for (const auto& p : lines[l]) ids.push_back(points->InsertNextPoint(p.x(), p.y(), 0.0));
      if (ids.size() >= 2) cells->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
      if (l == dotLine && dot < ids.size()) verts->InsertNextCell(1, &ids[dot]);
    }
    data_->SetPoints(points);
    data_->SetLines(cells);
    data_->SetVerts(verts);
    outline_->VisibilityOn();
    line_->VisibilityOn();
  }

  void hide() {
    outline_->VisibilityOff();
    line_->VisibilityOff();
  }

  bool visible() const { return line_->GetVisibility() != 0; }

 private:
  vtkSmartPointer<vtkPolyData> data_ = vtkSmartPointer<vtkPolyData>::New();
  vtkSmartPointer<vtkActor2D> outline_ = vtkSmartPointer<vtkActor2D>::New();
  vtkSmartPointer<vtkActor2D> line_ = vtkSmartPointer<vtkActor2D>::New();
};

}  // namespace

struct HairViewport::Impl {
  HairViewport* owner = nullptr;
  vtkSmartPointer<vtkGenericOpenGLRenderWindow> window =
      vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New();
  HairScene scene;
  FieldLayers fieldLayers;
  /// Layer 2, over the scene's two: the strokes being sketched, in display coordinates.
  vtkSmartPointer<vtkRenderer> sketchLayer = vtkSmartPointer<vtkRenderer>::New();
  vtkSmartPointer<vtkInteractorStyleTrackballCamera> style =
      vtkSmartPointer<vtkInteractorStyleTrackballCamera>::New();

  std::shared_ptr<const PipelineResult> result;
  Sampling sampling = Sampling::InverseDistance;
  bool framed = false;  ///< whether a result has been framed once

  Tool tool = Tool::Navigate;
  bool drawing = false;                 ///< the left button is down in a sketch tool
  std::vector<Eigen::Vector2d> points;  ///< the stroke being drawn, Qt pixels (y down)
  std::optional<Stroke> circle;         ///< a ponytail's circle, waiting for the tail
  HairViewport::StrokeCheck strokeCheck;  ///< refuses finished sketch strokes; may be empty
  StrokeOverlay strokeOverlay;
  StrokeOverlay circleOverlay;
  /// A finished stroke stays on screen, paler, until the result it asked for is shown: the
  /// frame that would erase it at once costs as much as the frame showing the result.
  bool pending = false;

  /// Keeps the released stroke (and a ponytail's circle) drawn, paler, and draws just that.
  void holdPending() {
    strokeOverlay.setColour(paler(strokeColour(tool, HairSceneStyle{})));
    pending = true;
    renderSketch();
  }

  /// Hides the pending stroke (not a stroke being drawn or a circle waiting for its tail);
  /// true when there was one, so the caller renders.
  bool dropPending() {
    if (!pending) return false;
    pending = false;
    if (!drawing) strokeOverlay.hide();
    if (!circle) circleOverlay.hide();
    return true;
  }

  std::vector<std::int32_t> selection;  ///< selected wisps, sorted

  /// The Drag tool's grab, while the left button is down.
  struct Grab {
    std::size_t master = 0;  ///< index in the result's masters
    std::int32_t wisp = -1;
    std::size_t node = 0;
    Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< the node before the drag
    Eigen::Vector3d translation = Eigen::Vector3d::Zero();
  };
  std::optional<Grab> grab;
  StrokeOverlay dragOverlay;
  StrandSet dragPreview;  ///< what dragOverlay shows, while `grab` is held

  /// Level of detail: the scene's preview while the camera moves and for a new result's first
  /// frame; this timer draws the full frame once things are still.
  QTimer stillTimer;
  vtkSmartPointer<vtkCallbackCommand> interaction = vtkSmartPointer<vtkCallbackCommand>::New();

  /// Draws a new result's preview frame now and its full frame as soon as the event loop has
  /// shown the preview (and handled input that came meanwhile).
  void renderPreviewThenStill() {
    scene.setPreview(true);
    render();
    stillTimer.start(0);
  }

  static void onInteraction(vtkObject* /*caller*/, unsigned long event, void* clientData,
                            void* /*callData*/) {
    auto* self = static_cast<Impl*>(clientData);
    if (event == vtkCommand::StartInteractionEvent) {
      self->stillTimer.stop();
      self->scene.setPreview(true);
    } else {
      self->stillTimer.start(kStillDelayMs);
    }
  }

  vtkSmartPointer<vtkCallbackCommand> renderTimer = vtkSmartPointer<vtkCallbackCommand>::New();
  std::chrono::steady_clock::time_point renderStart;
  unsigned long startObserver = 0;
  unsigned long endObserver = 0;

  bool sketching() const { return drawing || circle.has_value() || grab.has_value(); }

  /// Wisps of the shown result: its regions, else one per master.
  std::size_t wispCount() const {
    if (!result) return 0;
    if (result->regions && !result->regions->centres.empty()) {
      return result->regions->centres.size();
    }
    return result->masters ? result->masters->strandCount() : 0;
  }

  bool isSelected(std::int32_t wisp) const {
    return std::binary_search(selection.begin(), selection.end(), wisp);
  }

  /// Why a finished stroke of the current tool is refused (one line, as the main window words
  /// its own refusals: "Edit not added: ..."), or empty to accept it:
  /// sketch strokes by `strokeCheck`, cut and curl edit strokes by editStrokeRefusal.
  QString refusal(CurveType type, bool isCircle, const Stroke& stroke) const {
    const bool isSketch = tool == Tool::Straight || tool == Tool::Curl || tool == Tool::Ponytail;
    if (isSketch) return strokeCheck ? strokeCheck(type, isCircle, stroke) : QString();
    if (tool == Tool::Cut || tool == Tool::CurlEdit) return editStrokeRefusal(stroke);
    return {};
  }

  /// A cut or curl edit stroke runs at least kMinStrokePixels, as a curve stroke does, and a
  /// cut crosses at least one selected master (core's cutPlaneOf and cutStrand on the shown
  /// masters, as the edit will): otherwise the edit would be added only to be skipped.
  QString editStrokeRefusal(const Stroke& stroke) const {
    const QString name = tool == Tool::Cut ? QStringLiteral("cut stroke") : QStringLiteral("curl stroke");
    const double pixels = strokePixelLength(stroke);
    if (pixels < kMinStrokePixels) {
      return QStringLiteral("Edit not added: %1: %2 px long, draw at least %3 px")
          .arg(name)
          .arg(std::round(pixels * 10.0) / 10.0)
          .arg(kMinStrokePixels);
    }
    if (tool != Tool::Cut || !result || !result->masters || selection.empty()) return {};
    const auto plane = cutPlaneOf(stroke);
    if (!plane) return QStringLiteral("Edit not added: %1").arg(QString::fromStdString(plane.error().message));
    const StrandSet& masters = *result->masters;
    for (std::size_t i = 0; i < masters.strandCount(); ++i) {
      if (!isSelected(masters.wisp[i])) continue;
      const std::vector<Eigen::Vector3d> strand(masters.begin(i), masters.begin(i) + masters.size(i));
      if (cutStrand(strand, *plane)) return {};
    }
    return QStringLiteral("Edit not added: cut stroke: crosses no selected master (%1 selected); "
                          "draw across one")
        .arg(selection.size());
  }


  /// Every wisp whose master's root or any node the camera sees inside `lasso` (Qt pixels).
  std::vector<std::int32_t> wispsInside(const std::vector<Eigen::Vector2d>& lasso,
                                        const Camera& cam) const {
    std::vector<std::int32_t> wisps;
    if (!result || !result->masters || lasso.size() < 3) return wisps;
    const StrandSet& masters = *result->masters;
    const Eigen::Vector3d forward = (cam.focalPoint - cam.position).normalized();
    for (std::size_t i = 0; i < masters.strandCount(); ++i) {
      const Eigen::Vector3d* nodes = masters.begin(i);
      for (std::size_t k = 0; k < masters.size(i); ++k) {
        if ((nodes[k] - cam.position).dot(forward) <= 0.0) continue;  // behind the eye
        if (insidePolygon(lasso, projectToPixel(cam, nodes[k]))) {
          wisps.push_back(masters.wisp[i]);
          break;
        }
      }
    }
    std::sort(wisps.begin(), wisps.end());
    wisps.erase(std::unique(wisps.begin(), wisps.end()), wisps.end());
    return wisps;
  }

  /// The master node (root excluded: it never moves) nearest `px` within `kNodeGrabPixels`,
  /// among the selected wisps' masters, or among all when nothing is selected.
  std::optional<Grab> grabAt(const Eigen::Vector2d& px, const Camera& cam) const {
    if (!result || !result->masters) return std::nullopt;
    const StrandSet& masters = *result->masters;
    const Eigen::Vector3d forward = (cam.focalPoint - cam.position).normalized();
    std::optional<Grab> best;
    double bestDistance = kNodeGrabPixels;
    for (std::size_t i = 0; i < masters.strandCount(); ++i) {
      if (!selection.empty() && !isSelected(masters.wisp[i])) continue;
      const Eigen::Vector3d* nodes = masters.begin(i);
      for (std::size_t k = 1; k < masters.size(i); ++k) {
        if ((nodes[k] - cam.position).dot(forward) <= 0.0) continue;
        const double d = (projectToPixel(cam, nodes[k]) - px).norm();
        if (d <= bestDistance) {
          bestDistance = d;
          best = Grab{i, masters.wisp[i], k, nodes[k], Eigen::Vector3d::Zero()};
        }
      }
    }
    return best;
  }

  /// Where the eye ray through `px` meets the plane through `point` facing the camera.
  static Eigen::Vector3d onViewPlane(const Camera& cam, const Eigen::Vector2d& px,
                                     const Eigen::Vector3d& point) {
    const auto [origin, direction] = pixelRay(cam, px);
    const Eigen::Vector3d forward = (cam.focalPoint - cam.position).normalized();
    const double along = direction.dot(forward);
    if (std::abs(along) < 1e-9) return point;
    return origin + direction * ((point - origin).dot(forward) / along);
  }

  /// Shows every selected master as the drag edit the release adds leaves it, with a dot on the
  /// grabbed node: core's previewDrag on the shown masters, the function and inputs the edit
  /// list applies, so what the drag shows is what the hairstyle becomes.
  void showDrag(const Camera& cam) {
    if (!grab || !result || !result->masters) return;
    const StrandSet& masters = *result->masters;
    const WispEdit edit = makeDragEdit(masters, selection, grab->wisp, grab->node, grab->translation);
    dragPreview = previewDrag(masters, edit, result->editContext());
    const StrandSet& moved = dragPreview;
    const Eigen::Vector3d dropped = grab->position + grab->translation;
    std::vector<std::vector<Eigen::Vector2d>> lines(moved.strandCount());
    std::size_t dotLine = moved.strandCount(), dot = 0;
    for (std::size_t s = 0; s < moved.strandCount(); ++s) {
      double nearest = std::numeric_limits<double>::infinity();
      for (std::size_t k = 0; k < moved.size(s); ++k) {
        const Eigen::Vector3d& p = moved.begin(s)[k];
        lines[s].push_back(toDisplay(projectToPixel(cam, p)));
        if (moved.wisp[s] == grab->wisp && (p - dropped).norm() < nearest) {
          nearest = (p - dropped).norm();
          dotLine = s;
          dot = k;
        }
      }
    }
    dragOverlay.showLines(lines, dotLine, dot);
  }

  /// Qt pixel (logical, y down) -> VTK display coordinates (device pixels, y up). Both are
  /// scaled by the actual render window size, so the normalised coordinates match
  /// `hf::pixelRay` for `camera()` whatever the device pixel ratio.
  Eigen::Vector2d toDisplay(const Eigen::Vector2d& px) const {
    const int* size = window->GetSize();
    const double w = std::max(1, owner->width());
    const double h = std::max(1, owner->height());
    return {px.x() / w * size[0], size[1] - px.y() / h * size[1]};
  }

  std::vector<Eigen::Vector2d> toDisplay(const std::vector<Eigen::Vector2d>& pixels) const {
    std::vector<Eigen::Vector2d> display;
    display.reserve(pixels.size());
    for (const auto& px : pixels) display.push_back(toDisplay(px));
    return display;
  }

  double windowDiagonal() const {
    const int* size = window->GetSize();
    return std::max(1.0, std::hypot(static_cast<double>(size[0]), static_cast<double>(size[1])));
  }

  void render() { window->Render(); }

  /// Draws only the sketch layer, over the frame left in the render window's framebuffer by
  /// the last render. While a stroke grows this gives the same picture as a full render at the
  /// cost of a few lines instead of the whole hair (a second or more per frame in software
  /// GL): the scene under the stroke has not changed, and each stroke frame covers the last.
  void renderSketch() {
    vtkRenderer* sceneLayers[] = {scene.renderer(), scene.overlayRenderer()};
    for (vtkRenderer* layer : sceneLayers) layer->DrawOff();
    window->Render();
    for (vtkRenderer* layer : sceneLayers) layer->DrawOn();
  }

  static void onRenderEvent(vtkObject* /*caller*/, unsigned long event, void* clientData,
                            void* /*callData*/) {
    auto* self = static_cast<Impl*>(clientData);
    if (event == vtkCommand::StartEvent) {
      self->renderStart = std::chrono::steady_clock::now();
      return;
    }
    const std::chrono::duration<double, std::milli> elapsed =
        std::chrono::steady_clock::now() - self->renderStart;
    emit self->owner->frameRendered(elapsed.count());
  }
};

HairViewport::HairViewport(QWidget* parent)
    : QVTKOpenGLNativeWidget(parent), impl_(std::make_unique<Impl>()) {
  qRegisterMetaType<hf::FieldProbe>();
  qRegisterMetaType<hf::widgets::StrandReport>();
  auto& impl = *impl_;
  impl.owner = this;
  // No MSAA: Mesa's software GL (Xvfb, CI) draws multisampled framebuffers black under the
  // first layer, and the scene already smooths its edges with FXAA.
  impl.window->SetMultiSamples(0);
  setRenderWindow(impl.window.Get());  // makes a QVTKInteractor for the window
  impl.scene.addToWindow(impl.window);
  impl.style->SetDefaultRenderer(impl.scene.renderer());
  interactor()->SetInteractorStyle(impl.style);
  impl.fieldLayers.attach(impl.scene.renderer(), interactor());
  impl.sketchLayer->SetLayer(2);  // keeps the colour buffer, clears depth
  impl.sketchLayer->InteractiveOff();
  impl.window->SetNumberOfLayers(3);
  impl.window->AddRenderer(impl.sketchLayer);
  impl.strokeOverlay.addTo(impl.sketchLayer);
  impl.circleOverlay.addTo(impl.sketchLayer);
  impl.circleOverlay.setColour(kPendingCircle);
  impl.dragOverlay.addTo(impl.sketchLayer);
  impl.dragOverlay.setColour(HairSceneStyle{}.selection);

  impl.stillTimer.setSingleShot(true);
  QObject::connect(&impl.stillTimer, &QTimer::timeout, this, [this] {
    impl_->scene.setPreview(false);
    renderNow();
  });
  impl.interaction->SetClientData(&impl);
  impl.interaction->SetCallback(&Impl::onInteraction);
  impl.style->AddObserver(vtkCommand::StartInteractionEvent, impl.interaction);
  impl.style->AddObserver(vtkCommand::EndInteractionEvent, impl.interaction);

  impl.renderTimer->SetClientData(&impl);
  impl.renderTimer->SetCallback(&Impl::onRenderEvent);
  impl.startObserver = impl.window->AddObserver(vtkCommand::StartEvent, impl.renderTimer);
  impl.endObserver = impl.window->AddObserver(vtkCommand::EndEvent, impl.renderTimer);
  setFocusPolicy(Qt::StrongFocus);
}

HairViewport::~HairViewport() {
  impl_->window->RemoveObserver(impl_->startObserver);
  impl_->window->RemoveObserver(impl_->endObserver);
}

// === Content

void HairViewport::showResult(std::shared_ptr<const PipelineResult> result,
                              const HairstyleDocument& document) {
  try {
    auto& impl = *impl_;
    impl.dropPending();
    impl.result = std::move(result);
    impl.sampling = document.field.sampling;
    if (!impl.result) {
      impl.scene.setResult(PipelineResult{});
      renderNow();
      return;
    }
    impl.scene.setResult(*impl.result);
    // The selection outlives results while its wisps exist.
    const auto count = impl.wispCount();
    std::vector<std::int32_t> kept;
    for (const std::int32_t wisp : impl.selection) {
      if (wisp >= 0 && static_cast<std::size_t>(wisp) < count) kept.push_back(wisp);
    }
    const bool dropped = kept.size() != impl.selection.size();
    impl.selection = std::move(kept);
    impl.scene.setSelectedWisps(impl.selection);
    if (dropped) emit selectionChanged(impl.selection);
    if (impl.result->field) {
      std::vector<Eigen::Vector3d> roots;
      if (impl.result->regions) roots = impl.result->regions->centres;
      // Constraint arrows take the identity colour of the curve that set them (the curves
      // panel shows the same colour beside each curve).
      std::vector<Eigen::Vector3d> colours;
      const std::size_t curves = impl.result->curves ? impl.result->curves->size() : 0;
      for (std::size_t i = 0; i < curves; ++i) {
        const auto rgb = curveIdentityColor(i);
        colours.emplace_back(rgb[0], rgb[1], rgb[2]);
      }
      // Streamlines grow as the masters do (the samples' collision rule, the run's l and s).
      impl.fieldLayers.setGrowth(impl.result->samples, impl.result->grow);
      impl.fieldLayers.setField(impl.result->field, document.growth.stop, std::move(roots),
                                std::move(colours));
    }
    if (!impl.framed) {
      impl.framed = impl.scene.setView("front").has_value();
    }
    impl.renderPreviewThenStill();
  } catch (const std::exception& error) {
    emit statusMessage(failure("showing the result", error));
  }
}

std::shared_ptr<const PipelineResult> HairViewport::result() const { return impl_->result; }

HairScene& HairViewport::scene() { return impl_->scene; }

FieldLayers& HairViewport::fieldLayers() { return impl_->fieldLayers; }

// === Tools

void HairViewport::setTool(Tool tool) {
  if (tool == impl_->tool) return;
  cancelSketch();
  impl_->tool = tool;
  if (tool == Tool::Navigate) {
    setCursor(defaultCursor());
  } else {
    setCursor(Qt::CrossCursor);
  }
  emit statusMessage(toolHint(tool));
}

Tool HairViewport::tool() const { return impl_->tool; }

void HairViewport::cancelSketch() {
  auto& impl = *impl_;
  const bool had = impl.sketching() || impl.pending;
  impl.pending = false;
  impl.drawing = false;
  impl.points.clear();
  impl.circle.reset();
  impl.grab.reset();
  impl.strokeOverlay.hide();
  impl.circleOverlay.hide();
  impl.dragOverlay.hide();
  if (had) renderNow();
}

bool HairViewport::sketching() const { return impl_->sketching(); }

const StrandSet& HairViewport::dragPreview() const {
  static const StrandSet kNone;
  return impl_->grab ? impl_->dragPreview : kNone;
}

void HairViewport::clearPendingStroke() {
  if (impl_->dropPending()) renderNow();
}

bool HairViewport::strokePending() const { return impl_->pending; }

bool HairViewport::ponytailPending() const { return impl_->circle.has_value(); }

void HairViewport::setStrokeCheck(StrokeCheck check) { impl_->strokeCheck = std::move(check); }

// === View state

void HairViewport::setStrandColoring(StrandColoring coloring) {
  impl_->scene.setStrandColoring(coloring);
  renderNow();
}

StrandColoring HairViewport::strandColoring() const { return impl_->scene.strandColoring(); }

void HairViewport::highlightCurve(int index) {
  // A frame of 10,000 strands costs hundreds of milliseconds in software GL: skip no-ops.
  if (impl_->scene.highlightedCurve() == std::max(-1, index)) return;
  impl_->scene.highlightCurve(index);
  renderNow();
}

void HairViewport::setCurveHidden(int index, bool hidden) {
  if (impl_->scene.curveHidden(index) == hidden) return;
  impl_->scene.setCurveHidden(index, hidden);
  renderNow();
}

// === Selection

void HairViewport::setSelection(std::vector<std::int32_t> wisps) {
  auto& impl = *impl_;
  const auto count = impl.wispCount();
  std::erase_if(wisps, [&](std::int32_t wisp) {
    return wisp < 0 || (impl.result && static_cast<std::size_t>(wisp) >= count);
  });
  std::sort(wisps.begin(), wisps.end());
  wisps.erase(std::unique(wisps.begin(), wisps.end()), wisps.end());
  if (wisps == impl.selection) return;
  impl.selection = std::move(wisps);
  impl.scene.setSelectedWisps(impl.selection);
  renderNow();
  emit selectionChanged(impl.selection);
}

const std::vector<std::int32_t>& HairViewport::selection() const { return impl_->selection; }

// === Camera and frames

void HairViewport::setView(const QString& view) {
  if (impl_->circle) cancelSketch();
  if (auto framed = impl_->scene.setView(view.toStdString()); !framed) {
    emit statusMessage(QString::fromStdString(framed.error().message));
    return;
  }
  renderNow();
}

void HairViewport::resetCamera() {
  if (impl_->circle) cancelSketch();
  impl_->scene.resetCamera();
  renderNow();
}

Camera HairViewport::camera() const {
  vtkCamera* vtk = impl_->scene.renderer()->GetActiveCamera();
  Camera camera;
  camera.position = toVector(vtk->GetPosition());
  camera.focalPoint = toVector(vtk->GetFocalPoint());
  camera.viewUp = toVector(vtk->GetViewUp());
  camera.viewAngle = vtk->GetViewAngle();
  camera.width = std::max(1, width());
  camera.height = std::max(1, height());
  return camera;
}

QImage HairViewport::grabFrame() {
  renderNow();
  return grabFramebuffer();
}

void HairViewport::renderNow() { impl_->render(); }

void HairViewport::renderStill() {
  impl_->stillTimer.stop();
  impl_->scene.setPreview(false);
  impl_->render();
}

bool HairViewport::stillPending() const { return impl_->stillTimer.isActive(); }

// === Probe and pick

FieldProbe HairViewport::probeAt(const QPoint& px) const {
  const auto& impl = *impl_;
  const Camera cam = camera();
  const Eigen::Vector2d pixel(px.x(), px.y());
  Eigen::Vector3d point;

  vtkRenderer* renderer = impl.scene.renderer();
  renderer->ResetCameraClippingRange();
  auto picker = vtkSmartPointer<vtkCellPicker>::New();
  picker->SetTolerance(kProbePickPixels / impl.windowDiagonal());
  const Eigen::Vector2d display = impl.toDisplay(pixel);
  if (picker->Pick(display.x(), display.y(), 0.0, renderer) != 0) {
    point = toVector(picker->GetPickPosition());
  } else {
    // Nothing drawn there: the point of the eye ray on the plane through the focal point
    // facing the camera.
    const auto [origin, direction] = pixelRay(cam, pixel);
    const Eigen::Vector3d forward = (cam.focalPoint - cam.position).normalized();
    const double depth = (cam.focalPoint - cam.position).dot(forward);
    point = origin + direction * (depth / direction.dot(forward));
  }
  if (impl.result && impl.result->field) {
    return probeField(*impl.result->field, point, impl.sampling);
  }
  FieldProbe probe;
  probe.position = point;
  return probe;
}

std::optional<StrandReport> HairViewport::pickAt(const QPoint& px) const {
  const auto& impl = *impl_;
  if (!impl.result) return std::nullopt;
  vtkActor* masters = impl.scene.mastersActor();
  vtkActor* members = impl.scene.membersActor();
  auto picker = vtkSmartPointer<vtkCellPicker>::New();
  picker->PickFromListOn();
  if (masters != nullptr) picker->AddPickList(masters);
  if (members != nullptr) picker->AddPickList(members);
  if (picker->GetPickList()->GetNumberOfItems() == 0) return std::nullopt;
  picker->SetTolerance(kStrandPickPixels / impl.windowDiagonal());

  vtkRenderer* renderer = impl.scene.renderer();
  renderer->ResetCameraClippingRange();
  const Eigen::Vector2d display = impl.toDisplay(Eigen::Vector2d(px.x(), px.y()));
  if (picker->Pick(display.x(), display.y(), 0.0, renderer) == 0) return std::nullopt;
  vtkDataSet* picked = picker->GetDataSet();
  const vtkIdType cell = picker->GetCellId();
  auto* strandIds =
      picked != nullptr ? vtkIntArray::SafeDownCast(picked->GetCellData()->GetArray("strand"))
                        : nullptr;
  if (strandIds == nullptr || cell < 0 || cell >= strandIds->GetNumberOfTuples()) {
    return std::nullopt;
  }
  const bool isMaster = picker->GetActor() == masters;
  const StrandSet* set = isMaster ? impl.result->masters.get() : impl.result->members.get();
  const int local = strandIds->GetValue(cell);
  if (set == nullptr || local < 0 || static_cast<std::size_t>(local) >= set->strandCount()) {
    return std::nullopt;
  }
  const auto i = static_cast<std::size_t>(local);
  StrandReport report;
  const std::size_t masterCount = impl.result->masters ? impl.result->masters->strandCount() : 0;
  report.strand = isMaster ? i : masterCount + i;
  report.wisp = set->wisp[i];
  report.master = set->master[i] != 0;
  report.nodes = set->size(i);
  report.stop = set->stop[i];
  return report;
}

// === Events

bool HairViewport::event(QEvent* event) {
  bool keepFromVtk = false;
  switch (event->type()) {
    case QEvent::KeyPress:
    case QEvent::KeyRelease:
      keepFromVtk = true;
      break;
    case QEvent::MouseButtonPress:
    case QEvent::MouseButtonRelease:
    case QEvent::MouseButtonDblClick:
    case QEvent::MouseMove: {
      const auto* mouse = static_cast<const QMouseEvent*>(event);
      keepFromVtk = impl_->sketching() ||
                    (impl_->tool != Tool::Navigate && (mouse->button() == Qt::LeftButton ||
                                                       (mouse->buttons() & Qt::LeftButton)));
      break;
    }
    case QEvent::Wheel:
      keepFromVtk = impl_->sketching();
      break;
    default:
      break;
  }
  // QOpenGLWidget::event still dispatches to the handlers below; only VTK's adapter is skipped.
  return keepFromVtk ? QOpenGLWidget::event(event) : QVTKOpenGLNativeWidget::event(event);
}

void HairViewport::mousePressEvent(QMouseEvent* event) {
  auto& impl = *impl_;
  if (event->button() != Qt::LeftButton || impl.tool == Tool::Navigate) {
    QVTKOpenGLNativeWidget::mousePressEvent(event);
    return;
  }
  event->accept();
  try {
    const Eigen::Vector2d px(event->localPos().x(), event->localPos().y());
    if (needsSelection(impl.tool) && impl.selection.empty()) {
      emit statusMessage(QStringLiteral("Select wisps first (Pick or Lasso)"));
      return;
    }
    switch (impl.tool) {
      case Tool::Straight:
      case Tool::Ponytail:
      case Tool::Curl:
      case Tool::Lasso:
      case Tool::Cut:
      case Tool::CurlEdit:
      case Tool::Regenerate: {
        impl.drawing = true;
        impl.pending = false;  // the overlay now draws the new stroke
        impl.points = {px};
        impl.strokeOverlay.setColour(strokeColour(impl.tool, HairSceneStyle{}));
        impl.strokeOverlay.show(impl.toDisplay(impl.points), impl.tool == Tool::Lasso);
        impl.renderSketch();
        // A straight, curl or tail stroke is unprojected from its first sample's scalp hit.
        const bool needsScalp = impl.tool == Tool::Straight || impl.tool == Tool::Curl ||
                                impl.tool == Tool::Regenerate ||
                                (impl.tool == Tool::Ponytail && impl.circle.has_value());
        if (needsScalp && impl.result && impl.result->head) {
          const auto [origin, direction] = pixelRay(camera(), px);
          if (!impl.result->head->scalpRayHit(origin, direction)) {
            emit statusMessage(QStringLiteral("Start the stroke on the scalp"));
          }
        }
        break;
      }
      case Tool::Probe:
        if (stillPending()) renderStill();  // picks what the full frame shows
        emit probed(probeAt(event->pos()));
        break;
      case Tool::Pick: {
        if (stillPending()) renderStill();
        const Combine how = combineFor(event->modifiers(), Combine::Toggle);
        if (const auto report = pickAt(event->pos())) {
          if (report->wisp >= 0) setSelection(combined(impl.selection, {report->wisp}, how));
          emit strandPicked(*report);
        } else {
          if (how == Combine::Replace) setSelection({});
          emit statusMessage(QStringLiteral("No strand under the pointer"));
        }
        break;
      }
      case Tool::Drag: {
        const Camera cam = camera();
        impl.grab = impl.grabAt(px, cam);
        if (!impl.grab) {
          emit statusMessage(
              impl.selection.empty()
                  ? QStringLiteral("No master node under the pointer")
                  : QStringLiteral("No node of a selected master under the pointer"));
          break;
        }
        if (impl.selection.empty()) setSelection({impl.grab->wisp});
        impl.showDrag(cam);
        impl.renderSketch();
        break;
      }
      case Tool::Navigate:
        break;
    }
  } catch (const std::exception& error) {
    emit statusMessage(failure("the tool", error));
  }
}

void HairViewport::mouseMoveEvent(QMouseEvent* event) {
  auto& impl = *impl_;
  try {
    if (impl.drawing) {
      event->accept();
      const Eigen::Vector2d px(event->localPos().x(), event->localPos().y());
      if (impl.points.empty() || impl.points.back() != px) {
        impl.points.push_back(px);
        impl.strokeOverlay.show(impl.toDisplay(impl.points), impl.tool == Tool::Lasso);
        impl.renderSketch();
      }
      return;
    }
    if (impl.grab) {
      event->accept();
      const Camera cam = camera();
      const Eigen::Vector2d px(event->localPos().x(), event->localPos().y());
      impl.grab->translation = Impl::onViewPlane(cam, px, impl.grab->position) -
                               impl.grab->position;
      impl.showDrag(cam);
      impl.renderSketch();
      return;
    }
    if (impl.tool == Tool::Probe && (event->buttons() & Qt::LeftButton)) {
      event->accept();
      emit probed(probeAt(event->pos()));
      return;
    }
  } catch (const std::exception& error) {
    emit statusMessage(failure("the tool", error));
    return;
  }
  QVTKOpenGLNativeWidget::mouseMoveEvent(event);
}

void HairViewport::mouseReleaseEvent(QMouseEvent* event) {
  auto& impl = *impl_;
  if (event->button() == Qt::LeftButton && impl.grab) {
    event->accept();
    releaseGrab(event);
    return;
  }
  if (event->button() != Qt::LeftButton || !impl.drawing) {
    if (impl.tool != Tool::Navigate && event->button() == Qt::LeftButton) {
      event->accept();
    } else {
      QVTKOpenGLNativeWidget::mouseReleaseEvent(event);
    }
    return;
  }
  event->accept();
  try {
    finishStroke(event);
  } catch (const std::exception& error) {
    emit statusMessage(failure("the stroke", error));
  }
}

void HairViewport::releaseGrab(QMouseEvent* event) {
  auto& impl = *impl_;
  try {
    const Camera cam = camera();
    const Eigen::Vector2d px(event->localPos().x(), event->localPos().y());
    Impl::Grab grab = *impl.grab;
    grab.translation = Impl::onViewPlane(cam, px, grab.position) - grab.position;
    impl.grab.reset();
    impl.dragOverlay.hide();
    renderNow();
    if (!(grab.translation.norm() > 0.0)) {
      emit statusMessage(QStringLiteral("Drag ignored: move the node"));
      return;
    }
    emit dragFinished(grab.wisp, static_cast<std::int32_t>(grab.node), grab.translation);
  } catch (const std::exception& error) {
    emit statusMessage(failure("the drag", error));
  }
}

void HairViewport::finishStroke(QMouseEvent* event) {
  auto& impl = *impl_;
  const Eigen::Vector2d px(event->localPos().x(), event->localPos().y());
  if (impl.points.empty() || impl.points.back() != px) impl.points.push_back(px);
  impl.drawing = false;
  Stroke stroke{camera(), std::move(impl.points)};
  impl.points.clear();

  const bool isCircle = impl.tool == Tool::Ponytail && !impl.circle;
  const bool isLasso = impl.tool == Tool::Lasso;
  const std::size_t needed = isCircle || isLasso ? 3 : 2;
  if (stroke.points.size() < needed) {
    impl.strokeOverlay.hide();
    renderNow();
    emit statusMessage(isCircle  ? QStringLiteral("Circle ignored: draw at least three points")
                       : isLasso ? QStringLiteral("Lasso ignored: draw around the wisps")
                                 : QStringLiteral("Stroke ignored: drag to draw it"));
    return;
  }
  if (isLasso) {
    const auto inside = impl.wispsInside(stroke.points, stroke.camera);
    impl.strokeOverlay.hide();
    renderNow();
    setSelection(combined(impl.selection, inside, combineFor(event->modifiers(), Combine::Remove)));
    emit statusMessage(QStringLiteral("%1 wisps selected").arg(impl.selection.size()));
    return;
  }
  const CurveType type = impl.tool == Tool::Curl       ? CurveType::Curl
                         : impl.tool == Tool::Ponytail ? CurveType::Ponytail
                                                       : CurveType::Straight;
  // Checked now, where it was drawn: a refused circle is not kept waiting for its tail.
  if (const QString refusal = impl.refusal(type, isCircle, stroke); !refusal.isEmpty()) {
    impl.strokeOverlay.hide();
    renderNow();
    emit strokeRefused(refusal);
    return;
  }
  if (isCircle) {
    impl.strokeOverlay.hide();
    impl.circleOverlay.show(impl.toDisplay(stroke.points), true);
    impl.circle = std::move(stroke);
    renderNow();
    emit statusMessage(QStringLiteral("Ponytail: now draw the tail from the scalp"));
    return;
  }
  // The stroke stays drawn until its result is shown (showResult) or refused
  // (clearPendingStroke); meanwhile the work runs and no frame is spent erasing it.
  impl.holdPending();
  emitStroke(type, stroke);
}

void HairViewport::emitStroke(CurveType type, const Stroke& stroke) {
  auto& impl = *impl_;
  if (impl.tool == Tool::Cut || impl.tool == Tool::CurlEdit) {
    emit editStrokeDrawn(impl.tool == Tool::Cut ? EditType::Cut : EditType::Curl, stroke);
    return;
  }
  if (impl.tool == Tool::Regenerate) {
    emit regenerateStrokeDrawn(stroke);
    return;
  }
  std::optional<Stroke> circle;
  if (impl.tool == Tool::Ponytail) {
    circle = std::move(impl.circle);
    impl.circle.reset();
  }
  // Last, with the viewport's state settled: the receiver may show a new result at once.
  emit strokeDrawn(type, stroke, circle);
}

void HairViewport::keyPressEvent(QKeyEvent* event) {
  if (event->key() == Qt::Key_Escape && impl_->sketching()) {
    cancelSketch();
    event->accept();
    emit statusMessage(QStringLiteral("Sketch cancelled"));
    return;
  }
  QVTKOpenGLNativeWidget::keyPressEvent(event);
}

}  // namespace hf::widgets
