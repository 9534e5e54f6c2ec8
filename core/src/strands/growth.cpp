// SPDX-License-Identifier: GPL-3.0-or-later
#include "hf/strands/growth.h"

#include <tbb/parallel_for.h>

#include "hf/assert.h"
#include "hf/exception.h"

namespace hf {
namespace {

/// Length of the growth direction's part in the tangent plane below which the strand is
/// stopped (it points straight into the head).
constexpr double kMinTangentialDirection = 1e-6;
/// Length (metres) of a pushed-out step below which it has no direction (the strand stops).
constexpr double kMinPushedStep = 1e-9;

/// One master strand, §1.2.
StopReason growOne(const VectorField& field, const HeadSamples& samples, const Eigen::Vector3d& root,
                   const GrowOptions& options, std::vector<Eigen::Vector3d>& points) {
  const double l = options.step;
  points.clear();
  points.push_back(root);
  Eigen::Vector3d p = root;
  while (static_cast<int>(points.size()) < options.maxNodes) {
    const Eigen::Vector3d v = field.sample(p, options.sampling);
    const double magnitude = v.norm();
    if (magnitude < options.stop || !(magnitude > 0.0)) return StopReason::WeakField;
    Eigen::Vector3d dir = v / magnitude;
    // Hair-scalp collision (§1.2): closer than l and pointing inward, follow the tangent plane.
    const SurfaceSample here = samples.sample(p);
    if (here.signedDistance < l && dir.dot(here.normal) < 0.0) {
      dir -= dir.dot(here.normal) * here.normal;
      const double len = dir.norm();
      if (len < kMinTangentialDirection) return StopReason::Collision;
      dir /= len;
    }
    Eigen::Vector3d q = p + l * dir;
    if (!field.grid.contains(q)) return StopReason::LeftGrid;
    const Eigen::Vector3d pushed = samples.pushOut(q, options.clearance);
    if (pushed != q) {
      // Still too close (a concave spot): push out, then keep the segment length l.
      const Eigen::Vector3d d = pushed - p;
      if (!(d.norm() > kMinPushedStep)) return StopReason::Collision;
      q = p + l * d.normalized();
      if (samples.sampleNearSurface(q).signedDistance < 0.0) return StopReason::Collision;
      if (!field.grid.contains(q)) return StopReason::LeftGrid;
    }
    points.push_back(q);
    p = q;
  }
  return StopReason::MaxNodes;
}

}  // namespace

StrandSet growMasters(const VectorField& field, const HeadSamples& samples,
                      const std::vector<Eigen::Vector3d>& roots,
                      const std::vector<std::int32_t>& wispIds, const GrowOptions& options,
                      ProgressSink* progress) {
  // Preconditions, not user errors: validateDocument checked growth.step and growth.max_nodes.
  HF_ASSERT(roots.size() == wispIds.size(), "growMasters: one wisp id per root");
  HF_ASSERT(options.step > 0.0, "growMasters: step must be positive");
  HF_ASSERT(options.maxNodes >= 1, "growMasters: maxNodes must be at least 1");
  std::vector<std::vector<Eigen::Vector3d>> strands(roots.size());
  std::vector<StopReason> reasons(roots.size(), StopReason::MaxNodes);
  tbb::parallel_for(std::size_t{0}, roots.size(), [&](std::size_t i) {
    if (progress && progress->cancelled()) return;
    strands[i].reserve(static_cast<std::size_t>(options.maxNodes));
    reasons[i] = growOne(field, samples, roots[i], options, strands[i]);
  });
  if (progress && progress->cancelled()) throw Cancelled();
  StrandSet set;
  std::size_t total = 0;
  for (const auto& s : strands) total += s.size();
  set.points.reserve(total);
  for (std::size_t i = 0; i < roots.size(); ++i) set.add(strands[i], wispIds[i], true, reasons[i]);
  return set;
}

}  // namespace hf
