// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstddef>

#include "hf/strands/strand_set.h"

namespace hf {

/// \brief How far the points of one strand set lie from another set's strands.
struct DistanceSummary {
  std::size_t points = 0;  ///< points measured
  double mean = 0.0;       ///< metres
  double p90 = 0.0;        ///< 90th percentile, metres
  double max = 0.0;        ///< metres
};

/// \brief For every point of `from`, the distance to the nearest segment of `to` (to its nearest
/// point, refined on the two segments that meet there), summarised. Strands of one point count
/// as points. An empty `from` gives a summary of zero points.
/// \pre `to` holds at least one point.
/// \complexity about O(|from| + |to|) for sets of similar extent (a uniform hash grid).
DistanceSummary distancesToStrands(const StrandSet& from, const StrandSet& to);

}  // namespace hf
