// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QVTKOpenGLNativeWidget.h>

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "hf/document/hairstyle_document.h"
#include "hf/field/vector_field.h"
#include "hf/pipeline.h"
#include "hf/widgets/field_layers.h"
#include "hf/widgets/hair_scene.h"

namespace hf::widgets {

// === Tools and reports

/// \brief What a left-button drag in the viewport does.
enum class Tool {
  Navigate,  ///< trackball camera
  Straight,  ///< sketch a straight curve (§2.1.1)
  Ponytail,  ///< sketch the circle on the scalp, then the tail (§2.1.2)
  Curl,      ///< sketch a curl curve (§2.1.3)
  Probe,     ///< click to read the field
  Pick,      ///< click a strand to inspect it and select its wisp (Shift adds, Ctrl toggles)
  Lasso,     ///< drag a free-form lasso to select wisps (Shift adds, Ctrl removes)
  Cut,       ///< draw a cutting stroke across the selected wisps (§2.2.1)
  CurlEdit,  ///< draw a wavy stroke to curl the selected wisps (§2.2.2)
  Drag,      ///< drag a node of a selected master (§2.2.3)
  Regenerate,  ///< draw a straight stroke from the scalp to regrow the selected wisps (§2.2.4)
};

// `StrandColoring` (how strands are coloured) is declared in hair_scene.h.

/// \brief A clicked strand.
struct StrandReport {
  std::size_t strand = 0;  ///< index in `PipelineResult::allStrands()` (masters first)
  std::int32_t wisp = -1;  ///< its wisp (scalp region)
  bool master = false;     ///< whether it is its wisp's master strand
  std::size_t nodes = 0;   ///< node count, root included
  StopReason stop = StopReason::WeakField;  ///< why it stopped growing
};

// === Viewport

/// \brief The main 3D view: a QVTKOpenGLNativeWidget showing a `HairScene` and the
/// `FieldLayers`, with a trackball camera, standard views, sketch tools drawn as a 2D overlay
/// while the pointer moves, and probe/pick tools. It never changes the document: finished
/// strokes and clicks are emitted as signals for the application to turn into commands.
class HairViewport : public QVTKOpenGLNativeWidget {
  Q_OBJECT

 public:
  /// \brief An empty view with the Navigate tool; it owns its render window, scene and field
  /// layers.
  explicit HairViewport(QWidget* parent = nullptr);
  ~HairViewport() override;

  // === Content

  /// \brief Shows a pipeline result (kept alive by the viewport) and re-renders (a preview at
  /// once, the full frame from the event loop; see `renderStill`): the scene, and
  /// the field layers with the document's growth stop, the master roots as streamline seeds and
  /// one colour per curve. The document's field sampling is used by the probe. Frames the front
  /// view the first time; later results keep the camera.
  void showResult(std::shared_ptr<const PipelineResult> result, const HairstyleDocument& document);
  /// \brief The result on screen, or null.
  std::shared_ptr<const PipelineResult> result() const;

  /// \brief The scene (layers, colouring, curves); call `renderNow` after changing it.
  HairScene& scene();
  /// \brief The field layers; call `renderNow` after changing them.
  FieldLayers& fieldLayers();

  // === Tools

  /// \brief Switches the left-button tool; cancels a half-drawn stroke or ponytail.
  void setTool(Tool tool);
  /// \brief The current left-button tool.
  Tool tool() const;
  /// \brief Drops the stroke being drawn and a ponytail's pending circle, if any.
  void cancelSketch();
  /// \brief Erases a finished stroke still shown while its result is computed (a stroke stays
  /// on screen, paler, from its release until `showResult` or this); call it when the stroke
  /// was refused or its run failed or was cancelled.
  void clearPendingStroke();
  /// \brief Whether a finished stroke is still shown, waiting for its result.
  bool strokePending() const;
  /// \brief Whether a sketch is under way: a stroke being drawn, or a ponytail circle waiting
  /// for its tail. The camera does not move meanwhile.
  bool sketching() const;
  /// \brief Whether a ponytail circle has been drawn and the tail is awaited.
  bool ponytailPending() const;
  /// \brief Why a finished sketch stroke is refused, or an empty string to accept it. `circle`
  /// is true for a ponytail's circle (type Ponytail), false for a curve stroke or a tail.
  using StrokeCheck =
      std::function<QString(hf::CurveType type, bool circle, const hf::Stroke& stroke)>;
  /// \brief Checks every finished straight, curl, circle and tail stroke before it is used:
  /// a refused stroke is erased and reported with `strokeRefused` instead of `strokeDrawn`
  /// (a refused circle asks for the circle again; a refused tail keeps the circle and asks for
  /// the tail again). No check (the default) accepts every stroke.
  void setStrokeCheck(StrokeCheck check);
  /// \brief While the Drag tool holds a node: every selected master as the drag the release
  /// adds leaves it (hf::previewDrag on the shown masters), as drawn; empty otherwise.
  const StrandSet& dragPreview() const;

  // === View state (never the document)

  /// \brief Colours the strands (see `HairScene::setStrandColoring`) and re-renders.
  void setStrandColoring(StrandColoring coloring);
  /// \brief The strand colouring in use.
  StrandColoring strandColoring() const;
  /// \brief Highlights curve `index` of the result's curves (-1: none).
  void highlightCurve(int index);
  /// \brief Hides or shows curve `index` in the view (view state only).
  void setCurveHidden(int index, bool hidden);

