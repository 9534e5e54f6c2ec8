// SPDX-License-Identifier: GPL-3.0-or-later
#include "hf/strands/members.h"

#include <tbb/parallel_for.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "hf/assert.h"
#include "hf/exception.h"

namespace hf {
namespace {

/// Length below which a direction (a frame's tangent or normal, a master's first step along the
/// scalp, a path to a member node) is taken as none and a fallback is used.
constexpr double kMinDirection = 1e-12;
/// Length below which the scalp normal's part across the strand or the master's step along the
/// scalp is too short to give the first frame's normal or the scalp direction.
constexpr double kMinAcross = 1e-6;
/// Squared length below which a segment or reflection vector is zero in the double reflection.
constexpr double kMinReflectionSquared = 1e-24;
/// Length below which a blended frame vector has no direction (the node's frame is kept).
constexpr double kMinBlended = 1e-9;

/// Segments on either side of a node whose mean direction is the frame's tangent there.
/// Equation (3)'s plane R (through P_k and the midpoint of P_{k-1} and P_{k+1}) takes one on
/// each side. We take two: where growth slides along the scalp a master can turn by 45 degrees
/// at one node, and an offset of a few centimetres turned by an angle a moves its member node
/// by about |offset| a, so the turn is spread over four nodes instead of two.
constexpr std::size_t kFrameSpan = 2;
/// Longest step (in the path's mean segments) of a member near its root while its shift grows
/// in: where the master rises steeply from the scalp and bends, the ramp is lengthened (up to
/// kRampStretch times) until no step is longer.
constexpr double kRampStep = 1.75;
/// The ramp is lengthened to at most this many times its own length in segments.
constexpr double kRampStretch = 4.0;

/// Rotation-minimising frame along a polyline by double reflection (Wang et al. 2008), with
/// the tangent at each node averaged over kFrameSpan segments on either side.
struct Frames {
  std::vector<Eigen::Vector3d> tangent, normal, binormal;
};

Frames rotationMinimisingFrames(const Eigen::Vector3d* p, std::size_t n, const Eigen::Vector3d& hint) {
  Frames f;
  f.tangent.resize(n);
  f.normal.resize(n);
  f.binormal.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    Eigen::Vector3d t;
    if (n == 1) {
      t = hint;
    } else if (i == 0) {
      t = p[1] - p[0];
    } else if (i + 1 == n) {
      t = p[i] - p[i - 1];
    } else {
      // Mean direction of the h segments on either side of node i (fewer near the ends).
      const std::size_t h = std::min({kFrameSpan, i, n - 1 - i});
      t = Eigen::Vector3d::Zero();
      for (std::size_t j = i - h; j < i + h; ++j) t += (p[j + 1] - p[j]).normalized();
    }
    const double len = t.norm();
    f.tangent[i] = len > kMinDirection ? Eigen::Vector3d(t / len)
                                       : (i > 0 ? f.tangent[i - 1] : hint.normalized());
  }
  // Initial normal: the part of `hint` (the scalp normal) across the strand, else any.
  Eigen::Vector3d r = hint - hint.dot(f.tangent[0]) * f.tangent[0];
  if (r.norm() < kMinAcross) r = f.tangent[0].unitOrthogonal();
  f.normal[0] = r.normalized();
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const Eigen::Vector3d v1 = p[i + 1] - p[i];
    const double c1 = v1.squaredNorm();
    if (c1 < kMinReflectionSquared) {
      f.normal[i + 1] = f.normal[i];
      continue;
    }
    const Eigen::Vector3d rL = f.normal[i] - (2.0 / c1) * v1.dot(f.normal[i]) * v1;
    const Eigen::Vector3d tL = f.tangent[i] - (2.0 / c1) * v1.dot(f.tangent[i]) * v1;
    const Eigen::Vector3d v2 = f.tangent[i + 1] - tL;
    const double c2 = v2.squaredNorm();
    Eigen::Vector3d next =
        c2 < kMinReflectionSquared ? rL : Eigen::Vector3d(rL - (2.0 / c2) * v2.dot(rL) * v2);
    next -= next.dot(f.tangent[i + 1]) * f.tangent[i + 1];
    f.normal[i + 1] = next.normalized();
  }
  for (std::size_t i = 0; i < n; ++i) f.binormal[i] = f.tangent[i].cross(f.normal[i]);
  return f;
}

