// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "hf/constraints/curve_geometry.h"
#include "hf/strands/curl.h"
#include "hf/strands/strand_set.h"

namespace hf {

// === How well the hair reproduces each sketched curve (issue 9, item 10)

struct FidelityOptions {
  double tolerance = 0.005;      ///< "within" distance for the followed share, metres
  double maxAngleDegrees = 30.0;  ///< hair runs "in the same direction" within this angle
  double tieRadius = 0.02;        ///< a master "passes the tie" within this distance of O, metres
};

/// \brief The figures of one document curve. Distances are metres, shares in [0, 1]; a figure
/// that does not apply to the curve's type is 0 (never NaN).
struct CurveFidelity {
  std::int32_t curve = -1;  ///< index in the document's `curves`
  CurveType type = CurveType::Straight;
  double length = 0.0;      ///< arc length of the curve (a curl's centre curve; a ponytail's tail)
  /// Straight and curl curves: the wisp rooted at the curve (-1: none), the mean distance of its
  /// master's nodes from the curve over the curve's length, and the share of the curve's length
  /// along which some master runs within `tolerance` in the same direction.
  std::int32_t wisp = -1;
  double meanDistance = 0.0;
  double followedShare = 0.0;
  /// Ponytails: masters rooted where this ponytail is the nearest tie (those its scalp band
  /// pulls), and the share of them passing within `tieRadius` of the tie point O.
  std::size_t tieMasters = 0;
  double throughTie = 0.0;
  /// Curl curves: fitted and realised A and P (hf/strands/curl.h), when the run measured them.
  std::optional<CurlSummary> curl;
};

/// \brief The figures of every curve, measured on `paths`: the masters' paths as the field grows
/// them (before curling and edits), one per wisp in wisp order, so a curl is compared through
/// its centre curve. `curveWisp[c]` is the wisp rooted at curve c (WispRegions::curveWisp; -1 or missing: the wisp whose
/// root is nearest the curve's first point).
std::vector<CurveFidelity> measureCurveFidelity(const std::vector<CurveGeometry>& curves,
                                                const StrandSet& paths,
                                                const std::vector<std::int32_t>& curveWisp,
                                                const FidelityOptions& options = {});

}  // namespace hf
