// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstdint>
#include <vector>

#include "hf/constraints/curve_geometry.h"
#include "hf/field/vector_field.h"
#include "hf/strands/strand_set.h"

namespace hf {

// === Which hair a curl curve curls (§2.1.3)

struct CurlOwnerOptions {
  /// A grid node belongs to the curve of the nearest constrained node (in 6-connected hops
  /// outside the head, as the field's layers spread) when that node is at most this many hops
  /// away; farther nodes follow no curve.
  int reachCells = 2;
  /// A master is curled by curl curve c when the nodes nearest its path belong to c over more
  /// than this share of the path's length.
  double share = 0.5;
};

/// \brief For every grown master (one per wisp, in wisp order), the index of the curl curve that
/// curls it, or -1.
///
/// The paper grows straight hair along the centre curves of curl curves and then curls it; it
/// does not say which hair. We curl the hair that flows along the curve: each segment of the
/// master's path is given to the curve whose constraints are nearest its midpoint's grid node
/// (within `reachCells` hops; the field records which curve set every constrained node), and
/// the master is curled by curl curve c when c has more than `share` of the path's length.
/// Hair that passes a curl only briefly, or that only starts beside it, is not curled, however
/// near its root is; a master with a single node is never curled. With share >= 0.5 there are
/// no ties.
/// \complexity O(grid nodes + master nodes).
/// \see Wang 2009, Sketch-Based Interactive Hairstyling, §2.1.3 (curly hair).
std::vector<std::int32_t> curlOwners(const VectorField& field, const std::vector<CurveGeometry>& curves,
                                     const StrandSet& masters, const CurlOwnerOptions& options = {});

}  // namespace hf
