// SPDX-License-Identifier: GPL-3.0-or-later
#include "hf/strands/ponytail.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <numeric>

namespace hf {
namespace {

/// Length (metres) below which a tail segment or direction has none.
constexpr double kMinSegment = 1e-12;

/// A tie: O, the tail's first direction and an orthonormal basis of the tie plane.
struct Tie {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitY();
  Eigen::Vector3d e1 = Eigen::Vector3d::UnitX(), e2 = Eigen::Vector3d::UnitZ();
};

/// Two unit vectors completing `n` (unit) to an orthonormal basis.
void planeBasis(const Eigen::Vector3d& n, Eigen::Vector3d& e1, Eigen::Vector3d& e2) {
  const Eigen::Vector3d helper = std::abs(n.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  e1 = (helper - helper.dot(n) * n).normalized();
  e2 = n.cross(e1);
}

/// The tie of a ponytail curve, or nullopt for another curve or a tail without length.
std::optional<Tie> tieOf(const CurveGeometry& curve) {
  if (curve.type != CurveType::Ponytail || curve.points.size() < 2) return std::nullopt;
  const Eigen::Vector3d d = curve.points[1] - curve.points[0];
  if (!(d.norm() > kMinSegment)) return std::nullopt;
  Tie tie;
  tie.centre = curve.points[0];
  tie.normal = d.normalized();
  planeBasis(tie.normal, tie.e1, tie.e2);
  return tie;
}

/// Arc length from the root at every node.
std::vector<double> arcLengths(const Eigen::Vector3d* p, std::size_t n) {
  std::vector<double> arc(n, 0.0);
  for (std::size_t k = 1; k < n; ++k) arc[k] = arc[k - 1] + (p[k] - p[k - 1]).norm();
  return arc;
}

/// Arc length at a fractional node index.
double arcAt(const std::vector<double>& arc, double index) {
  const auto k = static_cast<std::size_t>(std::floor(index));
  if (k + 1 >= arc.size()) return arc.back();
  return arc[k] + (index - static_cast<double>(k)) * (arc[k + 1] - arc[k]);
}

/// How far (0 to 1) a node at arc length `s` is drawn into the bundle whose crossing is at
/// `crossing`: 0 up to `fadeIn` before it (and at the root), a smoothstep to 1 at it, 1 after.
/// `from` (when given) starts the fade later: where a member's root lies along its master.
double fadeWeight(double s, double crossing, double fadeIn, double from = 0.0) {
  if (s >= crossing) return 1.0;
  const double start = std::max(from, crossing - fadeIn);
  if (s <= start) return 0.0;
  const double x = (s - start) / (crossing - start);
  return x * x * (3.0 - 2.0 * x);
}

/// Shirley and Chiu's concentric map of the square [-1, 1]^2 onto the unit disc (equal area).
Eigen::Vector2d squareToDisc(double a, double b) {
  if (a == 0.0 && b == 0.0) return Eigen::Vector2d::Zero();
  constexpr double kQuarterPi = 0.25 * std::numbers::pi;
  double r = 0.0, phi = 0.0;
  if (std::abs(a) > std::abs(b)) {
    r = a;
    phi = kQuarterPi * (b / a);
  } else {
    r = b;
    phi = 2.0 * kQuarterPi - kQuarterPi * (a / b);
  }
  return {r * std::cos(phi), r * std::sin(phi)};
}

/// How each master passes a tie: the tie's index (-1 for none), the node index (fractional)
/// where its approach ends, that point, and the arc length from the root to it.
struct Passage {
  int tie = -1;
  double index = 0.0;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  double arc = 0.0;
};

/// The tail's point, unit direction and arc length at every vertex of `tail`.
struct TailFrame {
  std::vector<Eigen::Vector3d> points, tangents;
  std::vector<double> arc;
  std::size_t curve = 0;  ///< index of the ponytail curve
};

TailFrame tailFrame(const std::vector<Eigen::Vector3d>& tail) {
  TailFrame f;
  for (std::size_t i = 0; i + 1 < tail.size(); ++i) {
    const Eigen::Vector3d d = tail[i + 1] - tail[i];
    if (!(d.norm() > kMinSegment)) continue;
    f.points.push_back(tail[i]);
    f.tangents.push_back(d.normalized());
    f.arc.push_back(f.arc.empty() ? 0.0 : f.arc.back() + (f.points.back() - f.points[f.points.size() - 2]).norm());
  }
  return f;
}

/// The master's passage of one tie: the first crossing of the tie plane within `radius` of O
/// (its approach ends there); else, when it joins the tail lower down (crosses the plane
/// normal to the tail at one of the tail's first vertices within `joinLength` of O, within
/// `radius` of it), its node nearest O before it joins.
std::optional<Passage> passageOf(const Eigen::Vector3d* p, std::size_t n, const Tie& tie,
                                 const TailFrame& frame, const PonytailOptions& options) {
  if (const auto hit = crossPlane(p, n, tie.centre, tie.normal, options.captureRadius)) {
    return Passage{0, hit->index, hit->point, 0.0};
  }
  for (std::size_t i = 1; i < frame.points.size() && frame.arc[i] <= options.joinLength; ++i) {
    const auto hit = crossPlane(p, n, frame.points[i], frame.tangents[i], options.captureRadius);
    if (!hit) continue;
    std::size_t nearest = 0;
    for (std::size_t k = 1; k <= static_cast<std::size_t>(hit->index); ++k) {
      if ((p[k] - tie.centre).squaredNorm() < (p[nearest] - tie.centre).squaredNorm()) nearest = k;
    }
    if (nearest == 0) return std::nullopt;  // rooted at the tie: nothing to gather
    return Passage{0, static_cast<double>(nearest), p[nearest], 0.0};
  }
  return std::nullopt;
}

std::vector<Passage> passages(const StrandSet& masters, const std::vector<Tie>& ties,
                              const std::vector<TailFrame>& frames, const PonytailOptions& options) {
  std::vector<Passage> out(masters.strandCount());
  for (std::size_t w = 0; w < masters.strandCount(); ++w) {
    for (std::size_t t = 0; t < ties.size() && out[w].tie < 0; ++t) {
      auto pass = passageOf(masters.begin(w), masters.size(w), ties[t], frames[t], options);
      if (!pass) continue;
      out[w] = *pass;
      out[w].tie = static_cast<int>(t);
      out[w].arc = arcAt(arcLengths(masters.begin(w), masters.size(w)), pass->index);
    }
  }
  return out;
}

/// `count` points every `step` of arc length along the polyline `points` from its first point,
/// the polyline extended along its last direction when it is too short.
std::vector<Eigen::Vector3d> resampleEvery(std::vector<Eigen::Vector3d> points, double step, std::size_t count) {
  std::vector<double> arc = arcLengths(points.data(), points.size());
  const double need = step * static_cast<double>(count > 0 ? count - 1 : 0);
  if (arc.back() < need) {
    Eigen::Vector3d dir = points.size() > 1 ? Eigen::Vector3d(points.back() - points[points.size() - 2])
                                            : Eigen::Vector3d::UnitY();
    if (!(dir.norm() > kMinSegment)) dir = Eigen::Vector3d::UnitY();
    points.push_back(points.back() + (need - arc.back() + step) * dir.normalized());
    arc.push_back(need + step);
  }
  std::vector<Eigen::Vector3d> out;
  out.reserve(count);
  std::size_t i = 0;
  for (std::size_t k = 0; k < count; ++k) {
    const double s = step * static_cast<double>(k);
    while (i + 2 < points.size() && arc[i + 1] < s) ++i;
    const double len = arc[i + 1] - arc[i];
    const double u = len > 0.0 ? std::clamp((s - arc[i]) / len, 0.0, 1.0) : 0.0;
    out.push_back(points[i] + u * (points[i + 1] - points[i]));
  }
  return out;
}

/// The frames of the ponytail tails, in the order of tiesOf.
std::vector<TailFrame> framesOf(const std::vector<CurveGeometry>& curves) {
  std::vector<TailFrame> frames;
  for (std::size_t c = 0; c < curves.size(); ++c) {
    if (!tieOf(curves[c])) continue;
    frames.push_back(tailFrame(curves[c].points));
    frames.back().curve = c;
  }
  return frames;
}

std::vector<Tie> tiesOf(const std::vector<CurveGeometry>& curves) {
  std::vector<Tie> ties;
  for (const CurveGeometry& curve : curves) {
    if (auto tie = tieOf(curve)) ties.push_back(*tie);
  }
  return ties;
}

/// Bundle radius of a tie through which `through` of `total` masters pass.
double bundleRadius(const PonytailOptions& options, std::size_t through, std::size_t total) {
  if (total == 0) return 0.0;
  return options.fullHeadRadius * std::sqrt(static_cast<double>(through) / static_cast<double>(total));
}

/// The nearest point to `p` on the polyline segments [from, to) of `m`, as a fractional index.
double nearestIndex(const Eigen::Vector3d* m, std::size_t from, std::size_t to, const Eigen::Vector3d& p) {
  double best = std::numeric_limits<double>::infinity(), bestIndex = static_cast<double>(from);
  for (std::size_t k = from; k < to; ++k) {
    const Eigen::Vector3d d = m[k + 1] - m[k];
    const double len2 = d.squaredNorm();
    const double u = len2 > 0.0 ? std::clamp((p - m[k]).dot(d) / len2, 0.0, 1.0) : 0.0;
    const double dist = (m[k] + u * d - p).squaredNorm();
    if (dist < best) {
      best = dist;
      bestIndex = static_cast<double>(k) + u;
    }
  }
  return bestIndex;
}

Eigen::Vector3d pointAt(const Eigen::Vector3d* m, std::size_t n, double index) {
  const auto k = static_cast<std::size_t>(std::floor(index));
  if (k + 1 >= n) return m[n - 1];
  const double u = index - static_cast<double>(k);
  return m[k] + u * (m[k + 1] - m[k]);
}

}  // namespace

std::optional<PlaneCrossing> crossPlane(const Eigen::Vector3d* strand, std::size_t size,
                                        const Eigen::Vector3d& centre, const Eigen::Vector3d& normal,
                                        double radius) {
  for (std::size_t k = 0; k + 1 < size; ++k) {
    const double s0 = (strand[k] - centre).dot(normal), s1 = (strand[k + 1] - centre).dot(normal);
    if (!(s0 < 0.0 && s1 >= 0.0)) continue;
    const double u = -s0 / (s1 - s0);
    const Eigen::Vector3d q = strand[k] + u * (strand[k + 1] - strand[k]);
    if ((q - centre).norm() <= radius) return PlaneCrossing{static_cast<double>(k) + u, q};
  }
  return std::nullopt;
}

StrandSet gatherPonytailMasters(const StrandSet& masters, const std::vector<CurveGeometry>& curves,
                                const HeadSamples& samples, const PonytailOptions& options) {
  const std::vector<Tie> ties = tiesOf(curves);
  if (ties.empty() || masters.strandCount() == 0) return masters;
  const std::vector<TailFrame> frames = framesOf(curves);
  const std::vector<Passage> pass = passages(masters, ties, frames, options);
  // Each master's place in its tie's disc.
  std::vector<Eigen::Vector3d> target(masters.strandCount(), Eigen::Vector3d::Zero());
  for (std::size_t t = 0; t < ties.size(); ++t) {
    const Tie& tie = ties[t];
    std::vector<std::size_t> ids;
    for (std::size_t w = 0; w < pass.size(); ++w) {
      if (pass[w].tie == static_cast<int>(t)) ids.push_back(w);
    }
    if (ids.empty()) continue;
    const double radius = bundleRadius(options, ids.size(), masters.strandCount());
    // The ribbon's axes: principal axes of the approach ends in the tie plane.
    std::vector<Eigen::Vector2d> q(ids.size());
    Eigen::Vector2d mean = Eigen::Vector2d::Zero();
    for (std::size_t i = 0; i < ids.size(); ++i) {
      const Eigen::Vector3d d = pass[ids[i]].point - tie.centre;
      q[i] = {d.dot(tie.e1), d.dot(tie.e2)};
      mean += q[i];
    }
    mean /= static_cast<double>(ids.size());
    Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
    for (const auto& v : q) cov += (v - mean) * (v - mean).transpose();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eigen(cov);
    const Eigen::Vector2d major = eigen.eigenvectors().col(1), minor = eigen.eigenvectors().col(0);
    const Eigen::Vector3d u = major.x() * tie.e1 + major.y() * tie.e2;
    const Eigen::Vector3d v = minor.x() * tie.e1 + minor.y() * tie.e2;
    // Columns along the width, rows along the depth, equal counts: the square [-1, 1]^2.
    std::vector<std::size_t> order(ids.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    auto along = [&](const Eigen::Vector2d& axis) {
      return [&q, axis](std::size_t a, std::size_t b) { return q[a].dot(axis) < q[b].dot(axis); };
    };
    std::stable_sort(order.begin(), order.end(), along(major));
    const auto count = static_cast<double>(ids.size());
    const auto columns = static_cast<std::size_t>(std::max(1.0, std::round(std::sqrt(count))));
    for (std::size_t j = 0; j < columns; ++j) {
      const std::size_t from = j * ids.size() / columns, to = (j + 1) * ids.size() / columns;
      std::stable_sort(order.begin() + static_cast<std::ptrdiff_t>(from),
                       order.begin() + static_cast<std::ptrdiff_t>(to), along(minor));
      for (std::size_t i = from; i < to; ++i) {
        const double a = 2.0 * (static_cast<double>(j) + 0.5) / static_cast<double>(columns) - 1.0;
        const double b = 2.0 * (static_cast<double>(i - from) + 0.5) / static_cast<double>(to - from) - 1.0;
        const Eigen::Vector2d disc = radius * squareToDisc(a, b);
        target[ids[order[i]]] = tie.centre + disc.x() * u + disc.y() * v;
      }
    }
  }
  StrandSet out;
  out.points.reserve(masters.pointCount());
  std::vector<Eigen::Vector3d> path;
  for (std::size_t w = 0; w < masters.strandCount(); ++w) {
    const Eigen::Vector3d* p = masters.begin(w);
    const std::size_t n = masters.size(w);
    path.assign(p, p + n);
    if (pass[w].tie >= 0) {
      const Passage& at = pass[w];
      const auto t = static_cast<std::size_t>(at.tie);
      const std::vector<double> arc = arcLengths(p, n);
      const double step = arc.back() / static_cast<double>(n - 1);
      // The approach, drawn into the disc; then the tail's curve, at the master's offset in
      // the disc carried along it by the rotation from each tail segment to the next.
      const Eigen::Vector3d move = target[w] - at.point;
      path.clear();
      for (std::size_t k = 0; static_cast<double>(k) < at.index; ++k) {
        path.push_back(p[k] + (k == 0 ? 0.0 : fadeWeight(arc[k], at.arc, options.fadeIn)) * move);
      }
      path.push_back(target[w]);
      const TailFrame& frame = frames[t];
      Eigen::Vector3d offset = target[w] - ties[t].centre;
      for (std::size_t i = 1; i < frame.points.size(); ++i) {
        offset = Eigen::Quaterniond::FromTwoVectors(frame.tangents[i - 1], frame.tangents[i]) * offset;
        path.push_back(frame.points[i] + offset);
      }
      path.push_back(curves[frame.curve].points.back() + offset);
      path = resampleEvery(std::move(path), step, n);
      for (std::size_t k = 1; k < path.size(); ++k) path[k] = samples.pushOut(path[k], options.clearance);
    }
    out.add(path, masters.wisp[w], masters.master[w] != 0, masters.stop[w]);
  }
  return out;
}

StrandSet gatherPonytailMembers(const StrandSet& members, const StrandSet& masters,
                                const std::vector<CurveGeometry>& curves, const HeadSamples& samples,
                                const PonytailOptions& options) {
  const std::vector<Tie> ties = tiesOf(curves);
  if (ties.empty() || members.strandCount() == 0) return members;
  const std::vector<Passage> pass = passages(masters, ties, framesOf(curves), options);
  std::vector<std::size_t> through(ties.size(), 0);
  for (const Passage& p : pass) {
    if (p.tie >= 0) ++through[static_cast<std::size_t>(p.tie)];
  }
  std::vector<std::vector<double>> arcs(masters.strandCount());
  for (std::size_t w = 0; w < masters.strandCount(); ++w) {
    if (pass[w].tie >= 0) arcs[w] = arcLengths(masters.begin(w), masters.size(w));
  }
  auto masterOf = [&](std::size_t s) -> int {
    const std::int32_t w = members.wisp[s];
    if (w < 0 || static_cast<std::size_t>(w) >= masters.strandCount()) return -1;
    return pass[static_cast<std::size_t>(w)].tie >= 0 && masters.size(static_cast<std::size_t>(w)) >= 2 ? w : -1;
  };
  // Each member node's master point (fractional index): buildMembers offsets member node k
  // from the master's path at index k plus a shift, so node k's master point is k plus the
  // shift measured where the member starts to be drawn in (its nearest master point there).
  // It moves on one segment per node, however the member winds round a bend of the master.
  constexpr double kShiftWindow = 6.0;  // segments searched either side for that shift
  constexpr double kLongestSegment = 1.5;  // steps
  std::vector<double> along(members.pointCount(), 0.0);
  std::vector<double> rootAlong(members.strandCount(), 0.0);  // arc length of the root's master point
  std::vector<double> sum(masters.strandCount(), 0.0);
  std::vector<std::size_t> samplesAtTie(masters.strandCount(), 0);
  for (std::size_t s = 0; s < members.strandCount(); ++s) {
    const int w = masterOf(s);
    if (w < 0) continue;
    const auto mw = static_cast<std::size_t>(w);
    const std::vector<double>& arc = arcs[mw];
    const std::size_t segments = masters.size(mw) - 1;
    const double step = arc.back() / static_cast<double>(segments);
    const Eigen::Vector3d* m = masters.begin(mw);
    const Eigen::Vector3d* p = members.begin(s);
    const std::size_t n = members.size(s);
    const double fadeStart = std::max(0.0, pass[mw].arc - options.fadeIn);
    std::size_t k0 = 1;
    while (k0 + 1 < n && k0 < segments && arc[k0] < fadeStart) ++k0;
    double shift = 0.0;
    if (k0 < n) {
      const double at = std::min(static_cast<double>(k0), static_cast<double>(segments));
      const auto from = static_cast<std::size_t>(std::max(0.0, at - kShiftWindow));
      const auto to = std::min(segments, static_cast<std::size_t>(at + kShiftWindow));
      shift = nearestIndex(m, std::min(from, segments - 1), std::max(to, from + 1), p[k0]) - static_cast<double>(k0);
    }
    rootAlong[s] = arcAt(arc, std::clamp(shift, 0.0, static_cast<double>(segments)));
    for (std::size_t k = 1; k < n; ++k) {
      const double index = std::clamp(static_cast<double>(k) + shift, 0.0, static_cast<double>(segments));
      along[members.offsets[s] + k] = index;
      if (std::abs(arcAt(arc, index) - pass[mw].arc) <= step) {
        sum[mw] += (p[k] - pointAt(m, segments + 1, index)).squaredNorm();
        ++samplesAtTie[mw];
      }
    }
  }
  StrandSet out;
  out.points.reserve(members.pointCount());
  std::vector<Eigen::Vector3d> pts;
  for (std::size_t s = 0; s < members.strandCount(); ++s) {
    const Eigen::Vector3d* p = members.begin(s);
    pts.assign(p, p + members.size(s));
    const int w = masterOf(s);
    if (w >= 0 && samplesAtTie[static_cast<std::size_t>(w)] > 0) {
      const auto mw = static_cast<std::size_t>(w);
      const auto tie = static_cast<std::size_t>(pass[mw].tie);
      const double target = bundleRadius(options, through[tie], masters.strandCount()) /
                            std::sqrt(static_cast<double>(through[tie]));
      const double rms = std::sqrt(sum[mw] / static_cast<double>(samplesAtTie[mw]));
      const double scale = rms > target ? target / rms : 1.0;
      const Eigen::Vector3d* m = masters.begin(mw);
      const double step = arcs[mw].back() / static_cast<double>(masters.size(mw) - 1);
      for (std::size_t k = 1; k < pts.size(); ++k) {
        const double index = along[members.offsets[s] + k];
        // Drawn in from the member's own root too, over at least `fadeIn` of its length.
        const double fromRoot = fadeWeight(static_cast<double>(k) * step, options.fadeIn, options.fadeIn);
        const double weight =
            std::min(fromRoot, fadeWeight(arcAt(arcs[mw], index), pass[mw].arc, options.fadeIn, rootAlong[s]));
        if (weight <= 0.0) continue;
        const Eigen::Vector3d onMaster = pointAt(m, masters.size(mw), index);
        const double keep = 1.0 - (1.0 - scale) * weight;
        pts[k] = samples.pushOut(onMaster + keep * (p[k] - onMaster), options.clearance);
      }
      // Where buildMembers swung a member round the master's turn at the tie faster than the
      // narrowing could take back (near the root), no segment stays longer than 1.5 steps: each
      // node is drawn toward the one before it, so the excess is taken up over a few nodes.
      for (std::size_t k = 1; k < pts.size(); ++k) {
        const Eigen::Vector3d d = pts[k] - pts[k - 1];
        if (d.norm() > kLongestSegment * step) {
          pts[k] = samples.pushOut(pts[k - 1] + kLongestSegment * step * d.normalized(), options.clearance);
        }
      }
    }
    out.add(pts, members.wisp[s], members.master[s] != 0, members.stop[s]);
  }
  return out;
}

bool passesThroughTie(const Eigen::Vector3d* p, std::size_t n, const Eigen::Vector3d& tie, double radius) {
  if (n == 1) return (p[0] - tie).norm() <= radius;
  for (std::size_t k = 0; k + 1 < n; ++k) {
    const double index = nearestIndex(p + k, 0, 1, tie);
    if ((pointAt(p + k, 2, index) - tie).norm() <= radius) return true;
  }
  return false;
}

double shareThroughTie(const StrandSet& masters, const CurveGeometry& ponytail, double radius) {
  if (ponytail.type != CurveType::Ponytail || ponytail.points.empty() || masters.strandCount() == 0) return 0.0;
  std::size_t through = 0;
  for (std::size_t w = 0; w < masters.strandCount(); ++w) {
    through += passesThroughTie(masters.begin(w), masters.size(w), ponytail.points.front(), radius) ? 1 : 0;
  }
  return static_cast<double>(through) / static_cast<double>(masters.strandCount());
}

TailSection measureTailSection(const StrandSet& strands, const std::vector<Eigen::Vector3d>& tail,
                               double distance, double radius) {
  TailSection section;
  section.distance = distance;
  if (tail.size() < 2) return section;
  // The tail's point and direction at `distance`.
  Eigen::Vector3d centre = tail.back(), normal = (tail.back() - tail[tail.size() - 2]);
  double walked = 0.0;
  for (std::size_t i = 0; i + 1 < tail.size(); ++i) {
    const double len = (tail[i + 1] - tail[i]).norm();
    if (len > 0.0 && walked + len >= distance) {
      const double u = std::max(0.0, (distance - walked) / len);
      centre = tail[i] + u * (tail[i + 1] - tail[i]);
      normal = tail[i + 1] - tail[i];
      break;
    }
    walked += len;
  }
  if (!(normal.norm() > 0.0)) return section;
  normal.normalize();
  Eigen::Vector3d e1, e2;
  planeBasis(normal, e1, e2);
  std::vector<Eigen::Vector2d> q;
  for (std::size_t s = 0; s < strands.strandCount(); ++s) {
    if (const auto hit = crossPlane(strands.begin(s), strands.size(s), centre, normal, radius)) {
      const Eigen::Vector3d d = hit->point - centre;
      q.emplace_back(d.dot(e1), d.dot(e2));
    }
  }
  section.crossings = q.size();
  if (q.empty()) return section;
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const auto& v : q) mean += v;
  mean /= static_cast<double>(q.size());
  section.centreOffset = mean.norm();
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
  for (const auto& v : q) cov += (v - mean) * (v - mean).transpose();
  cov /= static_cast<double>(q.size());
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eigen(cov);
  section.width = 2.0 * std::sqrt(std::max(0.0, eigen.eigenvalues()(1)));
  section.depth = 2.0 * std::sqrt(std::max(0.0, eigen.eigenvalues()(0)));
  auto extent90 = [&](const Eigen::Vector2d& axis) {
    std::vector<double> x(q.size());
    for (std::size_t i = 0; i < q.size(); ++i) x[i] = (q[i] - mean).dot(axis);
    std::sort(x.begin(), x.end());
    auto at = [&](double f) {
      const double pos = f * static_cast<double>(x.size() - 1);
      const auto lo = static_cast<std::size_t>(std::floor(pos));
      const std::size_t hi = std::min(lo + 1, x.size() - 1);
      return x[lo] + (pos - static_cast<double>(lo)) * (x[hi] - x[lo]);
    };
    return at(0.95) - at(0.05);
  };
  section.width90 = extent90(eigen.eigenvectors().col(1));
  section.depth90 = extent90(eigen.eigenvectors().col(0));
  return section;
}

}  // namespace hf
