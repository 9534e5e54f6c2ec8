// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <Eigen/Core>
#include <vector>

#include "hf/field/vector_field.h"
#include "hf/geometry/head_samples.h"
#include "hf/progress.h"
#include "hf/strands/strand_set.h"

namespace hf {

struct GrowOptions {
  double step = params::kGrowthStep.defaultValue;  ///< l, metres
  double stop = params::kGrowthStop.defaultValue;   ///< s
  int maxNodes = params::kMaxNodes.defaultInt();    ///< root included
  Sampling sampling = Sampling::InverseDistance;
  double clearance = 0.0005;  ///< least distance kept between a node and the head, metres
};

/// \brief Grows one master strand per root by p_next = p + l v(p)/|v(p)| (§1.2).
///
/// Near the head (closer than l) a step whose direction points inward is replaced by its
/// projection on the tangent plane of the nearest surface point (length kept). A node that
/// would still end up within `clearance` of the head is pushed out along the normal and the
/// step re-normalised to l. Stops (and records why) when |v(p)| < s, at maxNodes, or when the
/// next node would leave the grid.
/// Masters are grown in parallel; the result does not depend on the number of threads.
/// \param wispIds wisp of each root (the same length as roots).
/// \pre `wispIds.size() == roots.size()`, `options.step > 0` and `options.maxNodes >= 1`
///   (validateDocument checks growth.step and growth.max_nodes; HF_ASSERT).
/// \throws hf::Cancelled when `progress` was cancelled.
/// \see Wang 2009, Sketch-Based Interactive Hairstyling, §1.2 (growth, hair-scalp collision).
StrandSet growMasters(const VectorField& field, const HeadSamples& samples,
                      const std::vector<Eigen::Vector3d>& roots,
                      const std::vector<std::int32_t>& wispIds, const GrowOptions& options,
                      ProgressSink* progress = nullptr);

}  // namespace hf
