// SPDX-License-Identifier: GPL-3.0-or-later
#include "hf/strands/edits.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <cstdio>
#include <string>
#include <unordered_map>

#include "hf/constraints/constraint_set.h"
#include "hf/constraints/curves.h"
#include "hf/field/field_method.h"
#include "hf/field/vector_field.h"
#include "hf/strands/curl.h"
#include "hf/strands/ponytail.h"
#include "hf/strands/wisp_members.h"

namespace hf {
namespace {

/// Least bucket size of the root resolver, metres (a head of zero scalp area still gets buckets).
constexpr double kMinRootBucket = 1e-6;
/// A drag resamples a master whose segment grew by more than this (metres) past kDragResampleStretch l.
constexpr double kStretchSlack = 1e-12;
/// Lengths below this (metres) are zero: a cut stroke's plane normal, and a repeated cut point.
constexpr double kZeroLength = 1e-9;

std::vector<Eigen::Vector3d> strandPoints(const StrandSet& set, std::size_t s) {
  return {set.begin(s), set.begin(s) + set.size(s)};
}

/// Every node but the root pushed out of the head.
void keepOutside(std::vector<Eigen::Vector3d>& strand, const EditContext& context) {
  for (std::size_t k = 1; k < strand.size(); ++k) strand[k] = context.samples->pushOut(strand[k], context.grow.clearance);
}

std::string editName(std::size_t index) { return "edits[" + std::to_string(index) + "]"; }

/// `path` read at fractional node indices (linear between nodes, clamped to its ends).
std::vector<Eigen::Vector3d> sampleAt(const std::vector<Eigen::Vector3d>& path, const std::vector<double>& at) {
  std::vector<Eigen::Vector3d> out;
  out.reserve(at.size());
  const double last = static_cast<double>(path.size() - 1);
  for (const double u : at) {
    const double c = std::clamp(u, 0.0, last);
    const auto j = std::min(static_cast<std::size_t>(c), path.size() - 1);
    const double f = c - static_cast<double>(j);
    out.push_back(j + 1 < path.size() ? Eigen::Vector3d((1.0 - f) * path[j] + f * path[j + 1]) : path[j]);
  }
  return out;
}

std::string centimetres(double metres) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f cm", 100.0 * metres);
  return text;
}

std::string pointText(const Eigen::Vector3d& p) {
  char text[96];
  std::snprintf(text, sizeof text, "[%.4g, %.4g, %.4g]", p.x(), p.y(), p.z());
  return text;
}

/// Finds the wisp whose region holds a stored root: the nearest region centre, through buckets
/// of the largest accepted reach, so a root costs the centres near it, not all of them.
class RootResolver {
 public:
  RootResolver(const WispRegions& regions, const HeadModel& head) : regions_(regions), head_(head) {
    const std::size_t count = regions.centres.size();
    radius_.assign(count, 0.0);
    for (std::size_t i = 0; i < regions.samples.size() && i < regions.sampleRegion.size(); ++i) {
      const auto w = regions.sampleRegion[i];
      if (w < 0 || static_cast<std::size_t>(w) >= count) continue;
      const auto k = static_cast<std::size_t>(w);
      radius_[k] = std::max(radius_[k], (regions.samples[i] - regions.centres[k]).norm());
    }
    for (std::size_t w = 0; w < count && w + 1 < regions.memberOffsets.size(); ++w) {
      for (std::uint32_t m = regions.memberOffsets[w]; m < regions.memberOffsets[w + 1]; ++m) {
        radius_[w] = std::max(radius_[w], (regions.memberRoots[m] - regions.centres[w]).norm());
      }
    }
    // A region with neither samples nor members: the radius of an equal share of the scalp.
    const double share = std::sqrt(head.scalpArea() / (std::numbers::pi * static_cast<double>(std::max<std::size_t>(1, count))));
    for (double& r : radius_) {
      if (!(r > 0.0)) r = share;
    }
    const double largest = radius_.empty() ? share : *std::max_element(radius_.begin(), radius_.end());
    cell_ = std::max(kMinRootBucket, kRootReach * largest);
    for (std::size_t w = 0; w < count; ++w) buckets_[key(bucket(regions.centres[w]))].push_back(static_cast<std::int32_t>(w));
  }

