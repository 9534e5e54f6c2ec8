// SPDX-License-Identifier: GPL-3.0-or-later
#include "hf/fit/hairstyle_fit.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "hf/constraints/curve_geometry.h"
#include "hf/error_text.h"

namespace hf {
namespace {

/// Spacing of the wavy curve a curl is fitted on (the pipeline's curve spacing at 8 mm cells).
constexpr double kCurlFitSpacing = 0.004;

std::string centimetres(double metres) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f cm", 100.0 * metres);
  return text;
}

/// Input strands that can be guides: two points or more and a root near the scalp.
struct Candidates {
  std::vector<std::size_t> strands;
  std::vector<Eigen::Vector3d> roots;
  double nearestGap = std::numeric_limits<double>::infinity();
};

Expected<Candidates> candidates(const StrandSet& scaled, const HeadModel& head, const FitOptions& options) {
  Candidates c;
  for (std::size_t s = 0; s < scaled.strandCount(); ++s) {
    for (std::uint32_t i = scaled.offsets[s]; i < scaled.offsets[s + 1]; ++i) {
      if (!scaled.points[i].allFinite()) {
        return makeError(ErrorCode::BadDocument, "strands[" + std::to_string(s) + "]: not a finite point");
      }
    }
    if (scaled.size(s) < 2) continue;
    const Eigen::Vector3d root = scaled.points[scaled.offsets[s]];
    const double gap = head.closestScalpPoint(root).distance;
    c.nearestGap = std::min(c.nearestGap, gap);
    if (gap > options.maxRootGap) continue;
    c.strands.push_back(s);
    c.roots.push_back(root);
  }
  if (c.strands.empty()) {
    if (scaled.strandCount() == 0) return makeError(ErrorCode::BadDocument, "fit: the strand file holds no strand");
    return makeError(ErrorCode::BadDocument,
                     "fit: no strand root lies within " + centimetres(options.maxRootGap) + " of the scalp (nearest " +
                         (std::isfinite(c.nearestGap) ? centimetres(c.nearestGap) : std::string("none")) +
                         "): check the head and --scale");
  }
  return c;
}

/// Farthest-point sampling of `count` seeds among `roots`, then each root's nearest seed.
std::vector<std::size_t> clusterRoots(const std::vector<Eigen::Vector3d>& roots, std::size_t count,
                                      std::vector<std::size_t>& seeds) {
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (const auto& r : roots) centroid += r;
  centroid /= static_cast<double>(roots.size());
  std::size_t first = 0;
  for (std::size_t i = 1; i < roots.size(); ++i) {
    if ((roots[i] - centroid).squaredNorm() < (roots[first] - centroid).squaredNorm()) first = i;
  }
  std::vector<double> gap(roots.size());
  std::vector<std::size_t> owner(roots.size(), 0);
  seeds = {first};
  for (std::size_t i = 0; i < roots.size(); ++i) gap[i] = (roots[i] - roots[first]).squaredNorm();
  while (seeds.size() < count) {
    const auto next = static_cast<std::size_t>(std::max_element(gap.begin(), gap.end()) - gap.begin());
    if (gap[next] <= 0.0) break;  // every remaining root coincides with a seed
    seeds.push_back(next);
    for (std::size_t i = 0; i < roots.size(); ++i) {
      const double d = (roots[i] - roots[next]).squaredNorm();
      if (d < gap[i]) {
        gap[i] = d;
        owner[i] = seeds.size() - 1;
      }
    }
  }
  return owner;
}

/// The curve a guide strand becomes, and what the fit found in it.
HairCurve guideCurve(const std::vector<Eigen::Vector3d>& points, const FitOptions& options, FitGuide& guide) {
  HairCurve curve;
  const auto wavy = resampleCurve(points, 0.5 * kCurlFitSpacing, 1);
  if (auto fitted = fitCurl(wavy, kCurlFitSpacing)) {
    if (fitted->curl.amplitude >= options.minCurlAmplitude &&
        static_cast<int>(fitted->curl.inflexions.size()) >= options.minCurlInflexions) {
      guide.curl = true;
      guide.amplitude = fitted->curl.amplitude;
      guide.frequency = fitted->curl.frequency;
      curve.type = CurveType::Curl;
      curve.points = resampleCurve(points, 0.5 * kCurlFitSpacing, 0);
      return curve;
    }
  }
  curve.type = CurveType::Straight;
  curve.points = resampleCurve(points, options.spacing, 0);
  return curve;
}

}  // namespace

