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

// === Watching one strand grow

/// \brief What the growth loop did at one node p of a strand (§1.2), for GrowthObserver.
struct GrowthStep {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();  ///< the node, metres
  /// v(p) by equation (2), with the surrounding nodes it read and their weights.
  VectorField::WeightedSample sample;
  double magnitude = 0.0;  ///< |v(p)|, compared with GrowOptions::stop (s)
  /// Whether the collision rule looked at the head here (it does when |v(p)| >= s); `surface` is
  /// then the head's signed distance and outward normal at p.
  bool sawSurface = false;
  SurfaceSample surface;
  /// Unit growth direction v(p)/|v(p)| (zero when |v(p)| < s), and the direction the step
  /// took after the collision rule: equal unless `projected`.
  Eigen::Vector3d before = Eigen::Vector3d::Zero();
  Eigen::Vector3d after = Eigen::Vector3d::Zero();
  /// Closer than l to the head and pointing inward: the direction was projected onto the
  /// tangent plane of `surface.normal` (after . normal = 0 up to rounding).
  bool projected = false;
  /// The next node was still within `clearance` of the head and was pushed out along the
  /// normal, the step re-normalised to l (the next node is then not p + l * after).
  bool pushed = false;
};

/// \brief Receives every step of a strand's growth, root first: one call per node of the
/// grown strand, the last one the node it stopped at (for a max_nodes stop that node's v(p)
/// is read for the observer alone; the growth itself never reads it).
class GrowthObserver {
 public:
  virtual ~GrowthObserver() = default;
  virtual void step(const GrowthStep& step) = 0;
};

/// \brief One strand grown from `root` through the field, and why it stopped.
struct GrownStrand {
  std::vector<Eigen::Vector3d> points;  ///< root first
  StopReason stop = StopReason::MaxNodes;
};

/// \brief Grows one strand from `root` by the loop of growMasters (equation 2 and the collision
/// rule): a master's root gives that master, node for node; any other point a streamline of
/// the field. `observer`, when given, sees each step (growth_trace.h collects them).
/// \pre `options.step > 0` and `options.maxNodes >= 1` (HF_ASSERT).
/// \see Wang 2009, Sketch-Based Interactive Hairstyling, §1.2 (growth, hair-scalp collision).
GrownStrand growStrand(const VectorField& field, const HeadSamples& samples, const Eigen::Vector3d& root,
                       const GrowOptions& options, GrowthObserver* observer = nullptr);

// === Growing masters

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