  /// The wisp of `root`, or an empty string and -1 with `why` set.
  std::int32_t resolve(const Eigen::Vector3d& root, std::size_t index, std::string& why) const {
    const std::string name = "root " + std::to_string(index) + " " + pointText(root);
    const double off = head_.closestScalpPoint(root).distance;
    if (!(off <= kMaxRootOffScalp)) {
      why = name + " is " + centimetres(off) + " off the scalp (another head?)";
      return -1;
    }
    const Eigen::Vector3i b = bucket(root);
    std::int32_t best = -1;
    double bestDistance = 0.0;
    for (int dx = -1; dx <= 1; ++dx) {
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dz = -1; dz <= 1; ++dz) {
          const auto it = buckets_.find(key(b + Eigen::Vector3i(dx, dy, dz)));
          if (it == buckets_.end()) continue;
          for (const std::int32_t w : it->second) {
            const double d = (regions_.centres[static_cast<std::size_t>(w)] - root).norm();
            if (best < 0 || d < bestDistance || (d == bestDistance && w < best)) {
              best = w;
              bestDistance = d;
            }
          }
        }
      }
    }
    if (best < 0 || !(bestDistance <= kRootReach * radius_[static_cast<std::size_t>(best)])) {
      why = name + " is " + (best < 0 ? "over " + centimetres(cell_) : centimetres(bestDistance)) +
            " from the nearest wisp root, outside every wisp's region (the regions changed too much)";
      return -1;
    }
    return best;
  }

 private:
  Eigen::Vector3i bucket(const Eigen::Vector3d& p) const {
    // Clamped: a stored root is within the document's coordinate limit, a centre on the scalp.
    const Eigen::Vector3d q = (p / cell_).array().floor().cwiseMax(-1e9).cwiseMin(1e9);
    return q.cast<int>();
  }
  static std::int64_t key(const Eigen::Vector3i& b) {
    return (static_cast<std::int64_t>(b.x()) * 73856093) ^ (static_cast<std::int64_t>(b.y()) * 19349663) ^
           (static_cast<std::int64_t>(b.z()) * 83492791);
  }

  const WispRegions& regions_;
  const HeadModel& head_;
  std::vector<double> radius_;
  double cell_ = 1.0;
  std::unordered_map<std::int64_t, std::vector<std::int32_t>> buckets_;
};

ResolvedWisps resolveWith(const WispEdit& edit, const RootResolver* resolver) {
  ResolvedWisps out;
  if (edit.roots.empty() || resolver == nullptr) {
    out.wisps = edit.wisps;
    std::sort(out.wisps.begin(), out.wisps.end());
    out.wisps.erase(std::unique(out.wisps.begin(), out.wisps.end()), out.wisps.end());
    return out;
  }
  for (std::size_t i = 0; i < edit.roots.size(); ++i) {
    const std::int32_t w = resolver->resolve(edit.roots[i], i, out.stale);
    if (w < 0) {
      out.wisps.clear();
      return out;
    }
    out.wisps.push_back(w);
  }
  std::sort(out.wisps.begin(), out.wisps.end());
  out.wisps.erase(std::unique(out.wisps.begin(), out.wisps.end()), out.wisps.end());
  return out;
}

/// The index of wisp `w`'s master in `masters` (one per wisp in wisp order, as the pipeline
/// makes them), or the strand count when it has none.
std::size_t masterOf(const StrandSet& masters, std::int32_t w) {
  const auto i = static_cast<std::size_t>(w);
  if (w >= 0 && i < masters.strandCount() && masters.wisp[i] == w) return i;
  const auto it = std::find(masters.wisp.begin(), masters.wisp.end(), w);
  return static_cast<std::size_t>(it - masters.wisp.begin());
}

}  // namespace