/// Where the straight path from a master node P to its member node P + o first gets deeper
/// than `depth` inside the head: the fraction t of o at that point (1 when it never does).
/// Sphere tracing on the interpolated distance, 1-Lipschitz up to the sampling error: no point
/// within (d + depth) of a point at distance d is deeper than `depth`.
double shallowFraction(const HeadSamples& samples, const Eigen::Vector3d& P,
                       const Eigen::Vector3d& o, double depth) {
  const double length = o.norm();
  if (!(length > kMinDirection)) return 1.0;
  const double minStep = 0.25 * depth / length;
  double t = 0.0, d = samples.distance(P);
  if (d < -depth) return 0.0;
  while (t < 1.0) {
    const double next = std::min(1.0, t + std::max((d + depth) / length, minStep));
    const double dNext = samples.distance(P + next * o);
    if (dNext < -depth) return t + (next - t) * (d + depth) / (d - dNext);  // linear in between
    t = next;
    d = dNext;
  }
  return 1.0;
}

/// How far (metres) to pull each node P_k + o_k of one member back toward P_k (the point of
/// the master's path it is offset from) before the push out of the head, or empty when no node
/// needs it.
///
/// The nearest surface point is a sound exit only for a node just under the surface. From
/// deeper, it can be on the far side of a thin feature from the master (a wisp beside the nose
/// had members pushed under it, 2 cm from their neighbours). So a node deeper than `depth`
/// needs the pull that keeps the straight path from its master no deeper than that
/// (`shallowFraction`), which leaves it on the master's side. The pulls are then spread along
/// the member so that they change by at most `rate` per node, which makes more nodes need a
/// pull of their own; that repeats until none grows. Node 0, the root, is never pulled.
std::vector<double> deepPulls(const HeadSamples& samples, const Eigen::Vector3d* P,
                              const std::vector<Eigen::Vector3d>& o,
                              const std::vector<double>& clear, double depth, double rate) {
  const std::size_t count = o.size();
  std::vector<double> need;  // per node, the least pull its own straight path asks for
  std::vector<std::uint8_t> traced;
  auto trace = [&](std::size_t k) {
    traced[k] = 1;
    need[k] = (1.0 - shallowFraction(samples, P[k], o[k], depth)) * o[k].norm();
  };
  for (std::size_t k = 1; k < count; ++k) {
    if (clear[k] > 0.0 && o[k].squaredNorm() < clear[k] * clear[k]) continue;
    if (samples.distance(P[k] + o[k]) >= -depth) continue;
    if (need.empty()) {
      need.assign(count, 0.0);
      traced.assign(count, 0);
    }
    trace(k);
  }
  if (need.empty()) return {};
  std::vector<double> pull;
  for (bool grew = true; grew;) {
    // pull_k = max_j (need_j - rate |k - j|): two sweeps of a 1-D distance transform.
    pull = need;
    for (std::size_t k = 2; k < count; ++k) pull[k] = std::max(pull[k], pull[k - 1] - rate);
    for (std::size_t k = count - 1; k-- > 1;) pull[k] = std::max(pull[k], pull[k + 1] - rate);
    grew = false;
    for (std::size_t k = 1; k < count; ++k) {
      if (pull[k] > 0.0 && !traced[k]) {
        trace(k);
        grew = grew || need[k] > pull[k];
      }
    }
  }
  return pull;
}

/// A member root's offset from its master root, split for equation (3) (see buildMembers).
struct RootOffset {
  double shift = 0.0;   ///< along the scalp in the master's direction, in master segments
  double a = 0.0, b = 0.0, t = 0.0;  ///< the rest, in the frame at the root (normal, binormal, tangent)
  Eigen::Vector3d along = Eigen::Vector3d::Zero();  ///< the shift's part of the root offset
  double alongLength = 0.0;                         ///< its length
  double rampNodes = 1.0;  ///< nodes over which the shift grows in, and `along` fades out (MasterPath::rampNodes)

