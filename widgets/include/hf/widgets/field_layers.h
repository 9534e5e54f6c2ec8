// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "hf/field/vector_field.h"
#include "hf/geometry/head_samples.h"
#include "hf/strands/growth.h"

class vtkRenderer;
class vtkRenderWindowInteractor;

namespace hf::widgets {

// === Options

/// \brief Where field glyphs are drawn.
enum class GlyphMode {
  Subsampled,  ///< every `stride`-th node of the whole grid
  Slice,       ///< every node of one axis-aligned slice plane (moved by `setSlice`)
};

/// \brief Where streamlines start.
enum class SeedMode {
  Widget,     ///< a movable seed widget (a sphere of seeds the user drags)
  WispRoots,  ///< every master root
};

/// \brief The field inspection layers a `FieldLayers` can show.
enum class FieldLayer { Constraints, Glyphs, WeakNodes, Streamlines, ColorBar };
inline constexpr int kFieldLayerCount = 5;

/// \brief The fill layer that means "every layer": the whole field, no layer highlighted.
inline constexpr std::int32_t kAllLayers = std::numeric_limits<std::int32_t>::max();

/// \brief Sizes and sampling of the field layers; cells are the field grid's node spacing.
struct FieldLayerStyle {
  int stride = 4;                 ///< Subsampled glyph mode: node stride along each axis
  double glyphScale = 1.0;        ///< glyph length per unit |v|, in cells
  double constraintScale = 1.2;   ///< constraint arrow length per unit |v|, in cells
  int streamlineSeeds = 60;       ///< seeds of the widget's sphere
  double streamlineLength = 0.5;  ///< longest streamline, metres
  /// Shortest glyph per `glyphScale`, in units of |v|: glyphs of smaller |v| are drawn this
  /// long so their direction stays readable (their colour still gives |v|); 0 scales every
  /// glyph exactly by |v|.
  double minGlyphLength = 0.4;
};

// === Layers

/// \brief The field's inspection layers in a renderer: constrained nodes as arrows coloured by
/// the curve that set them; field glyphs (arrows) on a sub-sampled grid or a movable slice
/// plane, scaled and coloured by |v| with a colour bar, nodes with |v| < s drawn as grey points
/// (hair stops there); streamlines through the field from a movable seed widget or from the wisp
/// roots, traced by core's own growth loop (growStrand: equation (2) and the collision rule), so
/// a streamline from a root is that root's master.
///
/// Owns its VTK objects; touch it on the GUI thread only. Every layer starts hidden.
class FieldLayers {
 public:
  /// \brief Empty, hidden layers drawn with `style`; builds the VTK pipelines once.
  explicit FieldLayers(const FieldLayerStyle& style = {});
  ~FieldLayers();
  FieldLayers(const FieldLayers&) = delete;
  FieldLayers& operator=(const FieldLayers&) = delete;

  /// \brief Adds the actors (and the colour bar) to `renderer`; the seed widget uses
  /// `interactor` when given. Attaching again moves everything to the new renderer.
  /// \pre `renderer` is not null. Neither pointer is owned; both must outlive this object or
  ///   the next `attach`.
  void attach(vtkRenderer* renderer, vtkRenderWindowInteractor* interactor = nullptr);
  /// \brief Rebuilds every layer for `field`, where hair stops below |v| = `stop`, with
  /// streamline roots `roots` (the master roots) and one colour per curve `curveColors`.
  ///
  /// Only visible layers are rebuilt at once; hidden ones when shown or counted. A null `field`
  /// empties every layer. Constrained nodes whose curve has no colour are drawn dark grey.
  /// \param stop s of §1.2, in the field's units of |v|.
  /// \param roots points in head space, metres.
  /// \param curveColors RGB in [0, 1], indexed by `VectorField::curve`.
  /// \pre `field`'s per-node arrays each have `field->grid.nodeCount()` entries.
  /// \see Wang 2009, Sketch-based method for interactive hairstyling, §1.2
  void setField(std::shared_ptr<const VectorField> field, double stop,
                std::vector<Eigen::Vector3d> roots, std::vector<Eigen::Vector3d> curveColors);
  /// \brief What streamlines are grown with: the head samples of `field`'s grid (the collision
  /// rule) and the growth options (l, s, node limit, sampling, clearance; PipelineResult::grow).
  /// Without samples no streamline is traced. Root streamlines use `grow` as it is, so each is
  /// its root's master node for node; widget streamlines run both ways (through v and -v) with
  /// the same l until the field vanishes or they are `streamlineLength` long.
  /// \see Wang 2009, Sketch-Based Interactive Hairstyling, §1.2
  void setGrowth(std::shared_ptr<const HeadSamples> samples, const GrowOptions& grow);