std::vector<Eigen::Vector3d> wispRoots(const StrandSet& masters, const std::vector<std::int32_t>& wisps) {
  std::vector<Eigen::Vector3d> roots;
  for (const std::int32_t w : wisps) {
    const std::size_t i = masterOf(masters, w);
    if (i < masters.strandCount() && masters.size(i) > 0) roots.push_back(masters.begin(i)[0]);
  }
  return roots;
}

ResolvedWisps resolveEditWisps(const WispEdit& edit, const WispRegions& regions, const HeadModel& head) {
  if (edit.roots.empty()) return resolveWith(edit, nullptr);
  const RootResolver resolver(regions, head);
  return resolveWith(edit, &resolver);
}

std::size_t dragNode(const WispEdit& drag, std::size_t nodes) {
  if (nodes == 0) return 0;
  const std::size_t last = nodes - 1;
  if (drag.grab >= 0.0) {
    const double at = std::min(1.0, drag.grab) * static_cast<double>(last);
    return std::min(last, static_cast<std::size_t>(std::lround(at)));
  }
  return std::min(last, static_cast<std::size_t>(std::max(0, drag.node)));
}

std::vector<Eigen::Vector3d> dragMaster(const std::vector<Eigen::Vector3d>& strand, const WispEdit& drag,
                                        const EditContext& context, std::vector<double>* source) {
  std::vector<Eigen::Vector3d> out = dragStrand(strand, dragNode(drag, strand.size()), drag.translation);
  if (context.samples != nullptr) keepOutside(out, context);
  if (source != nullptr) {
    source->resize(out.size());
    for (std::size_t k = 0; k < out.size(); ++k) (*source)[k] = static_cast<double>(k);
  }
  if (out.size() < 2) return out;
  const double l = context.grow.step;
  if (out.size() < 2 || !(l > 0.0)) return out;
  // §2.2.3 moves nodes by index, so a large drag near the root (or just before the end) stretches
  // segments, and so can the push out of the head: a strand of equi-long segments (§1.3) is then
  // resampled along its length and pushed out again, at most kRounds times.
  constexpr int kRounds = 3;
  const std::size_t most = std::max(out.size(), static_cast<std::size_t>(std::max(1, context.grow.maxNodes)));
  std::vector<double> at(out.size());
  for (std::size_t k = 0; k < at.size(); ++k) at[k] = static_cast<double>(k);
  for (int round = 0; round < kRounds; ++round) {
    bool stretched = false;
    const std::size_t n = out.size();
    std::vector<double> along(n, 0.0);
    for (std::size_t k = 1; k < n; ++k) {
      const double segment = (out[k] - out[k - 1]).norm();
      along[k] = along[k - 1] + segment;
      const double before = round == 0 ? (strand[k] - strand[k - 1]).norm() : l;
      stretched = stretched || (segment > kDragResampleStretch * l && segment > before + kStretchSlack);
    }
    if (!stretched) break;
    const double length = along.back();
    const double wanted = std::ceil(length / l) + 1.0;
    const std::size_t count =
        std::clamp(wanted < static_cast<double>(most) ? static_cast<std::size_t>(wanted) : most, n, most);
    std::vector<double> u(count);
    std::size_t k = 0;
    for (std::size_t j = 0; j < count; ++j) {
      const double s = length * static_cast<double>(j) / static_cast<double>(count - 1);
      while (k + 2 < n && along[k + 1] < s) ++k;
      const double span = along[k + 1] - along[k];
      u[j] = static_cast<double>(k) + (span > 0.0 ? std::clamp((s - along[k]) / span, 0.0, 1.0) : 0.0);
    }
    u.back() = static_cast<double>(n - 1);
    const Eigen::Vector3d root = out.front();
    out = sampleAt(out, u);
    out.front() = root;
    if (context.samples != nullptr) keepOutside(out, context);
    // Each node's index on the undragged strand, through this round's resampling.
    std::vector<double> composed(count);
    for (std::size_t j = 0; j < count; ++j) {
      const double c = std::clamp(u[j], 0.0, static_cast<double>(n - 1));
      const auto i0 = std::min(static_cast<std::size_t>(c), n - 1);
      const double f = c - static_cast<double>(i0);
      composed[j] = i0 + 1 < n ? (1.0 - f) * at[i0] + f * at[i0 + 1] : at[i0];
    }
    at = std::move(composed);
  }
  if (source != nullptr) *source = std::move(at);
  return out;
}

