// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "hf/expected.h"
#include "hf/geometry/mesh.h"
#include "hf/pipeline.h"
#include "hf/strands/strand_set.h"

class vtkActor;
class vtkRenderWindow;
class vtkRenderer;

namespace hf::widgets {

// === Options

/// \brief Colours (RGB in [0, 1]) and sizes of a hair scene. Sizes in head space are
/// metres; line widths are pixels.
struct HairSceneStyle {
  std::array<double, 3> backgroundTop{1.0, 1.0, 1.0};
  std::array<double, 3> backgroundBottom{0.80, 0.82, 0.85};
  std::array<double, 3> skin{0.86, 0.76, 0.69};
  std::array<double, 3> scalp{0.74, 0.62, 0.55};
  std::array<double, 3> hair{0.30, 0.16, 0.08};    ///< dark brown with an auburn cast
  std::array<double, 3> master{0.50, 0.27, 0.12};  ///< master strands, a lighter auburn
  std::array<double, 3> straightCurve{0.0, 0.80, 1.0};
  std::array<double, 3> ponytailCurve{1.0, 0.10, 0.80};
  std::array<double, 3> curlCurve{1.0, 0.85, 0.0};
  std::array<double, 3> selection{0.35, 1.0, 0.20};  ///< selected wisps: a vivid lime
  double selectionTint = 0.6;        ///< selected members: this far towards `selection`
  double unselectedDim = 0.7;        ///< other members' brightness while a selection exists
  double selectedTubeRadius = 0.0013;  ///< selected masters' tubes, metres
  double hairVariation = 0.18;       ///< per-wisp brightness spread, fraction of the hair colour
  double rootShade = 0.6;            ///< brightness at the root relative to the tip, in (0, 1]
  double memberLineWidth = 1.4;      ///< pixels
  double masterTubeRadius = 0.0006;  ///< metres
  double curveTubeRadius = 0.0016;   ///< metres
  double wavyTubeRadius = 0.0008;    ///< curl curves' wavy line, metres
  double tieSphereRadius = 0.003;    ///< ponytail tie point marker, metres
  double curveGhostOpacity = 0.45;   ///< curves seen through hair (not the head), in [0, 1]
  std::array<double, 3> reference{0.56, 0.57, 0.60};  ///< reference strands: a neutral grey
  double referenceLineWidth = 1.0;   ///< pixels
  double referenceOpacity = 0.7;     ///< in [0, 1]
  /// Draw a legend for `StrandColoring::StopReason` (reasons with their strand counts) and a
  /// colour bar for `StrandColoring::Parameter`, bottom left in the overlay.
  bool strandLegend = true;
};

/// \brief The groups of actors a `HairScene` can show or hide.
enum class Layer {
  Head,
  Scalp,
  Masters,
  Members,
  Curves,
  Regions,  ///< the scalp coloured by wisp region (nearest master root); starts hidden
  Reference,  ///< reference strands read from a file (`setReferenceStrands`), thin and grey
};
inline constexpr int kLayerCount = 7;

/// \brief How strands (masters and members) are coloured.
enum class StrandColoring {
  Wisp,            ///< natural hair: per-wisp tint of the hair colour, masters a lighter auburn
  StopReason,      ///< categorical, `stopReasonColor` per `StopReason`
  Parameter,       ///< colour map (viridis) of s = k / (n - 1), 0 at the root
  WispFalseColor,  ///< categorical, `categoricalColor(wisp)`: the same colour as its scalp region
};

// === Palettes

/// \brief The fixed colour (RGB in [0, 1]) of a stop reason, for strands and their legend.
std::array<double, 3> stopReasonColor(StopReason reason);
/// \brief A categorical colour (RGB in [0, 1]) for wisps and their scalp regions: hues stepped
/// by the golden angle with three lightness levels, so consecutive indices differ clearly.
std::array<double, 3> categoricalColor(std::size_t index);
/// \brief The identity colour (RGB in [0, 1]) of hairstyle curve `index`: the colour of the
/// constraint arrows it sets and of its swatch in the curves panel. Ten well-separated hues
/// (Tableau 10), repeating; distinct from the curves' type colours, which mark what they are.
std::array<double, 3> curveIdentityColor(std::size_t index);
/// \brief The colour map of `StrandColoring::Parameter` (viridis) at `t` in [0, 1].
std::array<double, 3> parameterColor(double t);

// === Scene

/// \brief Owns a vtkRenderer and the actors that draw one `PipelineResult`: the head (smooth
/// skin), the scalp (a darker tint over it), master strands as tubes, member strands as lit
/// lines with a per-wisp tint (or coloured by `StrandColoring`), the hairstyle curves as bright
/// tubes (straight cyan, ponytail magenta with its circle and tie point, curl yellow with its
/// thinner wavy line), and, when `Layer::Regions` is shown, the scalp coloured by wisp region.
///
/// Curves are also drawn faintly in an overlay renderer, so they show through the hair that
/// grows along them (a depth-only copy of the head there still hides the ones behind it); use
/// `addToWindow` to put both renderers in a window.
///
/// The scene owns no window and does no file I/O, so offscreen rendering and the GUI viewport
/// share it. It sets its own lights and background. Touch it on the GUI thread only.
class HairScene {
 public:
  /// \brief An empty scene with `style`.
  explicit HairScene(const HairSceneStyle& style = {});
  ~HairScene();
  HairScene(const HairScene&) = delete;
  HairScene& operator=(const HairScene&) = delete;

