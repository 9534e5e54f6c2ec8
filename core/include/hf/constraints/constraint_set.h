// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "hf/constraints/curve_geometry.h"
#include "hf/geometry/head_samples.h"

namespace hf {

// === Options

struct ConstraintOptions {
  /// Nodes within this many cells of a straight curve's samples are constrained.
  double radiusCells = 1.0;
  /// Magnitude of the constraint at a straight curve's start; it falls linearly to
  /// `endMagnitude` at the curve's end (§2.1.1).
  double startMagnitude = 1.0;
  /// Magnitude at a straight curve's end: the growth stop threshold s, so hair grown from
  /// near the start stops near the end.
  double endMagnitude = params::kGrowthStop.defaultValue;
  /// Uniform magnitude of the ponytail's scalp constraints (§2.1.2).
  double ponytailMagnitude = 1.0;
  /// Nodes within this distance of the scalp (metres) are the ponytail's "neighbouring grid
  /// points of the scalp"; 0 means one cell.
  double scalpBand = 0.0;
  /// Scalp nodes nearer than this (metres) to a point of a straight or curl curve take no
  /// ponytail constraint: there the sketched curve wins, so hair rooted at it follows it and is
  /// not pulled to a tie (about one region diameter at the default 100 wisps). 0 turns it off.
  double curveClearance = 0.02;
};

// === Result

/// \brief Vector constraints on grid nodes (§1.2), each tagged with the curve that set it.
struct ConstraintSet {
  Grid grid;
  std::vector<std::int64_t> nodes;       ///< node indices, unique, ascending
  std::vector<Eigen::Vector3f> vectors;  ///< one per node
  std::vector<std::int32_t> curves;      ///< index of the curve that set each node
  /// Per input curve, how many times it reached a node (in the grid, outside the head, within
  /// its radius; a node near several points of its walk counts each time), counting nodes where
  /// another curve's candidate won: 0 means the curve constrains nothing.
  std::vector<std::int64_t> reached;
};

/// \brief Writes each curve's constraints into the grid nodes near it.
///
/// Straight curves (and the centre curves of curl curves) set tangent vectors with magnitude
/// falling from start to end; a ponytail sets vectors toward its tie point O on every
/// scalp-adjacent node nearer its O than any other ponytail's, projected onto the tangent plane
/// where they would point into the head, and its tail acts as a straight curve. Where curves
/// overlap, the candidate nearest the node wins (the distance from the node to the point of the
/// curve's half-cell walk that reached it; on a tie the later curve), whatever the curves'
/// order, except that a tangent constraint (straight, curl centre, tail) always wins over a
/// ponytail scalp vector. Nodes inside the head are never constrained.
/// \see Wang 2009, Sketch-Based Interactive Hairstyling, §2.1.1 (straight), §2.1.2 (ponytail).
ConstraintSet buildConstraints(const std::vector<CurveGeometry>& curves, const HeadSamples& samples,
                               const ConstraintOptions& options = {});

/// \brief An error naming the first curve that reached no node (`set.reached`), such as a curve
/// entirely beyond the grid: "curves[3]: sets no constraint: ...". `prefix` names the curve list
/// in the document ("curves", "edits[2].curves").
Expected<void> checkEveryCurveConstrains(const ConstraintSet& set, const std::string& prefix);

}  // namespace hf
