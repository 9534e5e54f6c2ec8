// SPDX-License-Identifier: GPL-3.0-or-later
#include "hf/strands/curve_fidelity.h"

#include "hf/strands/ponytail.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <unordered_map>

namespace hf {
namespace {

/// Master nodes with the direction of the segment leaving them, bucketed in cubes of one
/// tolerance so a query looks at 27 buckets.
class DirectedNodes {
 public:
  DirectedNodes(const StrandSet& paths, double cell) : cell_(cell) {
    for (std::size_t s = 0; s < paths.strandCount(); ++s) {
      const Eigen::Vector3d* p = paths.begin(s);
      for (std::size_t k = 0; k + 1 < paths.size(s); ++k) {
        const Eigen::Vector3d d = p[k + 1] - p[k];
        if (!(d.norm() > 0.0)) continue;
        const Eigen::Vector3d mid = 0.5 * (p[k] + p[k + 1]);
        buckets_[key(mid)].push_back({mid, d.normalized()});
      }
    }
  }

  /// Whether a node within `radius` (at most the cell) runs within `cosAngle` of `direction`.
  bool followed(const Eigen::Vector3d& q, const Eigen::Vector3d& direction, double radius,
                double cosAngle) const {
    const Eigen::Vector3i c = cellOf(q);
    for (int dz = -1; dz <= 1; ++dz) {
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          const auto it = buckets_.find(pack(c + Eigen::Vector3i(dx, dy, dz)));
          if (it == buckets_.end()) continue;
          for (const Node& n : it->second) {
            if ((n.p - q).squaredNorm() <= radius * radius && n.d.dot(direction) >= cosAngle) return true;
          }
        }
      }
    }
    return false;
  }

 private:
  struct Node {
    Eigen::Vector3d p;
    Eigen::Vector3d d;
  };
  Eigen::Vector3i cellOf(const Eigen::Vector3d& p) const {
    return (p / cell_).array().floor().cast<int>();
  }
  static std::uint64_t pack(const Eigen::Vector3i& c) {
    auto part = [](int v) { return static_cast<std::uint64_t>(static_cast<std::uint32_t>(v + (1 << 20)) & 0x1fffffu); };
    return part(c.x()) | (part(c.y()) << 21) | (part(c.z()) << 42);
  }
  std::uint64_t key(const Eigen::Vector3d& p) const { return pack(cellOf(p)); }

  double cell_;
  std::unordered_map<std::uint64_t, std::vector<Node>> buckets_;
};

/// The wisp whose master root is nearest `p`, or -1 when there are no masters.
std::int32_t nearestRoot(const StrandSet& paths, const Eigen::Vector3d& p) {
  std::int32_t best = -1;
  double bestDistance = std::numeric_limits<double>::infinity();
  for (std::size_t s = 0; s < paths.strandCount(); ++s) {
    if (paths.size(s) == 0) continue;
    const double d = (*paths.begin(s) - p).squaredNorm();
    if (d < bestDistance) {
      bestDistance = d;
      best = static_cast<std::int32_t>(s);
    }
  }
  return best;
}

/// Mean distance from the curve of the master's nodes within the curve's arc length of its root.
double meanDistanceAlong(const StrandSet& paths, std::size_t wisp, const std::vector<Eigen::Vector3d>& curve,
                         double length) {
  const Eigen::Vector3d* p = paths.begin(wisp);
  double sum = 0.0, travelled = 0.0;
  std::size_t count = 0;
  for (std::size_t k = 0; k < paths.size(wisp); ++k) {
    if (k > 0) travelled += (p[k] - p[k - 1]).norm();
    if (travelled > length) break;
    sum += distanceToPolyline(p[k], curve);
    ++count;
  }
  return count > 0 ? sum / static_cast<double>(count) : 0.0;
}

}  // namespace

std::vector<CurveFidelity> measureCurveFidelity(const std::vector<CurveGeometry>& curves,
                                                const StrandSet& paths,
                                                const std::vector<std::int32_t>& curveWisp,
                                                const FidelityOptions& options) {
  const DirectedNodes nodes(paths, options.tolerance);
  const double cosAngle = std::cos(options.maxAngleDegrees * std::numbers::pi / 180.0);
  std::vector<std::uint8_t> rootedAtCurve(paths.strandCount(), 0);
  for (std::size_t c = 0; c < curves.size(); ++c) {
    if (curves[c].type == CurveType::Ponytail || c >= curveWisp.size()) continue;
    const std::int32_t w = curveWisp[c];
    if (w >= 0 && static_cast<std::size_t>(w) < rootedAtCurve.size()) rootedAtCurve[static_cast<std::size_t>(w)] = 1;
  }

  std::vector<CurveFidelity> out;
  out.reserve(curves.size());
  for (std::size_t c = 0; c < curves.size(); ++c) {
    const CurveGeometry& g = curves[c];
    CurveFidelity f;
    f.curve = static_cast<std::int32_t>(c);
    f.type = g.type;
    f.length = polylineLength(g.points);
    if (g.type == CurveType::Ponytail) {
      for (std::size_t w = 0; w < paths.strandCount(); ++w) {
        if (rootedAtCurve[w] || paths.size(w) == 0) continue;
        const Eigen::Vector3d& root = *paths.begin(w);
        // The ponytail whose tie is nearest this root is the one whose scalp band pulls it.
        std::size_t nearest = c;
        for (std::size_t o = 0; o < curves.size(); ++o) {
          if (curves[o].type == CurveType::Ponytail &&
              (curves[o].tiePoint - root).squaredNorm() < (curves[nearest].tiePoint - root).squaredNorm()) {
            nearest = o;
          }
        }
        if (nearest != c) continue;
        ++f.tieMasters;
        if (passesThroughTie(paths.begin(w), paths.size(w), g.tiePoint, options.tieRadius)) f.throughTie += 1.0;
      }
      if (f.tieMasters > 0) f.throughTie /= static_cast<double>(f.tieMasters);
      out.push_back(f);
      continue;
    }
    if (g.points.empty()) {
      out.push_back(f);
      continue;
    }
    f.wisp = c < curveWisp.size() ? curveWisp[c] : -1;
    if (f.wisp < 0 || static_cast<std::size_t>(f.wisp) >= paths.strandCount()) f.wisp = nearestRoot(paths, g.points.front());
    if (f.wisp >= 0) f.meanDistance = meanDistanceAlong(paths, static_cast<std::size_t>(f.wisp), g.points, f.length);
    double followed = 0.0;
    for (std::size_t i = 1; i < g.points.size(); ++i) {
      const Eigen::Vector3d d = g.points[i] - g.points[i - 1];
      const double l = d.norm();
      if (!(l > 0.0)) continue;
      if (nodes.followed(0.5 * (g.points[i] + g.points[i - 1]), d / l, options.tolerance, cosAngle)) followed += l;
    }
    f.followedShare = f.length > 0.0 ? std::min(1.0, followed / f.length) : 0.0;
    out.push_back(f);
  }
  return out;
}

}  // namespace hf