WispEdit makeDragEdit(const StrandSet& masters, std::vector<std::int32_t> wisps, std::int32_t grabbed,
                      std::size_t node, const Eigen::Vector3d& translation) {
  WispEdit edit;
  edit.type = EditType::Drag;
  std::sort(wisps.begin(), wisps.end());
  wisps.erase(std::unique(wisps.begin(), wisps.end()), wisps.end());
  if (const std::size_t master = masterOf(masters, grabbed); master < masters.strandCount()) {
    const auto at = std::lower_bound(wisps.begin(), wisps.end(), grabbed);
    if (at == wisps.end() || *at != grabbed) wisps.insert(at, grabbed);
    const std::size_t n = masters.size(master);
    edit.grab = n > 1 ? std::min(1.0, static_cast<double>(node) / static_cast<double>(n - 1)) : 1.0;
  }
  edit.wisps = std::move(wisps);
  edit.roots = wispRoots(masters, edit.wisps);
  edit.node = static_cast<std::int32_t>(node);
  edit.translation = translation;
  return edit;
}

std::vector<WispEdit> withRoots(std::vector<WispEdit> edits, const StrandSet& masters) {
  for (WispEdit& edit : edits) {
    if (!edit.roots.empty() || edit.wisps.empty()) continue;
    auto roots = wispRoots(masters, edit.wisps);
    if (roots.size() == edit.wisps.size()) edit.roots = std::move(roots);
  }
  return edits;
}

StrandSet previewDrag(const StrandSet& masters, const WispEdit& drag, const EditContext& context) {
  StrandSet out;
  ResolvedWisps chosen;
  if (context.regions != nullptr && context.samples != nullptr) {
    chosen = resolveEditWisps(drag, *context.regions, context.samples->head());
  } else {
    chosen = resolveWith(drag, nullptr);
  }
  if (!chosen.stale.empty()) return out;
  for (const std::int32_t w : chosen.wisps) {
    const std::size_t i = masterOf(masters, w);
    if (i >= masters.strandCount()) continue;
    auto moved = dragMaster(strandPoints(masters, i), drag, context);
    moved.front() = masters.begin(i)[0];
    out.add(moved, w, true, masters.stop[i]);
  }
  return out;
}

Expected<CutPlane> cutPlaneOf(const Stroke& stroke) {
  if (stroke.points.size() < 2) return makeError(ErrorCode::BadStroke, "a cut stroke needs two samples");
  CutPlane plane;
  const auto [eye, first] = pixelRay(stroke.camera, stroke.points.front());
  const auto last = pixelRay(stroke.camera, stroke.points.back()).second;
  const Eigen::Vector3d n = first.cross(last);
  if (!(n.norm() > kZeroLength)) return makeError(ErrorCode::BadStroke, "the cut stroke has no length");
  plane.eye = eye;
  plane.normal = n.normalized();
  plane.first = first;
  plane.last = last;
  return plane;
}

std::optional<std::vector<Eigen::Vector3d>> cutStrand(const std::vector<Eigen::Vector3d>& strand,
                                                      const CutPlane& plane) {
  auto side = [&](const Eigen::Vector3d& p) { return plane.normal.dot(p - plane.eye); };
  for (std::size_t k = 0; k + 1 < strand.size(); ++k) {
    const double a = side(strand[k]), b = side(strand[k + 1]);
    if ((a > 0.0) == (b > 0.0) || a == b) continue;
    const double t = a / (a - b);
    const Eigen::Vector3d hit = strand[k] + t * (strand[k + 1] - strand[k]);
    // Inside the wedge between the first and last eye rays of the stroke.
    const Eigen::Vector3d u = (hit - plane.eye).normalized();
    if (plane.first.cross(u).dot(plane.normal) < 0.0 || u.cross(plane.last).dot(plane.normal) < 0.0) continue;
    std::vector<Eigen::Vector3d> cut(strand.begin(), strand.begin() + static_cast<std::ptrdiff_t>(k + 1));
    if ((hit - cut.back()).norm() > kZeroLength) cut.push_back(hit);
    return cut;
  }
  return std::nullopt;
}

