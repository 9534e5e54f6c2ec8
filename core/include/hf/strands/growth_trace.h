// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "hf/field/vector_field.h"
#include "hf/geometry/head_samples.h"
#include "hf/strands/growth.h"
#include "hf/strands/strand_set.h"

namespace hf {

// === The trace of one strand's growth (§1.2, step by step)

/// \brief A grid node equation (2) read at a step.
struct TraceNode {
  std::int64_t index = -1;                              ///< grid index
  Eigen::Vector3d position = Eigen::Vector3d::Zero();   ///< metres
  Eigen::Vector3d vector = Eigen::Vector3d::Zero();     ///< V at the node
  double weight = 0.0;                                  ///< normalised weight in v(p)
};

/// \brief One step of a trace: what the growth loop did at node p (GrowthStep), with the nodes
/// of equation (2) spelled out (in the order of GrowthStep::sample).
struct TraceStep : GrowthStep {
  std::vector<TraceNode> nodes;  ///< empty when v(p) is zero for want of nodes
};

/// \brief The steps of one strand's growth and why it stopped.
struct GrowthTrace {
  GrowOptions options;           ///< l (step), s (stop), the node limit and the sampling used
  std::vector<TraceStep> steps;  ///< one per node of the grown strand, root first
  StopReason stop = StopReason::MaxNodes;
  /// \brief The nodes p of the steps: the grown strand, root first.
  std::vector<Eigen::Vector3d> points() const;
};

/// \brief Grows one strand from `root` (growStrand, the loop of growMasters) and records every
/// step: its points are the strand growMasters grows from that root, bit for bit, and `stop`
/// its stop reason. For a weak_field stop the last step's magnitude is below s.
/// \pre `options.step > 0` and `options.maxNodes >= 1` (HF_ASSERT).
/// \complexity O(nodes of the strand), about twice the cost of growing it.
/// \see Wang 2009, Sketch-Based Interactive Hairstyling, §1.2, equation (2) and the hair-scalp
///   collision rule.
GrowthTrace traceGrowth(const VectorField& field, const HeadSamples& samples, const Eigen::Vector3d& root,
                        const GrowOptions& options);

}  // namespace hf