  /// \brief Shows or hides one layer; takes effect on the next render.
  void setLayerVisible(FieldLayer layer, bool visible);
  /// \brief Whether `layer` is shown (every layer starts hidden).
  bool layerVisible(FieldLayer layer) const;
  /// \brief Chooses where glyphs and weak-node points are sampled.
  void setGlyphMode(GlyphMode mode);
  /// \brief Where glyphs are sampled; `GlyphMode::Subsampled` at first.
  GlyphMode glyphMode() const;
  /// \brief The slice plane: `axis` 0, 1, 2 for x, y, z and `fraction` in [0, 1] across the grid.
  /// The plane shown is the node plane nearest the fraction (see `sliceIndex`); `fraction` is
  /// clamped to [0, 1]. Starts at axis 0, fraction 0.5.
  /// \pre 0 <= `axis` <= 2.
  void setSlice(int axis, double fraction);
  /// \brief The slice's axis, 0, 1 or 2 for x, y, z.
  int sliceAxis() const;
  /// \brief The node plane the slice shows along `sliceAxis()`:
  /// round(fraction * (dims[axis] - 1)); 0 without a field.
  int sliceIndex() const;
  /// \brief Sets the Subsampled glyph mode's node stride along each axis (clamped to >= 1).
  void setStride(int stride);
  /// \brief The Subsampled glyph mode's node stride.
  int stride() const;
  /// \brief Chooses where streamlines start: the seed widget (traced both ways, until the field
  /// vanishes) or the master roots (grown forward exactly as the masters, until |v| < s).
  void setSeedMode(SeedMode mode);
  /// \brief Where streamlines start; `SeedMode::Widget` at first.
  SeedMode seedMode() const;
  /// \brief Shows the field as equation (1) left it after fill layer `k` (hf::fieldAfterLayer):
  /// glyphs, weak nodes and the slice sample only nodes with hops <= k, and the nodes of layer
  /// k itself (the newest) are drawn again, larger, in the highlight colour. `kAllLayers` (the
  /// default) shows the whole field without a highlight. Constraints (layer 0), the colour
  /// bar's range and the streamlines always use the whole field.
  void setFillLayer(std::int32_t k);
  /// \brief The fill layer shown; `kAllLayers` at first.
  std::int32_t fillLayer() const;
  /// \brief Moves the seed widget's centre (metres); its radius is a few cells.
  ///
  /// Until this is called (or the user drags the widget) the centre follows each new field: the
  /// constrained node nearest the constrained nodes' centroid.
  void setSeedCentre(const Eigen::Vector3d& centre);
  /// \brief The seed widget's centre, head space, metres.
  Eigen::Vector3d seedCentre() const;
  /// \brief The seed widget's radius, metres: 3 cells until the user scales the widget.
  double seedRadius() const;

  // === Counts
  //
  // Each is what its layer draws, or would draw when shown, for the current field and settings;
  // hidden layers are computed on demand. 0 without a field.

  /// \brief Glyph arrows: reached nodes (0 <= hops <= `fillLayer()`) with |v| >= stop among the
  /// sampled nodes,
  /// which are the nodes (i, j, k) with i, j, k multiples of `stride()` (Subsampled) or every
  /// node of the plane `sliceIndex()` (Slice). |v| is taken in double precision.
  int glyphCount() const;
  /// \brief Highlighted arrows of the newest layer: sampled nodes (as for the glyphs) whose hops
  /// is exactly `fillLayer()`, whatever their |v|; 0 with `kAllLayers`. Drawn with the glyphs.
  int frontCount() const;
  /// \brief Constraint arrows: one per constrained node.
  int constraintArrowCount() const;
  /// \brief Each constraint arrow's colour (RGB in [0, 1], 8 bits each), in grid node order
  /// like the arrows.
  std::vector<Eigen::Vector3d> constraintArrowColors() const;
  /// \brief Grey weak-node points: reached nodes with |v| < stop among the same sampled nodes as
  /// the glyphs.
  int weakNodeCount() const;
  /// \brief Streamline polylines traced from the current seeds (the widget's seeds give up to two
  /// per seed, forward then backward; each root gives one, its master, unless that stopped at
  /// the root). Lines of one point are left out. Traces when stale.
  int streamlineCount() const;
  /// \brief The streamlines `streamlineCount` counts, as polylines in head space (metres), in
  /// seed order. Traces when stale.
  std::vector<std::vector<Eigen::Vector3d>> streamlines() const;
  /// \brief The first error VTK reported while building the layers since the last `setField`,
  /// or empty.
  const std::string& lastError() const noexcept;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hf::widgets