std::vector<Eigen::Vector3d> dragStrand(const std::vector<Eigen::Vector3d>& strand, std::size_t node,
                                        const Eigen::Vector3d& v) {
  std::vector<Eigen::Vector3d> out = strand;
  if (strand.size() < 2) return out;
  const std::size_t n = strand.size() - 1;
  const std::size_t i = std::min(node, n);
  for (std::size_t k = 1; k <= n; ++k) {
    double w;
    if (i + 1 >= n) {
      w = static_cast<double>(k) / static_cast<double>(n);  // near the end: the end moves by v
    } else if (k <= i) {
      w = static_cast<double>(k) / static_cast<double>(i);
    } else {
      w = static_cast<double>(n - k) / static_cast<double>(n - i);
    }
    out[k] += w * v;
  }
  return out;
}

namespace {

/// The hairstyle as the edit list leaves it so far: per wisp its master, the path its members
/// take their frames from (node for node with the master; empty: the master itself; members
/// of a dragged wisp keep their place in the undragged frames and move with their master,
/// instead of turning with the drag's bend) and why the master stopped.
struct EditState {
  std::vector<std::vector<Eigen::Vector3d>> strands;
  std::vector<std::vector<Eigen::Vector3d>> guides;
  std::vector<StopReason> stops;
};

/// What one edit makes of the masters it changes (wisp, new path), or why it cannot apply
/// (`refused`; nothing in the state changed then). What each edit type does to a master's
/// frame guide and stop reason is said here, in the function of that type, and nowhere else.
struct EditChange {
  std::vector<std::pair<std::size_t, std::vector<Eigen::Vector3d>>> changed;
  std::optional<CurlSummary> curl;  // an applied curl's figures
  std::vector<CurveGeometry> ponytails;  // an applied regenerate's ponytail curves
  std::string refused;
};

EditChange refusal(std::string why) {
  EditChange change;
  change.refused = std::move(why);
  return change;
}

/// §2.2.1: each master crossing the cut plane ends where it crosses it.
EditChange cutWisps(const WispEdit& edit, EditState& state) {
  const auto plane = cutPlaneOf(edit.stroke);
  if (!plane) return refusal(plane.error().message);
  EditChange change;
  for (const auto w : edit.wisps) {
    auto cut = cutStrand(state.strands[static_cast<std::size_t>(w)], *plane);
    if (cut) change.changed.emplace_back(static_cast<std::size_t>(w), std::move(*cut));
  }
  if (change.changed.empty()) return refusal("the cut stroke crosses none of the selected masters");
  for (const auto& [w, points] : change.changed) state.stops[w] = StopReason::Cut;
  return change;
}

/// A and P fitted to a curl edit's stroke, unprojected at the depth of the selected masters.
Expected<CurlParams> curlEditParams(const WispEdit& edit, const EditState& state) {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  std::size_t count = 0;
  for (const auto w : edit.wisps) {
    for (const auto& p : state.strands[static_cast<std::size_t>(w)]) centre += p;
    count += state.strands[static_cast<std::size_t>(w)].size();
  }
  centre /= static_cast<double>(std::max<std::size_t>(1, count));
  // The wavy curve is resampled every millimetre: a stroke unprojected to kilometres
  // (a very wide stroke) is refused before that, not resampled for minutes.
  constexpr double kCurlSpacing = 0.001;
  const std::vector<Eigen::Vector3d> unprojected = unprojectAtDepth(edit.stroke, centre);
  bool finite = true;
  for (const auto& p : unprojected) finite = finite && p.allFinite();
  if (!finite) return makeError(ErrorCode::BadStroke, "stroke: its samples do not unproject to finite points");
  if (auto ok = checkCurveLength(unprojected, kCurlSpacing); !ok) {
    return makeError(ok.error().code, "stroke: " + ok.error().message);
  }
  const auto wavy = resampleCurve(unprojected, kCurlSpacing, 1);
  const auto fit = fitCurl(wavy, 0.004);
  if (!fit) return makeError(fit.error().code, "stroke: " + fit.error().message);
  return CurlParams{fit->curl.amplitude, fit->curl.frequency};
}

/// §2.2.2, as a curl curve does (item 2 of issue 9): each master resampled to 8 segments a
/// period first, so the waves are smooth and have the stroke's period, then curled.
EditChange curlWisps(const WispEdit& edit, EditState& state, const EditContext& context) {
  const auto params = curlEditParams(edit, state);
  if (!params) return refusal(params.error().message);
  EditChange change;
  std::vector<std::vector<Eigen::Vector3d>> measured;
  for (const auto w : edit.wisps) {
    const auto wi = static_cast<std::size_t>(w);
    const auto base = resampleForCurl(state.strands[wi], params->frequency);
    // Members coil with the master in the frames of the path before the curl, resampled as
    // the curl resampled the master (an earlier guide, e.g. a curl curve's axis, too).
    auto& guide = state.guides[wi];
    if (base.size() != state.strands[wi].size()) {
      guide = guide.size() > 1 ? resampleCurve(guide, polylineLength(guide) / static_cast<double>(base.size() - 1), 0)
                               : base;
    }
    if (guide.empty()) guide = state.strands[wi];
    auto curled = curlStrand(base, *params, context.upTarget);
    keepOutside(curled, context);
    curled.front() = state.strands[wi].front();
    measured.push_back(curled);
    change.changed.emplace_back(wi, std::move(curled));
  }
  change.curl = summariseCurl(*params, measured);
  return change;
}

/// §2.2.3: the same function as previewDrag, on the same masters: the result is the preview.
EditChange dragWisps(const WispEdit& edit, EditState& state, const EditContext& context) {
  EditChange change;
  for (const auto w : edit.wisps) {
    const auto wi = static_cast<std::size_t>(w);
    std::vector<double> source;
    auto dragged = dragMaster(state.strands[wi], edit, context, &source);
    // The frame guide moves along: the path before the drag, resampled where the master was.
    auto& guide = state.guides[wi];
    if (guide.empty()) guide = state.strands[wi];
    guide = sampleAt(guide, source);
    change.changed.emplace_back(wi, std::move(dragged));
  }
  return change;
}

/// §2.2.4: the new curves make a field of their own, through the curves, constraints and field
/// stages, and just these wisps regrow in it; a regrown master is a new path, its own guide.
EditChange regenerateWisps(const WispEdit& edit, EditState& state, const EditContext& context,
                           ProgressSink* progress) {
  CurveOptions curveOptions;
  curveOptions.headClearance = 0.5 * context.samples->grid().cell;  // as the pipeline's curves
  auto curves = buildCurves(edit.curves, context.samples->head(), context.field, curveOptions);
  if (!curves) return refusal(curves.error().message);
  if (curves->empty()) return refusal("needs at least one curve");
  ConstraintOptions constraintOptions;
  constraintOptions.endMagnitude = context.grow.stop;
  const ConstraintSet constraints = buildConstraints(*curves, *context.samples, constraintOptions);
  if (auto ok = checkEveryCurveConstrains(constraints, "curves"); !ok) return refusal(ok.error().message);
  const VectorField field = solveMethodField(constraints, *context.samples, context.field, progress).field;
  std::vector<Eigen::Vector3d> roots;
  for (const auto w : edit.wisps) roots.push_back(state.strands[static_cast<std::size_t>(w)].front());
  // Gathered into a round bundle at each of the edit's ties, as the pipeline's masters are.
  const StrandSet regrown = gatherPonytailMasters(
      growMasters(field, *context.samples, roots, edit.wisps, context.grow, progress), *curves, *context.samples);
  EditChange change;
  for (const auto& curve : *curves) {
    if (curve.type == CurveType::Ponytail) change.ponytails.push_back(curve);
  }
  for (std::size_t i = 0; i < edit.wisps.size(); ++i) {
    const auto wi = static_cast<std::size_t>(edit.wisps[i]);
    change.changed.emplace_back(wi, strandPoints(regrown, i));
    state.stops[wi] = regrown.stop[i];
    state.guides[wi].clear();
  }
  return change;
}

/// Why `edit` (its wisps resolved) cannot select its wisps, or empty.
std::string checkSelection(const WispEdit& edit, std::size_t wisps) {
  if (edit.wisps.empty()) return "selects no wisp";
  for (const std::int32_t w : edit.wisps) {
    if (w < 0 || static_cast<std::size_t>(w) >= wisps) {
      return "wisp " + std::to_string(w) + " does not exist (the hairstyle has " + std::to_string(wisps) + " wisps)";
    }
  }
  return {};
}

EditChange changeOf(const WispEdit& edit, EditState& state, const EditContext& context, ProgressSink* progress) {
  switch (edit.type) {
    case EditType::Cut: return cutWisps(edit, state);
    case EditType::Curl: return curlWisps(edit, state, context);
    case EditType::Drag: return dragWisps(edit, state, context);
    case EditType::Regenerate: return regenerateWisps(edit, state, context, progress);
  }
  return refusal("unknown edit type");
}

}  // namespace

