// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "hf/constraints/curve_geometry.h"
#include "hf/field/vector_field.h"
#include "hf/geometry/head_samples.h"
#include "hf/strands/curl.h"
#include "hf/strands/curl_owner.h"
#include "hf/strands/strand_set.h"

namespace hf {

// === The curl stage: curl curves curl the masters they govern (§2.1.3)

/// \brief The curl of one curl curve: `curve` indexes the curves (PipelineResult::curves).
struct CurveCurl {
  std::size_t curve = 0;
  CurlSummary summary;
};

struct CurlMastersOptions {
  CurlOwnerOptions owners;    ///< which masters a curl curve curls (curlOwners)
  double clearance = 0.0005;  ///< least distance kept between a curled node and the head, metres
};

/// \brief The masters after the curl curves, with what their members need.
struct CurledMasters {
  StrandSet masters;                ///< one per wisp, in wisp order
  StrandSet guides;                 ///< frame guides (frameGuides): the path before the curl
  std::vector<std::int32_t> owner;  ///< per wisp, the curl curve that curls it (curlOwners), or -1
  std::vector<CurveCurl> curls;     ///< one per curl curve, in curve order
};

/// \brief Curls the masters that a curl curve governs: which curve governs a master is decided
/// on its grown path (curlOwners); that master is resampled where the curve's period needs it
/// (resampleForCurl), curled by the curve's fitted A and P about `upTarget` (curlStrand) and
/// its nodes but the root pushed out of the head. Other masters are kept as grown. Each curl
/// curve's summary (summariseCurl) compares A and P fitted to it with those its masters realised.
/// \param grown one master per wisp, in wisp order (growWispMasters).
/// \param upTarget the scalp centroid: the curl frames' "up".
/// \see Wang 2009, Hair modeling by vector fields, §2.1.3
CurledMasters curlMasters(const StrandSet& grown, const VectorField& field, const std::vector<CurveGeometry>& curves,
                          const HeadSamples& samples, const Eigen::Vector3d& upTarget,
                          const CurlMastersOptions& options = {});

}  // namespace hf
