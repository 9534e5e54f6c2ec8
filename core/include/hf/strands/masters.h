// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <vector>

#include "hf/constraints/curve_geometry.h"
#include "hf/field/vector_field.h"
#include "hf/geometry/head_samples.h"
#include "hf/progress.h"
#include "hf/strands/growth.h"
#include "hf/strands/strand_set.h"
#include "hf/strands/wisp_regions.h"

namespace hf {

// === The masters stage

/// \brief One master per wisp, in wisp order: grown from its region's centre through the field
/// (growMasters), then the masters that pass a ponytail's tie gathered into its round bundle
/// (gatherPonytailMasters). Curl curves curl them in the next stage (curled_masters.h).
/// \throws hf::Cancelled when `progress` was cancelled.
/// \see Wang 2009, Hair modeling by vector fields, §1.2 (growth) and §2.1.2 (ponytail)
StrandSet growWispMasters(const VectorField& field, const HeadSamples& samples, const WispRegions& regions,
                          const std::vector<CurveGeometry>& curves, const GrowOptions& options,
                          ProgressSink* progress = nullptr);

}  // namespace hf
