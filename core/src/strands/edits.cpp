// SPDX-License-Identifier: GPL-3.0-or-later
#include "hf/strands/edits.h"

#include <Eigen/Geometry>
#include <cmath>
#include <string>

#include "hf/constraints/constraint_set.h"
#include "hf/field/vector_field.h"
#include "hf/strands/curl.h"

namespace hf {
namespace {

std::vector<Eigen::Vector3d> strandPoints(const StrandSet& set, std::size_t s) {
  return {set.begin(s), set.begin(s) + set.size(s)};
}

/// Every node but the root pushed out of the head.
void keepOutside(std::vector<Eigen::Vector3d>& strand, const EditContext& context) {
  for (std::size_t k = 1; k < strand.size(); ++k) strand[k] = context.samples->pushOut(strand[k], context.grow.clearance);
}

std::string editName(std::size_t index) { return "edits[" + std::to_string(index) + "]"; }

}  // namespace

Expected<CutPlane> cutPlaneOf(const Stroke& stroke) {
  if (stroke.points.size() < 2) return makeError(ErrorCode::BadStroke, "a cut stroke needs two samples");
  CutPlane plane;
  const auto [eye, first] = pixelRay(stroke.camera, stroke.points.front());
  const auto last = pixelRay(stroke.camera, stroke.points.back()).second;
  const Eigen::Vector3d n = first.cross(last);
  if (!(n.norm() > 1e-9)) return makeError(ErrorCode::BadStroke, "the cut stroke has no length");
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
    if ((hit - cut.back()).norm() > 1e-9) cut.push_back(hit);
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

EditResult applyEdits(const StrandSet& masters, const std::vector<WispEdit>& edits,
                      const EditContext& context) {
  EditResult result;
  const std::size_t wisps = masters.strandCount();
  std::vector<std::vector<Eigen::Vector3d>> strands(wisps);
  std::vector<StopReason> stops = masters.stop;
  for (std::size_t w = 0; w < wisps; ++w) strands[w] = strandPoints(masters, w);
  result.touched.assign(wisps, false);
  result.reports.resize(edits.size());

  for (std::size_t e = 0; e < edits.size(); ++e) {
    const WispEdit& edit = edits[e];
    EditReport& report = result.reports[e];
    auto refuse = [&](const std::string& why) { report.message = editName(e) + ": " + why; };
    if (!edit.enabled) {
      report.message = editName(e) + ": disabled";
      continue;
    }
    if (edit.wisps.empty()) {
      refuse("selects no wisp");
      continue;
    }
    bool missing = false;
    for (std::size_t i = 0; i < edit.wisps.size() && !missing; ++i) {
      if (edit.wisps[i] < 0 || static_cast<std::size_t>(edit.wisps[i]) >= wisps) {
        refuse("wisp " + std::to_string(edit.wisps[i]) + " does not exist (the hairstyle has " +
               std::to_string(wisps) + " wisps)");
        missing = true;
      }
    }
    if (missing) continue;

    // Work on copies so an edit that fails half way changes nothing.
    std::vector<std::pair<std::size_t, std::vector<Eigen::Vector3d>>> changed;
    std::optional<CurlSummary> curlSummary;  // an applied curl's figures
    switch (edit.type) {
      case EditType::Cut: {
        const auto plane = cutPlaneOf(edit.stroke);
        if (!plane) {
          refuse(plane.error().message);
          break;
        }
        for (const auto w : edit.wisps) {
          auto cut = cutStrand(strands[static_cast<std::size_t>(w)], *plane);
          if (cut) changed.emplace_back(static_cast<std::size_t>(w), std::move(*cut));
        }
        if (changed.empty()) refuse("the cut stroke crosses none of the selected masters");
        break;
      }
      case EditType::Curl: {
        Eigen::Vector3d centre = Eigen::Vector3d::Zero();
        std::size_t count = 0;
        for (const auto w : edit.wisps) {
          for (const auto& p : strands[static_cast<std::size_t>(w)]) centre += p;
          count += strands[static_cast<std::size_t>(w)].size();
        }
        centre /= static_cast<double>(std::max<std::size_t>(1, count));
        // The wavy curve is resampled every millimetre: a stroke unprojected to kilometres
        // (a very wide stroke) is refused before that, not resampled for minutes.
        constexpr double kCurlSpacing = 0.001;
        const std::vector<Eigen::Vector3d> unprojected = unprojectAtDepth(edit.stroke, centre);
        bool finite = true;
        for (const auto& p : unprojected) finite = finite && p.allFinite();
        if (!finite) {
          refuse("stroke: its samples do not unproject to finite points");
          break;
        }
        if (auto ok = checkCurveLength(unprojected, kCurlSpacing); !ok) {
          refuse("stroke: " + ok.error().message);
          break;
        }
        const auto wavy = resampleCurve(unprojected, kCurlSpacing, 1);
        const auto fit = fitCurl(wavy, 0.004);
        if (!fit) {
          refuse("stroke: " + fit.error().message);
          break;
        }
        // As a curl curve does (item 2 of issue 9): resampled to 8 segments a period first, so
        // the waves are smooth and have the stroke's period; the figures go in the report.
        const CurlParams params{fit->curl.amplitude, fit->curl.frequency};
        std::vector<std::vector<Eigen::Vector3d>> measured;
        for (const auto w : edit.wisps) {
          auto curled = curlStrand(resampleForCurl(strands[static_cast<std::size_t>(w)], params.frequency), params,
                                   context.upTarget);
          keepOutside(curled, context);
          curled.front() = strands[static_cast<std::size_t>(w)].front();
          measured.push_back(curled);
          changed.emplace_back(static_cast<std::size_t>(w), std::move(curled));
        }
        curlSummary = summariseCurl(params, measured);
        break;
      }
      case EditType::Drag: {
        for (const auto w : edit.wisps) {
          auto dragged = dragStrand(strands[static_cast<std::size_t>(w)], static_cast<std::size_t>(edit.node),
                                    edit.translation);
          keepOutside(dragged, context);
          changed.emplace_back(static_cast<std::size_t>(w), std::move(dragged));
        }
        break;
      }
      case EditType::Regenerate: {
        // §2.2.4: the new curves make a field of their own, and just these wisps regrow in it.
        std::vector<CurveGeometry> curves;
        for (std::size_t c = 0; c < edit.curves.size(); ++c) {
          auto g = buildCurveGeometry(edit.curves[c], c, context.samples->head(), context.field);
          if (!g) {
            refuse(g.error().message);
            curves.clear();
            break;
          }
          curves.push_back(std::move(*g));
        }
        if (curves.empty()) {
          if (report.message.empty()) refuse("needs at least one curve");
          break;
        }
        ConstraintOptions constraintOptions;
        constraintOptions.endMagnitude = context.grow.stop;
        const ConstraintSet constraints = buildConstraints(curves, *context.samples, constraintOptions);
        if (auto ok = checkEveryCurveConstrains(constraints, "curves"); !ok) {
          refuse(ok.error().message);
          break;
        }
        const VectorField field = solveField(constraints, *context.samples, FieldOptions{context.sigma});
        std::vector<Eigen::Vector3d> roots;
        std::vector<std::int32_t> ids;
        for (const auto w : edit.wisps) {
          roots.push_back(strands[static_cast<std::size_t>(w)].front());
          ids.push_back(w);
        }
        const StrandSet regrown = growMasters(field, *context.samples, roots, ids, context.grow);
        for (std::size_t i = 0; i < ids.size(); ++i) {
          changed.emplace_back(static_cast<std::size_t>(ids[i]), strandPoints(regrown, i));
          stops[static_cast<std::size_t>(ids[i])] = regrown.stop[i];
        }
        break;
      }
    }
    if (!report.message.empty()) continue;
    for (auto& [w, points] : changed) {
      points.front() = strands[w].front();  // roots never move
      if (edit.type == EditType::Cut) stops[w] = StopReason::Cut;
      strands[w] = std::move(points);
      result.touched[w] = true;
    }
    report.applied = true;
    if (curlSummary) {
      report.message = describeCurl(*curlSummary);
      report.curl = curlSummary;
    }
  }
  for (std::size_t w = 0; w < wisps; ++w) result.masters.add(strands[w], masters.wisp[w], true, stops[w]);
  return result;
}

}  // namespace hf