  /// The fraction of the shift that node k has (0 at the root, 1 from `rampNodes` on).
  double ramp(std::size_t k) const { return std::min(1.0, static_cast<double>(k) / rampNodes); }
};

/// A point of the master's path at a fractional node index, with the frame there.
struct PathPoint {
  Eigen::Vector3d point, tangent, normal, binormal;  ///< the frame is node `node`'s
  std::size_t node = 0;
  double fromNode = 0.0;  ///< distance from `point` to that node
};

/// The master polyline with its frames, read at fractional node indices: linear between nodes,
/// clamped to its ends (the ramp and the squeeze in buildMembers keep members' indices inside).
class MasterPath {
 public:
  /// `frames` are those of `guide` (the master itself, or its path before curling), whose
  /// mean segment is the path's step along the scalp.
  MasterPath(const Eigen::Vector3d* p, const Eigen::Vector3d* guide, std::size_t n, const Frames& frames,
             const Eigen::Vector3d& scalpNormal)
      : p_(p), n_(n), frames_(frames) {
    segment_.resize(n > 0 ? n - 1 : 0);
    double length = 0.0;
    for (std::size_t i = 1; i < n; ++i) {
      segment_[i - 1] = (p[i] - p[i - 1]).norm();
      length += (guide[i] - guide[i - 1]).norm();
    }
    step_ = n > 1 ? length / static_cast<double>(n - 1) : 0.0;
    const Eigen::Vector3d normal = scalpNormal.normalized();
    const Eigen::Vector3d along = frames.tangent[0] - frames.tangent[0].dot(normal) * normal;
    alongScalp_ =
        along.norm() > kMinAcross ? Eigen::Vector3d(along.normalized()) : frames.tangent[0];
  }

  /// Splits `root - P_0`: its part along the scalp in the master's first direction becomes a
  /// shift along the path (so the member follows the master's bends instead of swinging its
  /// offset across them); the rest is written in the frame at the root. The shift grows in
  /// over its own length in segments (or more, rampNodes) while that part of the offset fades out: a member behind
  /// its master walks to the master's root along the scalp, one ahead catches up with the
  /// master's path, and neither jumps at its root (where a master leaves the scalp steeply,
  /// its path a few nodes on is well above the scalp).
  RootOffset split(const Eigen::Vector3d& root) const {
    const Eigen::Vector3d r = root - p_[0];
    RootOffset out;
    if (!(step_ > 0.0)) return out;
    const double along = r.dot(alongScalp_);
    out.shift = along / step_;
    out.along = along * alongScalp_;
    out.alongLength = std::abs(along);
    const Eigen::Vector3d rest = r - out.along;
    out.a = rest.dot(frames_.normal[0]);
    out.b = rest.dot(frames_.binormal[0]);
    out.t = rest.dot(frames_.tangent[0]);
    out.rampNodes = rampNodes(out);
    return out;
  }

  /// Member node k as equation (3) places it near the root (d(s) = 1, no twist): the path at
  /// k + ramp(k) shift, the part of the root offset along the scalp that has not yet faded
  /// out, and the rest of the offset in the frame there.
  Eigen::Vector3d near(const RootOffset& r, double k) const {
    const double ramp = std::min(1.0, k / r.rampNodes);
    const PathPoint p = at(k + ramp * r.shift, 1.0 - ramp);
    return p.point + (1.0 - ramp) * r.along + r.a * p.normal + r.b * p.binormal + r.t * p.tangent;
  }

