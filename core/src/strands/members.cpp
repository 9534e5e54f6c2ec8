// SPDX-License-Identifier: GPL-3.0-or-later
#include "hf/strands/members.h"

#include <tbb/parallel_for.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <random>

#include "hf/exception.h"

namespace hf {
namespace {

constexpr double kPi = 3.14159265358979323846;
/// Segments on either side of a node whose mean direction is the frame's tangent there.
/// Equation (3)'s plane R (through P_k and the midpoint of P_{k-1} and P_{k+1}) takes one on
/// each side. We take two: where growth slides along the scalp a master can turn by 45 degrees
/// at one node, and an offset of a few centimetres turned by an angle a moves its member node
/// by about |offset| a, so the turn is spread over four nodes instead of two.
constexpr std::size_t kFrameSpan = 2;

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
    f.tangent[i] = len > 1e-12 ? Eigen::Vector3d(t / len) : (i > 0 ? f.tangent[i - 1] : hint.normalized());
  }
  // Initial normal: the part of `hint` (the scalp normal) across the strand, else any.
  Eigen::Vector3d r = hint - hint.dot(f.tangent[0]) * f.tangent[0];
  if (r.norm() < 1e-6) r = f.tangent[0].unitOrthogonal();
  f.normal[0] = r.normalized();
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const Eigen::Vector3d v1 = p[i + 1] - p[i];
    const double c1 = v1.squaredNorm();
    if (c1 < 1e-24) {
      f.normal[i + 1] = f.normal[i];
      continue;
    }
    const Eigen::Vector3d rL = f.normal[i] - (2.0 / c1) * v1.dot(f.normal[i]) * v1;
    const Eigen::Vector3d tL = f.tangent[i] - (2.0 / c1) * v1.dot(f.tangent[i]) * v1;
    const Eigen::Vector3d v2 = f.tangent[i + 1] - tL;
    const double c2 = v2.squaredNorm();
    Eigen::Vector3d next = c2 < 1e-24 ? rL : Eigen::Vector3d(rL - (2.0 / c2) * v2.dot(rL) * v2);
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
  if (!(length > 1e-12)) return 1.0;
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

/// How far (metres) to pull each node P_k + o_k of one member back toward P_k before the push
/// out of the head, or empty when no node needs it.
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
  for (std::size_t i = 1; i < knots.size(); ++i) {
    if (s <= knots[i].x()) {
      const double span = knots[i].x() - knots[i - 1].x();
      const double t = span > 0.0 ? (s - knots[i - 1].x()) / span : 1.0;
      return (1.0 - t) * knots[i - 1].y() + t * knots[i].y();
    }
  }
  return knots.back().y();
}

StrandSet buildMembers(const StrandSet& masters, const WispRegions& regions,
                       const HeadSamples& samples, const MemberOptions& options,
                       ProgressSink* progress, const std::vector<bool>* onlyWisps) {
  const std::size_t wisps = masters.strandCount();
  if (regions.memberOffsets.size() != wisps + 1) {
    throw InvalidInput("buildMembers: one master per wisp region");
  }
  if (options.lengthSpread < 0) throw InvalidInput("wisps.length_spread must not be negative");
  if (!(options.pushDepth >= 0.0) || !(options.pullRate > 0.0)) {
    throw InvalidInput("buildMembers: pushDepth must not be negative and pullRate must be positive");
  }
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
  const double twist = options.twistDegrees * kPi / 180.0;
  tbb::parallel_for(std::size_t{0}, wisps, [&](std::size_t w) {
    if (progress && progress->cancelled()) return;
    if (!wanted(w)) return;
    const std::size_t n = masters.size(w);
    const Eigen::Vector3d* P = masters.begin(w);
    const Eigen::Vector3d hint = w < regions.centreNormals.size() ? regions.centreNormals[w] : Eigen::Vector3d::UnitY();
    const Frames frames = rotationMinimisingFrames(P, n, hint);
    const double segments = n > 1 ? static_cast<double>(n - 1) : 1.0;
    std::vector<double> deviation(n), cosT(n), sinT(n), clear(n);
    // A lower bound on each master node's distance from the head: a member node within
    // (clear - clearance) of its master node cannot reach the head (distance is 1-Lipschitz),
    // so it needs no lookup.
    for (std::size_t k = 0; k < n; ++k) clear[k] = samples.clearanceBound(P[k]) - options.clearance;
    for (std::size_t k = 0; k < n; ++k) {
      const double s = static_cast<double>(k) / segments;
      deviation[k] = evaluateDeviation(options.deviation, s);
      cosT[k] = std::cos(twist * s);
      sinT[k] = std::sin(twist * s);
    }
    std::vector<Eigen::Vector3d> offset;  // per node of one member: t_k of equation (3), twisted
    for (std::uint32_t m = regions.memberOffsets[w]; m < regions.memberOffsets[w + 1]; ++m) {
      const Eigen::Vector3d& root = regions.memberRoots[m];
      const Eigen::Vector3d r = root - P[0];
      const double a = r.dot(frames.normal[0]), b = r.dot(frames.binormal[0]), c = r.dot(frames.tangent[0]);
      const std::size_t strand = firstMember[w] + (m - regions.memberOffsets[w]);
      Eigen::Vector3d* out = set.points.data() + set.offsets[strand];
      const std::size_t count = set.offsets[strand + 1] - set.offsets[strand];
      out[0] = root;
      offset.assign(count, Eigen::Vector3d::Zero());
      for (std::size_t k = 1; k < count; ++k) {
        const double ra = cosT[k] * a - sinT[k] * b, rb = sinT[k] * a + cosT[k] * b;
        offset[k] = deviation[k] * (ra * frames.normal[k] + rb * frames.binormal[k] + c * frames.tangent[k]);
      }
      const std::vector<double> pull =
          deepPulls(samples, P, offset, clear, options.pushDepth, options.pullRate);
      for (std::size_t k = 1; k < count; ++k) {
        Eigen::Vector3d o = offset[k];
        if (!pull.empty() && pull[k] > 0.0) o *= std::max(0.0, 1.0 - pull[k] / o.norm());
        const Eigen::Vector3d q = P[k] + o;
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