StrandSet scaledStrands(const StrandSet& strands, double scale) {
  StrandSet out = strands;
  for (auto& p : out.points) p *= scale;
  return out;
}

Expected<HairstyleFit> fitHairstyle(const StrandSet& strands, const HeadModel& head, HairstyleDocument base,
                                    const FitOptions& options) {
  if (!(std::isfinite(options.scale) && options.scale > 0.0)) {
    return makeError(ErrorCode::BadParameter, "fit: --scale must be a positive number");
  }
  if (!(options.spacing > 0.0 && options.maxRootGap > 0.0)) {
    return makeError(ErrorCode::BadParameter, "fit: spacing and root gap must be positive");
  }
  if (options.guides < 1) return makeError(ErrorCode::BadParameter, "fit: --guides must be at least 1");
  const StrandSet scaled = scaledStrands(strands, options.scale);
  auto found = candidates(scaled, head, options);
  if (!found) return Unexpected{found.error()};
  // Guides must be long enough to be curves (CurveOptions::minLength is one grid cell).
  const double minLength = base.grid.cell;
  std::vector<std::size_t> usable;
  std::vector<Eigen::Vector3d> roots;
  for (std::size_t c = 0; c < found->strands.size(); ++c) {
    const std::size_t s = found->strands[c];
    const std::vector<Eigen::Vector3d> pts(scaled.begin(s), scaled.begin(s) + scaled.size(s));
    if (polylineLength(pts) < minLength) continue;
    usable.push_back(s);
    roots.push_back(found->roots[c]);
  }
  if (usable.empty()) {
    return makeError(ErrorCode::BadDocument, "fit: every strand on the scalp is shorter than one grid cell (" +
                                                 centimetres(minLength) + ")");
  }
  if (static_cast<std::size_t>(options.guides) > usable.size()) {
    return makeError(ErrorCode::BadParameter, "fit: --guides " + std::to_string(options.guides) + " exceeds the " +
                                                  std::to_string(usable.size()) + " strands that can be guides");
  }
  std::vector<std::size_t> seeds;
  const std::vector<std::size_t> owner = clusterRoots(roots, static_cast<std::size_t>(options.guides), seeds);
  HairstyleFit fit;
  fit.used = found->strands.size();
  fit.leftOut = strands.strandCount() - fit.used;
  std::vector<Eigen::Vector3d> mean(seeds.size(), Eigen::Vector3d::Zero());
  std::vector<std::size_t> members(seeds.size(), 0);
  for (std::size_t i = 0; i < roots.size(); ++i) {
    mean[owner[i]] += roots[i];
    ++members[owner[i]];
  }
  std::vector<std::size_t> guide(seeds.size());
  std::vector<double> best(seeds.size(), std::numeric_limits<double>::infinity());
  for (std::size_t i = 0; i < roots.size(); ++i) {
    const std::size_t k = owner[i];
    const double d = (roots[i] - mean[k] / static_cast<double>(members[k])).squaredNorm();
    if (d < best[k]) {
      best[k] = d;
      guide[k] = i;
    }
  }
  base.curves.clear();
  for (std::size_t k = 0; k < seeds.size(); ++k) {
    FitGuide g;
    g.strand = usable[guide[k]];
    g.members = members[k];
    const std::vector<Eigen::Vector3d> pts(scaled.begin(g.strand), scaled.begin(g.strand) + scaled.size(g.strand));
    base.curves.push_back(guideCurve(pts, options, g));
    fit.guides.push_back(g);
  }
  base.edits.clear();
  base.wisps.count = static_cast<int>(seeds.size());
  base.wisps.strands = static_cast<int>(std::max<std::size_t>(
      1, (fit.used + seeds.size() / 2) / seeds.size()));
  fit.document = std::move(base);
  return fit;
}

FitDistances fitDistances(const StrandSet& input, const StrandSet& grown) {
  return {distancesToStrands(input, grown), distancesToStrands(grown, input)};
}

}  // namespace hf