  /// The point at fractional index `u` and a frame there: the frame of the node nearest it
  /// blended with the next one's by `blend` (0: the nearest node's frame; 1: linear between the
  /// two nodes). After the ramp a member reads the path at k + shift for k = 0, 1, ..., so the
  /// fraction, and with it the choice of node, is the same all along the member: its frames
  /// turn as smoothly as the master's. While the shift grows in, the fraction changes from node
  /// to node and the nearest node can skip one (measured: a 13 mm offset turned by 30 degrees
  /// in one step), so there the frames are blended, fading to the nearest node's as the ramp ends.
  PathPoint at(double u, double blend = 0.0) const {
    const double last = static_cast<double>(n_ - 1);
    if (u <= 0.0) return frameAt(0, p_[0], 0.0);
    if (u >= last) return frameAt(n_ - 1, p_[n_ - 1], 0.0);
    const auto j = static_cast<std::size_t>(u);
    const double f = u - static_cast<double>(j);
    const Eigen::Vector3d point = (1.0 - f) * p_[j] + f * p_[j + 1];
    PathPoint out = f < 0.5 ? frameAt(j, point, f * segment_[j]) : frameAt(j + 1, point, (1.0 - f) * segment_[j]);
    // The frame blended between the two nodes: where the fraction changes from node to node
    // (while the shift grows in) the nearest node's frame would jump two nodes at a time.
    if (!(blend > 0.0)) return out;
    const double g = blend * f + (1.0 - blend) * (f < 0.5 ? 0.0 : 1.0);
    const Eigen::Vector3d t = (1.0 - g) * frames_.tangent[j] + g * frames_.tangent[j + 1];
    if (t.norm() < kMinBlended) return out;
    out.tangent = t.normalized();
    Eigen::Vector3d normal = (1.0 - g) * frames_.normal[j] + g * frames_.normal[j + 1];
    normal -= normal.dot(out.tangent) * out.tangent;
    if (normal.norm() < kMinBlended) return out;
    out.normal = normal.normalized();
    out.binormal = out.tangent.cross(out.normal);
    return out;
  }

 private:
  /// Nodes over which the shift grows in: its own length in segments, or more where that
  /// would make a step of the member longer than kRampStep mean segments. A member far ahead
  /// of a master that leaves the scalp steeply reads the path two segments on per node while
  /// its offset along the scalp fades out and the rest of it turns with the frames (measured
  /// 2.5 l undragged, and 3.1 l once a drag stretched that part of the master by a third).
  double rampNodes(RootOffset r) const {
    const double shortest = std::max(1.0, std::ceil(std::abs(r.shift)));
    const double limit = kRampStep * step_;
    const double longest = std::min(kRampStretch * shortest, std::max(shortest, static_cast<double>(n_) - 1.0));
    for (r.rampNodes = shortest; r.rampNodes < longest; r.rampNodes += 1.0) {
      double worst = 0.0;
      Eigen::Vector3d previous = p_[0] + r.along + r.a * frames_.normal[0] + r.b * frames_.binormal[0] + r.t * frames_.tangent[0];
      for (double k = 1.0; k <= r.rampNodes + 1.0; k += 1.0) {
        const Eigen::Vector3d next = near(r, k);
        worst = std::max(worst, (next - previous).norm());
        previous = next;
      }
      if (worst <= limit) break;
    }
    return r.rampNodes;
  }

  PathPoint frameAt(std::size_t i, const Eigen::Vector3d& point, double fromNode) const {
    return {point, frames_.tangent[i], frames_.normal[i], frames_.binormal[i], i, fromNode};
  }

  const Eigen::Vector3d* p_;
  std::size_t n_;
  const Frames& frames_;
  std::vector<double> segment_;  ///< length of each master segment
  double step_ = 0.0;             ///< the guide's mean segment: the path's step along the scalp
  Eigen::Vector3d alongScalp_;
};

std::uint64_t mix(std::uint64_t seed, std::uint64_t wisp) {
  // splitmix64 of the pair: independent, reproducible streams per wisp.
  std::uint64_t z = seed * 0x9E3779B97F4A7C15ULL + wisp + 0x632BE59BD9B4E019ULL;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

}  // namespace

double evaluateDeviation(const std::vector<Eigen::Vector2d>& knots, double s) {
  if (knots.empty()) return 1.0;
  if (s <= knots.front().x()) return knots.front().y();
  // The first knot at or past s, by bisection: a table of many knots costs log of its size.
  const auto it = std::lower_bound(knots.begin() + 1, knots.end(), s,
                                   [](const Eigen::Vector2d& knot, double x) { return knot.x() < x; });
  if (it == knots.end()) return knots.back().y();
  const Eigen::Vector2d& hi = *it;
  const Eigen::Vector2d& lo = *(it - 1);
  const double span = hi.x() - lo.x();
  const double t = span > 0.0 ? (s - lo.x()) / span : 1.0;
  return (1.0 - t) * lo.y() + t * hi.y();
}

