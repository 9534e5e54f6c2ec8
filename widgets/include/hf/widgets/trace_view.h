// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <memory>
#include <string>

#include "hf/strands/growth_trace.h"

class vtkActor;
class vtkRenderWindow;
class vtkRenderer;

namespace hf::widgets {

// === Options

/// \brief Colours (RGB in [0, 1]) and sizes of a `TraceView`. Sizes are fractions of the field
/// grid's cell unless they say otherwise.
struct TraceViewStyle {
  std::array<double, 3> path{1.0, 0.85, 0.1};      ///< the traced master, a yellow line
  std::array<double, 3> node{1.0, 1.0, 1.0};       ///< the current node p
  std::array<double, 3> grid{1.0, 0.45, 0.0};      ///< the surrounding nodes of equation (2)
  std::array<double, 3> velocity{0.1, 0.6, 1.0};   ///< v(p)
  std::array<double, 3> before{0.95, 0.15, 0.15};  ///< direction before the projection
  std::array<double, 3> after{0.15, 0.85, 0.25};   ///< direction after it
  std::array<double, 3> normal{0.65, 0.3, 1.0};    ///< the scalp normal used
  double nodeRadius = 0.14;                        ///< current node sphere
  double gridRadius = 0.3;     ///< a surrounding node's sphere at weight 1 (scaled by cbrt(w))
  double arrowLength = 1.5;    ///< v(p) at |v| = 1; before, after and normal always this long
  double pathLineWidth = 3.0;  ///< pixels
};

// === Trace view

/// \brief Draws one step of a strand's growth trace (hf::GrowthTrace, issue 11 §2) in a
/// renderer: the traced strand as a line, the current node p as a white sphere, the surrounding
/// grid nodes of equation (2) as orange spheres whose volume is their weight, each labelled
/// with it and joined to p, v(p) as a blue arrow of length |v| cells, and where the collision
/// rule projected the direction, the direction before (red) and after (green) and the scalp
/// normal used (violet). The last step is labelled with the stop reason.
///
/// It draws in a renderer of its own on layer 2 of the window, over the scene and its overlay
/// and sharing their camera, so the node and its surrounding nodes show through the hair and the
/// head (which often hides some of the 8 nodes of a cell at the scalp). Not pickable. Touch it
/// on the GUI thread only; destroy it while the window still renders (it removes its renderer).
class TraceView {
 public:
  /// \brief An empty view in `window` (layers raised to 3), with `scene`'s camera.
  TraceView(vtkRenderWindow* window, vtkRenderer* scene, const TraceViewStyle& style = {});
  ~TraceView();
  TraceView(const TraceView&) = delete;
  TraceView& operator=(const TraceView&) = delete;

  /// \brief Shows `trace` (grid cell `cell` metres, the sizes' unit) at step 0; null clears.
  void setTrace(std::shared_ptr<const GrowthTrace> trace, double cell);
  /// \brief Shows step `step`, clamped to [0, n - 1].
  void setStep(std::size_t step);
  /// \brief Removes every actor.
  void clear();
  /// \brief Shows or hides every actor (kept).
  void setVisible(bool visible);
  /// \brief The view's own renderer (layer 2).
  vtkRenderer* renderer() const;
  /// \brief Moves `renderer`'s camera so that the current node is at the focal point, keeping
  /// the view direction: with `zoom`, from a distance where `cellsAcross` grid cells fill the
  /// view's height, else at the camera's distance (a pan that follows the node). Resets
  /// `renderer`'s clipping range.
  void centreCamera(vtkRenderer* renderer, bool zoom, double cellsAcross = 12.0) const;

  /// \brief Whether a trace is shown.
  bool active() const;
  /// \brief The step shown (0 without a trace).
  std::size_t step() const;
  /// \brief The centre of the current node's sphere (zero without a trace), metres.
  Eigen::Vector3d nodeMarker() const;
  /// \brief Surrounding-node spheres drawn for the current step.
  int gridMarkers() const;
  /// \brief Pairs of weight labels that overlap on screen in the last frame drawn (labels are
  /// stacked so that this is 0 unless more than 8 share a spot).
  int overlappingLabels() const;
  /// \brief Weight labels moved off their node in the last frame drawn to keep them apart.
  int stackedLabels() const;
  /// \brief Whether the before/after/normal arrows are drawn (the step was projected).
  bool projectionShown() const;
  /// \brief Whether the stop reason label is drawn (the last step).
  bool stopShown() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// \brief "weak_field: |v| 0.031 < s 0.05" for the last step of `trace`, or the stop reason's
/// name with what ended the growth (max_nodes, left_grid, collision).
std::string stopExplanation(const GrowthTrace& trace);

}  // namespace hf::widgets