EditResult applyEdits(const StrandSet& masters, const std::vector<WispEdit>& edits, const EditContext& context,
                      ProgressSink* progress) {
  EditResult result;
  const std::size_t wisps = masters.strandCount();
  EditState state;
  state.strands.resize(wisps);
  for (std::size_t w = 0; w < wisps; ++w) state.strands[w] = strandPoints(masters, w);
  state.guides = guidePaths(context.guides, masters);
  state.stops = masters.stop;
  result.touched.assign(wisps, false);
  result.reports.resize(edits.size());
  std::optional<RootResolver> resolver;  // built for the first edit with roots
  for (std::size_t e = 0; e < edits.size(); ++e) {
    EditReport& report = result.reports[e];
    if (!edits[e].enabled) {
      report.message = editName(e) + ": disabled";
      continue;
    }
    // An edit with roots applies to the wisps at its roots now (issue 9, item 6).
    if (!edits[e].roots.empty() && !resolver && context.regions != nullptr && context.samples != nullptr) {
      resolver.emplace(*context.regions, context.samples->head());
    }
    ResolvedWisps chosen = resolveWith(edits[e], resolver ? &*resolver : nullptr);
    if (!chosen.stale.empty()) {
      report.stale = true;
      report.message = editName(e) + ": stale: " + chosen.stale + "; not applied";
      continue;
    }
    WispEdit edit = edits[e];
    edit.wisps = std::move(chosen.wisps);
    EditChange change = refusal(checkSelection(edit, wisps));
    if (change.refused.empty()) change = changeOf(edit, state, context, progress);
    if (!change.refused.empty()) {
      report.message = editName(e) + ": " + change.refused;
      continue;
    }
    for (auto& [w, points] : change.changed) {
      points.front() = state.strands[w].front();  // roots never move
      state.strands[w] = std::move(points);
      result.touched[w] = true;
    }
    result.ponytails.insert(result.ponytails.end(), change.ponytails.begin(), change.ponytails.end());
    report.applied = true;
    if (change.curl) {
      report.message = describeCurl(*change.curl);
      report.curl = change.curl;
    }
  }
  for (std::size_t w = 0; w < wisps; ++w) result.masters.add(state.strands[w], masters.wisp[w], true, state.stops[w]);
  result.guides = frameGuides(result.masters, state.guides);
  return result;
}

}  // namespace hf
