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

/// One master strand, §1.2. With kObserved, every step is also described to `observer`; the
/// points and stop reason are the same either way (normal growth compiles without it).
template <bool kObserved>
StopReason growOne(const VectorField& field, const HeadSamples& samples, const Eigen::Vector3d& root,
                   const GrowOptions& options, std::vector<Eigen::Vector3d>& points,
                   [[maybe_unused]] GrowthObserver* observer) {
  const double l = options.step;
  points.clear();
  points.push_back(root);
  Eigen::Vector3d p = root;
  [[maybe_unused]] GrowthStep step;
  // Reads v(p) as the growth does, keeping equation (2)'s nodes and weights when observed.
  auto sampleAt = [&](const Eigen::Vector3d& at) -> Eigen::Vector3d {
    if constexpr (kObserved) {
      step = GrowthStep{};
      step.p = at;
      step.sample = field.sampleWithWeights(at, options.sampling);
      step.magnitude = step.sample.vector.norm();
      return step.sample.vector;
    } else {
      return field.sample(at, options.sampling);
    }
  };
  // Hands the step to the observer, then returns `reason` (for the loop's exits).
  auto report = [&](StopReason reason) {
    if constexpr (kObserved) observer->step(step);
    return reason;
  };
  while (static_cast<int>(points.size()) < options.maxNodes) {
    const Eigen::Vector3d v = sampleAt(p);
    const double magnitude = v.norm();
    if (magnitude < options.stop || !(magnitude > 0.0)) return report(StopReason::WeakField);
    Eigen::Vector3d dir = v / magnitude;
    // Hair-scalp collision (§1.2): closer than l and pointing inward, follow the tangent plane.
    const SurfaceSample here = samples.sample(p);
    if constexpr (kObserved) {
      step.sawSurface = true;
      step.surface = here;
      step.before = dir;
    }
    if (here.signedDistance < l && dir.dot(here.normal) < 0.0) {
      dir -= dir.dot(here.normal) * here.normal;
      const double len = dir.norm();
      if constexpr (kObserved) step.projected = true;
      if (len < kMinTangentialDirection) return report(StopReason::Collision);
      dir /= len;
    }
    if constexpr (kObserved) step.after = dir;
    Eigen::Vector3d q = p + l * dir;
    if (!field.grid.contains(q)) return report(StopReason::LeftGrid);
    const Eigen::Vector3d pushed = samples.pushOut(q, options.clearance);
    if (pushed != q) {
      // Still too close (a concave spot): push out, then keep the segment length l.
      if constexpr (kObserved) step.pushed = true;
      const Eigen::Vector3d d = pushed - p;
      if (!(d.norm() > kMinPushedStep)) return report(StopReason::Collision);
      q = p + l * d.normalized();
      if (samples.sampleNearSurface(q).signedDistance < 0.0) return report(StopReason::Collision);
      if (!field.grid.contains(q)) return report(StopReason::LeftGrid);
    }
    if constexpr (kObserved) observer->step(step);
    points.push_back(q);
    p = q;
  }
  if constexpr (kObserved) sampleAt(p);  // the last node: read for the observer only
  return report(StopReason::MaxNodes);
}

}  // namespace

GrownStrand growStrand(const VectorField& field, const HeadSamples& samples, const Eigen::Vector3d& root,
                       const GrowOptions& options, GrowthObserver* observer) {
  HF_ASSERT(options.step > 0.0, "growStrand: step must be positive");
  HF_ASSERT(options.maxNodes >= 1, "growStrand: maxNodes must be at least 1");
  GrownStrand strand;
  strand.points.reserve(static_cast<std::size_t>(options.maxNodes));
  strand.stop = observer ? growOne<true>(field, samples, root, options, strand.points, observer)
                         : growOne<false>(field, samples, root, options, strand.points, nullptr);
  return strand;
}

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
    reasons[i] = growOne<false>(field, samples, roots[i], options, strands[i], nullptr);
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