  // === Selection (view state, never the document)

  /// \brief Replaces the selected wisps with `wisps` (sorted, duplicates and ids without a
  /// wisp in the shown result dropped), highlights them and re-renders; emits
  /// `selectionChanged` when the selection changed.
  void setSelection(std::vector<std::int32_t> wisps);
  /// \brief The selected wisps, sorted ascending. Kept by `showResult` for the wisps that still
  /// exist.
  const std::vector<std::int32_t>& selection() const;

  // === Camera and frames

  /// \brief "front", "side", "back" or "top" (see `HairScene::setView`); other names only emit
  /// `statusMessage`. Cancels a pending ponytail circle, whose drawing would no longer match.
  void setView(const QString& view);
  /// \brief Frames everything from the current direction; cancels a pending ponytail circle.
  void resetCamera();
  /// \brief The current camera as the document stores it: VTK's position, focal point, view up
  /// and vertical view angle, with this viewport's size in logical (device-independent) pixels,
  /// the unit of the strokes it emits. `hf::pixelRay(camera(), px)` is the eye ray VTK sees
  /// through `px`.
  Camera camera() const;
  /// \brief The rendered frame as an image (for Save Screenshot and tests).
  QImage grabFrame();
  /// \brief Renders now (the whole scene, or its preview while the camera moves or a new
  /// result's full frame is pending); emits `frameRendered`.
  void renderNow();
  /// \brief Renders the full frame now, ending a preview (see `HairScene::setPreview`). A new
  /// result is drawn as a preview first and in full right after, once the event loop has shown
  /// the preview; camera motion is drawn as previews, and in full once the camera has been
  /// still for 150 ms.
  void renderStill();
  /// \brief Whether a preview is on screen and its full frame is still to come.
  bool stillPending() const;

  // === Probe and pick

  /// \brief The probe at display pixel `px` (Qt coordinates, y down): the picked surface point
  /// (slice plane, head or strand), else the point on the plane through the focal point.
  FieldProbe probeAt(const QPoint& px) const;
  /// \brief The strand (master tube or member line) drawn at display pixel `px` (Qt
  /// coordinates, y down), or nullopt when none is within a few pixels. Hidden layers are not
  /// picked.
  std::optional<StrandReport> pickAt(const QPoint& px) const;

 signals:
  /// \brief A finished stroke of the current sketch tool, in pixels from the top-left corner.
  /// A ponytail emits once with both parts: `circle` is the circle stroke, `stroke` the tail.
  void strokeDrawn(hf::CurveType type, const hf::Stroke& stroke,
                   const std::optional<hf::Stroke>& circle);
  /// \brief A finished stroke refused where it was drawn, with its one-line reason: a sketch
  /// stroke the stroke check refused, or a cut or curl edit stroke shorter than
  /// hf::kMinStrokePixels, or a cut that crosses none of the selected masters.
  void strokeRefused(const QString& message);
  /// \brief The Probe tool's reading where the user clicked (and dragged).
  void probed(const hf::FieldProbe& probe);
  /// \brief The strand the Pick tool's click hit.
  void strandPicked(const hf::widgets::StrandReport& report);
  /// \brief A finished stroke of the Cut (`EditType::Cut`) or CurlEdit (`EditType::Curl`)
  /// tool, with the camera it was drawn with; the selection is the wisps to edit. Refused
  /// strokes (see `strokeRefused`) are not emitted.
  void editStrokeDrawn(hf::EditType type, const hf::Stroke& stroke);
  /// \brief A finished stroke of the Regenerate tool (meant to start on the scalp), for a new
  /// straight curve that regrows the selected wisps.
  void regenerateStrokeDrawn(const hf::Stroke& stroke);
  /// \brief The Drag tool released node `node` of wisp `wisp`'s master, moved by
  /// `translation` (metres, head space, in the plane through the node facing the camera).
  void dragFinished(std::int32_t wisp, std::int32_t node, const Eigen::Vector3d& translation);
  /// \brief The selected wisps changed (sorted ascending).
  void selectionChanged(const std::vector<std::int32_t>& wisps);
  /// \brief A hint or a failure for the status bar ("now draw the tail", "no strand here").
  void statusMessage(const QString& message);
  /// \brief After every render of the window (ours, the trackball's and Qt's repaints), with
  /// its duration in milliseconds (steady clock, StartEvent to EndEvent). Emitted from inside
  /// the render: a receiver must not render again synchronously.
  void frameRendered(double milliseconds);

 protected:
  /// \brief Keeps VTK's interactor (the trackball camera) away from left-button events of the
  /// sketch, probe and pick tools, from every mouse event while sketching, and from keys (VTK's
  /// single-letter shortcuts would toggle wireframe or stereo).
  bool event(QEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  /// \brief Esc cancels the sketch.
  void keyPressEvent(QKeyEvent* event) override;

 private:
  /// The Drag tool's release: the drag it adds, or why none.
  void releaseGrab(QMouseEvent* event);
  /// The release that ends a drawn stroke: a lasso selects, a refused stroke is reported, a
  /// circle waits for its tail, any other stroke is emitted (emitStroke).
  void finishStroke(QMouseEvent* event);
  /// Emits an accepted stroke as the signal of the current tool.
  void emitStroke(hf::CurveType type, const hf::Stroke& stroke);

  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hf::widgets

Q_DECLARE_METATYPE(hf::FieldProbe)
Q_DECLARE_METATYPE(hf::widgets::StrandReport)