  /// \brief Replaces every actor with ones built from `result` (missing members are skipped).
  /// Keeps the layer visibilities and the camera; call `setView` to reframe.
  void setResult(const PipelineResult& result);

  /// \brief Adds the scene's two renderers to `window`: the main one on layer 0 and the
  /// overlay on layer 1 (raising the window's layer count to 2 if needed).
  void addToWindow(vtkRenderWindow* window);

  /// \brief The main renderer: head, strands and curves, its background and lights.
  vtkRenderer* renderer() const noexcept;
  /// \brief The overlay renderer (layer 1, sharing the main camera): faint copies of the
  /// curves drawn over the hair, so the parts of a curve inside it still show.
  vtkRenderer* overlayRenderer() const noexcept;

  /// \brief Points the camera along a named axis and frames the head and hair with a small
  /// margin: "front" (from +Z looking at -Z), "side" (from +X), "back" (from -Z) or "top" (from
  /// +Y, view up -Z). Uses the renderer's viewport aspect when it is in a window, else 4:3.
  /// \returns ErrorCode::BadParameter for any other name.
  Expected<void> setView(const std::string& view);

  /// \brief Opacity of the head, scalp and regions, in [0, 1] (kept across results); below 1 the
  /// curves behind the head show through.
  void setHeadOpacity(double opacity);
  double headOpacity() const;

  /// \brief Shows or hides one layer; takes effect on the next render.
  void setLayerVisible(Layer layer, bool visible);
  /// \brief Whether `layer` is shown.
  bool layerVisible(Layer layer) const;

  /// \brief Frames the head and hair like `setView`, looking along the current view direction
  /// with the current view up.
  void resetCamera();
  /// \brief Keeps the view direction and frames the master of `wisp` (with at least 6 cm
  /// around it), for looking at one wisp closely.
  /// \returns an error (ErrorCode::BadParameter) when the shown result has no such wisp.
  Expected<void> frameWisp(std::int32_t wisp);

  /// \brief Colours masters and members by `coloring`; kept across `setResult`.
  void setStrandColoring(StrandColoring coloring);
  /// \brief The strand colouring in use (`Wisp` at first).
  StrandColoring strandColoring() const;

  /// \brief Draws curve `index` of the result's curves thicker and brighter, and more opaque
  /// through the hair; -1 (or any index without a curve) highlights none. Kept by index
  /// across `setResult`.
  void highlightCurve(int index);
  /// \brief The highlighted curve index, or -1.
  int highlightedCurve() const;
  /// \brief Hides or shows curve `index` (all its pieces and their see-through copies), on top
  /// of the Curves layer's visibility. Kept by index across `setResult`.
  void setCurveHidden(int index, bool hidden);
  /// \brief Whether curve `index` was hidden by `setCurveHidden`.
  bool curveHidden(int index) const;
  /// \brief The actors drawing curve `index` (tail, circle, tie point, wavy line, ...), empty
  /// when there is no such curve.
  std::vector<vtkActor*> curveActors(int index) const;

  /// \brief Highlights the wisps `wisps` (ids without a wisp are ignored): their masters are
  /// drawn again as thicker tubes in `HairSceneStyle::selection`, also faintly through the hair
  /// in the overlay, and, in `StrandColoring::Wisp`, their members are tinted towards it while
  /// the other members are dimmed. Empty: no highlight. Kept across `setResult`; the highlight
  /// follows the Masters and Members layers' visibility.
  void setSelectedWisps(const std::vector<std::int32_t>& wisps);
  /// \brief The highlighted wisps, sorted and without duplicates.
  const std::vector<std::int32_t>& selectedWisps() const;
  /// \brief The selected masters' tubes (null when no master is selected); cell array
  /// `strand` names the master index.
  vtkActor* selectedMastersActor() const;

  /// \brief The master tubes' actor (null without masters). Its input carries the cell array
  /// `strand`: the picked cell's master index.
  vtkActor* mastersActor() const;
  /// \brief The member lines' actor (null without members); cell array `strand` as above, the
  /// member index.
  vtkActor* membersActor() const;

  /// \brief A preview draws one member strand in four, 1.8 times as wide (so the hair covers
  /// about the same area), and skips the anti-aliasing pass: the
  /// level of detail a viewport shows while the camera moves or a new result has just
  /// arrived, then replaces with a full frame (as ParaView does). Off by default; it persists
  /// across `setResult`.
  void setPreview(bool preview);
  /// \brief Whether the scene draws its preview.
  bool preview() const;
  /// \brief The preview's member lines (null without members): every fourth member.
  vtkActor* membersPreviewActor() const;

  // === Reference strands (issue 11 §4)

  /// \brief Draws `strands` (head space, metres) as thin grey lines in `Layer::Reference`,
  /// beside the grown hair; kept across `setResult`. Null or empty removes them. Not pickable.
  void setReferenceStrands(std::shared_ptr<const StrandSet> strands);
  /// \brief The reference strands drawn, or null.
  std::shared_ptr<const StrandSet> referenceStrands() const;
  /// \brief The reference lines' actor (null without reference strands).
  vtkActor* referenceActor() const;

  /// \brief Bounds of the head, strands and curves (empty before `setResult`), metres.
  Box3 bounds() const;
  /// \brief Actors currently in `layer` (one per curve piece for `Layer::Curves`).
  int actorCount(Layer layer) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hf::widgets
