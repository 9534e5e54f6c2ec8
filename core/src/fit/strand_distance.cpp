// SPDX-License-Identifier: GPL-3.0-or-later
#include "hf/fit/strand_distance.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <vector>

#include "hf/assert.h"

namespace hf {
namespace {

/// A static kd-tree over points, split at the median of the widest axis.
class PointTree {
 public:
  explicit PointTree(const std::vector<Eigen::Vector3d>& points)
      : points_(points), order_(points.size()), axes_(points.size(), 0) {
    std::iota(order_.begin(), order_.end(), std::uint32_t{0});
    build(0, order_.size());
  }

  /// Index of the point nearest `p`.
  std::uint32_t nearest(const Eigen::Vector3d& p) const {
    std::uint32_t best = order_.front();
    double bestSq = std::numeric_limits<double>::infinity();
    search(p, 0, order_.size(), best, bestSq);
    return best;
  }

 private:
  void build(std::size_t first, std::size_t last) {
    if (last - first <= kLeaf) return;
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
    Eigen::Vector3d hi = -lo;
    for (std::size_t i = first; i < last; ++i) {
      lo = lo.cwiseMin(points_[order_[i]]);
      hi = hi.cwiseMax(points_[order_[i]]);
    }
    int axis = 0;
    (hi - lo).maxCoeff(&axis);
    const std::size_t mid = first + (last - first) / 2;
    std::nth_element(order_.begin() + static_cast<std::ptrdiff_t>(first), order_.begin() + static_cast<std::ptrdiff_t>(mid),
                     order_.begin() + static_cast<std::ptrdiff_t>(last),
                     [&](std::uint32_t a, std::uint32_t b) { return points_[a][axis] < points_[b][axis]; });
    axes_[mid] = static_cast<std::uint8_t>(axis);
    build(first, mid);
    build(mid + 1, last);
  }

  void search(const Eigen::Vector3d& p, std::size_t first, std::size_t last, std::uint32_t& best, double& bestSq) const {
    if (last - first <= kLeaf) {
      for (std::size_t i = first; i < last; ++i) {
        const double d = (points_[order_[i]] - p).squaredNorm();
        if (d < bestSq) {
          bestSq = d;
          best = order_[i];
        }
      }
      return;
    }
    const std::size_t mid = first + (last - first) / 2;
    const std::uint32_t m = order_[mid];
    const int axis = axes_[mid];
    const double d = (points_[m] - p).squaredNorm();
    if (d < bestSq) {
      bestSq = d;
      best = m;
    }
    const double delta = p[axis] - points_[m][axis];
    const bool left = delta < 0.0;
    if (left) {
      search(p, first, mid, best, bestSq);
    } else {
      search(p, mid + 1, last, best, bestSq);
    }
    if (delta * delta < bestSq) {
      if (left) {
        search(p, mid + 1, last, best, bestSq);
      } else {
        search(p, first, mid, best, bestSq);
      }
    }
  }

  static constexpr std::size_t kLeaf = 8;
  const std::vector<Eigen::Vector3d>& points_;
  std::vector<std::uint32_t> order_;
  std::vector<std::uint8_t> axes_;  ///< split axis of the node whose median sits at each position
};

double segmentDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

}  // namespace

DistanceSummary distancesToStrands(const StrandSet& from, const StrandSet& to) {
  HF_ASSERT(!to.points.empty(), "distancesToStrands needs strands to measure to");
  DistanceSummary summary;
  summary.points = from.points.size();
  if (from.points.empty()) return summary;
  // The strand of every point of `to`, to refine on the segments that meet at it.
  std::vector<std::uint32_t> first(to.points.size()), last(to.points.size());
  for (std::size_t s = 0; s < to.strandCount(); ++s) {
    for (std::uint32_t i = to.offsets[s]; i < to.offsets[s + 1]; ++i) {
      first[i] = to.offsets[s];
      last[i] = to.offsets[s + 1] - 1;
    }
  }
  const PointTree tree(to.points);
  std::vector<double> distances(from.points.size());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, from.points.size(), 1024), [&](const auto& range) {
    for (std::size_t i = range.begin(); i < range.end(); ++i) {
      const Eigen::Vector3d& p = from.points[i];
      const std::uint32_t q = tree.nearest(p);
      double d = (to.points[q] - p).norm();
      if (q > first[q]) d = std::min(d, segmentDistance(p, to.points[q - 1], to.points[q]));
      if (q < last[q]) d = std::min(d, segmentDistance(p, to.points[q], to.points[q + 1]));
      distances[i] = d;
    }
  });
  summary.mean = std::accumulate(distances.begin(), distances.end(), 0.0) / static_cast<double>(distances.size());
  summary.max = *std::max_element(distances.begin(), distances.end());
  const auto at = static_cast<std::ptrdiff_t>(std::ceil(0.9 * static_cast<double>(distances.size())) - 1);
  std::nth_element(distances.begin(), distances.begin() + at, distances.end());
  summary.p90 = distances[static_cast<std::size_t>(at)];
  return summary;
}

}  // namespace hf