StrandSet buildMembers(const StrandSet& masters, const WispRegions& regions,
                       const HeadSamples& samples, const MemberOptions& options,
                       ProgressSink* progress, const std::vector<bool>* onlyWisps,
                       const StrandSet* frameGuides) {
  const std::size_t wisps = masters.strandCount();
  // Preconditions, not user errors: validateDocument checked wisps.length_spread, and pushDepth
  // and pullRate are not document parameters.
  HF_ASSERT(regions.memberOffsets.size() == wisps + 1, "buildMembers: one master per wisp region");
  HF_ASSERT(options.lengthSpread >= 0, "buildMembers: lengthSpread must not be negative");
  HF_ASSERT(options.pushDepth >= 0.0 && options.pullRate > 0.0,
            "buildMembers: pushDepth must not be negative and pullRate must be positive");
  // Pass 1 (sequential, cheap): every member's node count, so the output is laid out once and
  // filled in parallel without changing with thread scheduling.
  StrandSet set;
  std::vector<std::uint32_t> firstMember(wisps + 1, 0);  // per wisp, its first strand in `set`
  auto wanted = [&](std::size_t w) { return onlyWisps == nullptr || (w < onlyWisps->size() && (*onlyWisps)[w]); };
  for (std::size_t w = 0; w < wisps; ++w) {
    firstMember[w] = static_cast<std::uint32_t>(set.strandCount());
    if (!wanted(w)) continue;
    std::mt19937_64 rng(mix(options.seed, w));
    const auto n = static_cast<int>(masters.size(w));
    std::uniform_int_distribution<int> length(std::max(1, n - options.lengthSpread), n);
    for (std::uint32_t m = regions.memberOffsets[w]; m < regions.memberOffsets[w + 1]; ++m) {
      const int count = length(rng);
      set.offsets.push_back(set.offsets.back() + static_cast<std::uint32_t>(count));
      set.wisp.push_back(static_cast<std::int32_t>(w));
      set.master.push_back(0);
      set.stop.push_back(count < n ? StopReason::MemberLength : masters.stop[w]);
    }
  }
  firstMember[wisps] = static_cast<std::uint32_t>(set.strandCount());
  set.points.resize(set.offsets.back());
  // Pass 2: equation (3) in a rotation-minimising frame, wisp by wisp.
  const double twist = options.twistDegrees * std::numbers::pi / 180.0;
  tbb::parallel_for(std::size_t{0}, wisps, [&](std::size_t w) {
    if (progress && progress->cancelled()) return;
    if (!wanted(w)) return;
    const std::size_t n = masters.size(w);
    const Eigen::Vector3d* P = masters.begin(w);
    const Eigen::Vector3d hint = w < regions.centreNormals.size() ? regions.centreNormals[w] : Eigen::Vector3d::UnitY();
    // A guide with at least the master's nodes gives the frames (see the header).
    const bool guided = frameGuides != nullptr && w < frameGuides->strandCount() && frameGuides->size(w) >= n;
    const Eigen::Vector3d* G = guided ? frameGuides->begin(w) : P;
    const Frames frames = rotationMinimisingFrames(G, n, hint);
    const MasterPath path(P, G, n, frames, hint);
    const double segments = n > 1 ? static_cast<double>(n - 1) : 1.0;
    std::vector<double> deviation(n), cosT(n), sinT(n), masterClear(n);
    // A lower bound on each master node's distance from the head (see below).
    for (std::size_t k = 0; k < n; ++k) masterClear[k] = samples.clearanceBound(P[k]) - options.clearance;
    for (std::size_t k = 0; k < n; ++k) {
      const double s = static_cast<double>(k) / segments;
      deviation[k] = evaluateDeviation(options.deviation, s);
      cosT[k] = std::cos(twist * s);
      sinT[k] = std::sin(twist * s);
    }
    // Per node of one member: the point on the master's path it is offset from, the offset
    // (t_k of equation (3), twisted), and a lower bound on that point's clearance.
    std::vector<Eigen::Vector3d> base, offset;
    std::vector<double> clear;
    for (std::uint32_t m = regions.memberOffsets[w]; m < regions.memberOffsets[w + 1]; ++m) {
      const Eigen::Vector3d& root = regions.memberRoots[m];
      const RootOffset r = path.split(root);
      const std::size_t strand = firstMember[w] + (m - regions.memberOffsets[w]);
      Eigen::Vector3d* out = set.points.data() + set.offsets[strand];
      const std::size_t count = set.offsets[strand + 1] - set.offsets[strand];
      out[0] = root;
      base.assign(count, root);
      offset.assign(count, Eigen::Vector3d::Zero());
      clear.assign(count, 0.0);
      // A member ahead of its master would run past the master's tip: its path is compressed
      // to end there instead (by a few percent), so no member outgrows its master.
      const double last = static_cast<double>(n - 1);
      const double end = static_cast<double>(count - 1) + r.ramp(count - 1) * r.shift;
      const double squeeze = end > last ? last / end : 1.0;
      for (std::size_t k = 1; k < count; ++k) {
        const double ramp = r.ramp(k);
        const PathPoint at = path.at(squeeze * (static_cast<double>(k) + ramp * r.shift), 1.0 - ramp);
        const double ra = cosT[k] * r.a - sinT[k] * r.b, rb = sinT[k] * r.a + cosT[k] * r.b;
        base[k] = at.point + (1.0 - ramp) * r.along;
        offset[k] = deviation[k] * (ra * at.normal + rb * at.binormal + r.t * at.tangent);
        // The base's distance from the head is at least its nearest node's bound less the
        // distance to that node (at most half a segment between nodes).
        clear[k] = masterClear[at.node] - at.fromNode - (1.0 - ramp) * r.alongLength;
      }
      const std::vector<double> pull =
          deepPulls(samples, base.data(), offset, clear, options.pushDepth, options.pullRate);
      for (std::size_t k = 1; k < count; ++k) {
        Eigen::Vector3d o = offset[k];
        if (!pull.empty() && pull[k] > 0.0) o *= std::max(0.0, 1.0 - pull[k] / o.norm());
        const Eigen::Vector3d q = base[k] + o;
        const bool clearOfHead = clear[k] > 0.0 && o.squaredNorm() < clear[k] * clear[k];
        out[k] = clearOfHead ? q : samples.pushOut(q, options.clearance);
      }
    }
  });
  if (progress && progress->cancelled()) throw Cancelled();
  return set;
}

