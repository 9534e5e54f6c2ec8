// SPDX-License-Identifier: GPL-3.0-or-later
#include "hf/constraints/constraint_set.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <optional>
#include <sstream>
#include <utility>

namespace hf {
namespace {

/// Length (metres) below which a ponytail scalp vector has no direction and sets no constraint.
constexpr double kMinScalpVector = 1e-9;

/// Per-node candidate while the constraints are gathered.
struct Candidate {
  float distance = std::numeric_limits<float>::infinity();
  Eigen::Vector3f vector = Eigen::Vector3f::Zero();
  std::int32_t curve = -1;
  bool straight = false;  // straight-like (tangent) constraints win over ponytail scalp ones
  std::optional<Eigen::Vector3f> shared;  // the first curve's vector at a node two curves tie on
};

/// Distances (in cells) this close count as a tie between two curves.
constexpr double kTieCells = 1e-3;

/// §2.1.1: tangent vectors near the polyline, magnitude falling from start to end.
/// The part [t0, t1] of the segment a + t (b - a), t in [0, 1], inside the box [lo, hi]
/// (Liang-Barsky), or nullopt when it misses the box.
std::optional<std::pair<double, double>> clipToBox(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                                   const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  double t0 = 0.0, t1 = 1.0;
  for (int axis = 0; axis < 3; ++axis) {
    const double d = b[axis] - a[axis];
    if (d == 0.0) {
      if (a[axis] < lo[axis] || a[axis] > hi[axis]) return std::nullopt;
      continue;
    }
    double enter = (lo[axis] - a[axis]) / d, leave = (hi[axis] - a[axis]) / d;
    if (enter > leave) std::swap(enter, leave);
    t0 = std::max(t0, enter);
    t1 = std::min(t1, leave);
    if (!(t0 <= t1)) return std::nullopt;
  }
  return std::pair{t0, t1};
}

/// Walks one polyline and reports, for `curve`, the nodes it reached in `reached`.
void addTangentConstraints(const std::vector<Eigen::Vector3d>& line, std::int32_t curve,
                           const HeadSamples& samples, const ConstraintOptions& options,
                           std::vector<Candidate>& candidates, std::int64_t& reached) {
  const Grid& grid = samples.grid();
  const double radius = options.radiusCells * grid.cell;
  const auto tie = static_cast<float>(kTieCells * grid.cell);
  std::vector<double> arc(line.size(), 0.0);
  for (std::size_t i = 1; i < line.size(); ++i) arc[i] = arc[i - 1] + (line[i] - line[i - 1]).norm();
  const double total = arc.back() > 0.0 ? arc.back() : 1.0;
  // Walk the polyline at no more than half a cell so no node near it is skipped; only the part
  // of each segment within `radius` of the grid's box can reach a node, so the walk (and every
  // index computed from it) stays inside the box however far the curve goes.
  const double step = 0.5 * grid.cell;
  const Eigen::Vector3d boxLo = grid.origin - Eigen::Vector3d::Constant(radius);
  const Eigen::Vector3d boxHi = grid.extent() + Eigen::Vector3d::Constant(radius);
  for (std::size_t i = 0; i + 1 < line.size(); ++i) {
    const Eigen::Vector3d a = line[i], b = line[i + 1];
    const double len = (b - a).norm();
    if (!(len > 0.0) || !std::isfinite(len)) continue;
    const auto inside = clipToBox(a, b, boxLo, boxHi);
    if (!inside) continue;
    const Eigen::Vector3d tangent = (b - a) / len;
    // The pieces of the whole segment, walked from the first to the last one in the box. A
    // segment too long to number its pieces exactly is walked over its clipped part alone.
    constexpr double kMaxPieces = 1e15;
    double pieces = std::max(1.0, std::ceil(len / step));
    double tFrom = 0.0, tSpan = 1.0;
    if (pieces > kMaxPieces) {
      tFrom = inside->first;
      tSpan = inside->second - inside->first;
      if (!(tSpan > 0.0)) continue;
      pieces = std::max(1.0, std::ceil(tSpan * len / step));
    }
    const auto first = static_cast<std::int64_t>(std::floor((inside->first - tFrom) / tSpan * pieces));
    const auto last = static_cast<std::int64_t>(std::min(pieces, std::ceil((inside->second - tFrom) / tSpan * pieces)));
    for (std::int64_t piece = std::max<std::int64_t>(0, first); piece <= last; ++piece) {
      const double t = tFrom + tSpan * (static_cast<double>(piece) / pieces);
      const Eigen::Vector3d q = a + t * (b - a);
      const double u = (arc[i] + t * len) / total;
      const double magnitude = options.startMagnitude + u * (options.endMagnitude - options.startMagnitude);
      const Eigen::Vector3d lo = (q - grid.origin).array() / grid.cell - radius / grid.cell;
      const Eigen::Vector3d hi = (q - grid.origin).array() / grid.cell + radius / grid.cell;
      for (int k = std::max(0, static_cast<int>(std::ceil(lo.z()))); k <= std::min(grid.dims[2] - 1, static_cast<int>(std::floor(hi.z()))); ++k) {
        for (int j = std::max(0, static_cast<int>(std::ceil(lo.y()))); j <= std::min(grid.dims[1] - 1, static_cast<int>(std::floor(hi.y()))); ++j) {
          for (int n = std::max(0, static_cast<int>(std::ceil(lo.x()))); n <= std::min(grid.dims[0] - 1, static_cast<int>(std::floor(hi.x()))); ++n) {
            const std::int64_t index = grid.index(n, j, k);
            if (samples.blocked(index)) continue;
            const auto d = static_cast<float>((grid.position(n, j, k) - q).norm());
            if (d > radius) continue;
            ++reached;
            Candidate& c = candidates[static_cast<std::size_t>(index)];
            const Eigen::Vector3f v = (magnitude * tangent).cast<float>();
            if (c.straight && c.curve != curve && std::abs(d - c.distance) <= tie) {
              // Halfway between two curves (a parting one cell wide, two mirrored curves): both
              // count. Which one won used to depend on their order and rounding, and the hair
              // rooted at the other one, reading the winner's vectors, left its own curve.
              if (!c.shared) c.shared = c.vector;
              c.vector = 0.5f * (*c.shared + v);
              c.curve = std::min(c.curve, curve);
              c.distance = std::min(c.distance, d);
              continue;
            }
            if (!c.straight || d <= c.distance) c = Candidate{d, v, curve, true, std::nullopt};
          }
        }
      }
    }
  }
}

}  // namespace

ConstraintSet buildConstraints(const std::vector<CurveGeometry>& curves, const HeadSamples& samples,
                               const ConstraintOptions& options) {
  const Grid& grid = samples.grid();
  std::vector<Candidate> candidates(static_cast<std::size_t>(grid.nodeCount()));
  std::vector<std::int64_t> reached(curves.size(), 0);

  // §2.1.2: every scalp-adjacent node points at the tie point O of its nearest ponytail.
  std::vector<std::pair<Eigen::Vector3d, std::int32_t>> ties;
  for (std::size_t c = 0; c < curves.size(); ++c) {
    if (curves[c].type == CurveType::Ponytail) ties.emplace_back(curves[c].tiePoint, static_cast<std::int32_t>(c));
  }
  if (!ties.empty()) {
    const double band = options.scalpBand > 0.0 ? options.scalpBand : grid.cell;
    // The points of the sketched (straight and curl) curves, whose neighbourhood they keep.
    std::vector<Eigen::Vector3d> sketched;
    for (const auto& curve : curves) {
      if (curve.type != CurveType::Ponytail) sketched.insert(sketched.end(), curve.points.begin(), curve.points.end());
    }
    const double clearance2 = options.curveClearance * options.curveClearance;
    auto nearSketched = [&](const Eigen::Vector3d& g) {
      return std::any_of(sketched.begin(), sketched.end(), [&](const Eigen::Vector3d& p) { return (p - g).squaredNorm() < clearance2; });
    };
    for (std::int64_t index = 0; index < grid.nodeCount(); ++index) {
      if (samples.blocked(index) || samples.scalpDistance(index) > band) continue;
      const Eigen::Vector3d g = grid.position(index);
      if (nearSketched(g)) continue;
      std::size_t nearest = 0;
      for (std::size_t t = 1; t < ties.size(); ++t) {
        if ((ties[t].first - g).squaredNorm() < (ties[nearest].first - g).squaredNorm()) nearest = t;
      }
      Eigen::Vector3d v = ties[nearest].first - g;
      if (!(v.norm() > kMinScalpVector)) continue;
      v.normalize();
      const Eigen::Vector3d n = samples.scalpNormal(index).cast<double>();
      if (v.dot(n) < 0.0) {
        v -= v.dot(n) * n;  // pointing into the head: keep its tangential part
        if (!(v.norm() > kMinScalpVector)) continue;
        v.normalize();
      }
      ++reached[static_cast<std::size_t>(ties[nearest].second)];
      Candidate& cand = candidates[static_cast<std::size_t>(index)];
      cand.vector = (options.ponytailMagnitude * v).cast<float>();
      cand.curve = ties[nearest].second;
      cand.distance = samples.scalpDistance(index);
    }
  }
  // Straight curves, curl centre curves and ponytail tails.
  for (std::size_t c = 0; c < curves.size(); ++c) {
    addTangentConstraints(curves[c].points, static_cast<std::int32_t>(c), samples, options, candidates, reached[c]);
  }

  ConstraintSet set;
  set.grid = grid;
  set.reached = std::move(reached);
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    if (candidates[i].curve < 0) continue;
    set.nodes.push_back(static_cast<std::int64_t>(i));
    set.vectors.push_back(candidates[i].vector);
    set.curves.push_back(candidates[i].curve);
  }
  return set;
}

Expected<void> checkEveryCurveConstrains(const ConstraintSet& set, const std::string& prefix) {
  for (std::size_t i = 0; i < set.reached.size(); ++i) {
    if (set.reached[i] > 0) continue;
    const Eigen::Vector3d lo = set.grid.origin, hi = set.grid.extent();
    std::ostringstream box;
    box << std::setprecision(3) << "[" << lo.x() << ", " << hi.x() << "] x [" << lo.y() << ", " << hi.y()
        << "] x [" << lo.z() << ", " << hi.z() << "] m";
    return makeError(ErrorCode::BadDocument,
                     prefix + "[" + std::to_string(i) + "]: sets no constraint: no point of it lies in the field grid " +
                         box.str() + " outside the head (move it next to the scalp, or raise grid.padding)");
  }
  return {};
}

}  // namespace hf