StrandSet spliceMembers(const StrandSet& base, const StrandSet& rebuilt, const std::vector<bool>& replaced,
                        std::size_t wispCount) {
  StrandSet out;
  out.points.reserve(base.points.size());
  std::size_t b = 0, r = 0;  // next strand of base and rebuilt
  auto copyWisp = [&](const StrandSet& from, std::size_t& s, std::int32_t w) {
    const std::size_t start = s;
    while (s < from.strandCount() && from.wisp[s] == w) ++s;
    if (s == start) return;
    const auto base0 = static_cast<std::uint32_t>(out.points.size());
    out.points.insert(out.points.end(), from.points.begin() + from.offsets[start], from.points.begin() + from.offsets[s]);
    for (std::size_t i = start; i < s; ++i) {
      out.offsets.push_back(base0 + (from.offsets[i + 1] - from.offsets[start]));
      out.wisp.push_back(from.wisp[i]);
      out.master.push_back(from.master[i]);
      out.stop.push_back(from.stop[i]);
    }
  };
  for (std::size_t w = 0; w < wispCount; ++w) {
    const auto id = static_cast<std::int32_t>(w);
    if (w < replaced.size() && replaced[w]) {
      std::size_t skip = b;
      while (skip < base.strandCount() && base.wisp[skip] == id) ++skip;
      b = skip;
      copyWisp(rebuilt, r, id);
    } else {
      copyWisp(base, b, id);
    }
  }
  return out;
}

}  // namespace hf
