// SPDX-License-Identifier: GPL-3.0-or-later
#include "hf/constraints/curve_geometry.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <numbers>
#include <sstream>
#include <string>

namespace hf {
namespace {

/// Sine of the smallest angle between a camera's view direction and its view_up.
constexpr double kMinViewUpSine = 1e-9;
/// Slack (in spacings) so a curve whose length is a whole number of spacings is not given one
/// segment more by rounding.
constexpr double kWholeSpacingSlack = 1e-9;

struct CameraFrame {
  Eigen::Vector3d eye, forward, up, right;
  double tanHalf = 0.0, aspect = 1.0;
};

CameraFrame frameOf(const Camera& camera) {
  CameraFrame f;
  f.eye = camera.position;
  f.forward = (camera.focalPoint - camera.position).normalized();
  f.right = f.forward.cross(camera.viewUp).normalized();
  f.up = f.right.cross(f.forward);
  f.tanHalf = std::tan(0.5 * camera.viewAngle * std::numbers::pi / 180.0);
  f.aspect = static_cast<double>(camera.width) / static_cast<double>(camera.height);
  return f;
}

Expected<void> checkCamera(const Camera& camera) {
  const Eigen::Vector3d d = camera.focalPoint - camera.position;
  if (!(d.norm() > 0.0)) {
    return makeError(ErrorCode::BadStroke, "camera position and focal_point coincide");
  }
  if (!(d.normalized().cross(camera.viewUp).norm() > kMinViewUpSine)) {
    return makeError(ErrorCode::BadStroke, "camera view_up is parallel to the view direction");
  }
  if (camera.width <= 0 || camera.height <= 0) {
    return makeError(ErrorCode::BadStroke, "camera width and height must be positive");
  }
  if (!(camera.viewAngle > 0.0 && camera.viewAngle < 180.0)) {
    return makeError(ErrorCode::BadStroke, "camera view_angle must be in (0, 180) degrees");
  }
  return {};
}

std::vector<double> arcLengths(const std::vector<Eigen::Vector3d>& points) {
  std::vector<double> s(points.size(), 0.0);
  for (std::size_t i = 1; i < points.size(); ++i) s[i] = s[i - 1] + (points[i] - points[i - 1]).norm();
  return s;
}

std::string curveName(std::size_t index) { return "curves[" + std::to_string(index) + "]"; }

/// Shortest text that reads back as `value`, in the "%g" style for messages.
std::string shortText(double value) {
  std::ostringstream out;
  out << std::setprecision(4) << value;
  return out.str();
}

Unexpected prefixed(const std::string& prefix, const Error& error) {
  return Unexpected{Error{error.code, prefix + ": " + error.message}};
}

/// Metres as millimetres with one decimal ("2.1").
std::string millimetres(double metres) { return shortText(std::round(metres * 1.0e4) / 10.0); }

/// What a stroke of `type` draws, for messages.
std::string strokeName(CurveType type) {
  switch (type) {
    case CurveType::Straight: return "straight stroke";
    case CurveType::Curl: return "curl stroke";
    case CurveType::Ponytail: return "ponytail tail";
  }
  return "stroke";
}

/// An error when the stroke runs fewer than kMinStrokePixels.
Expected<void> checkPixelLength(const Stroke& stroke, const std::string& name) {
  const double pixels = strokePixelLength(stroke);
  if (pixels >= kMinStrokePixels) return {};
  return makeError(ErrorCode::BadStroke, name + ": " + shortText(std::round(pixels * 10.0) / 10.0) +
                                             " px long, draw at least " + shortText(kMinStrokePixels) + " px");
}

/// An error when `points` are shorter than `minLength` (one grid cell).
Expected<void> checkHeadLength(const std::vector<Eigen::Vector3d>& points, double minLength,
                               const std::string& name) {
  const double length = polylineLength(points);
  if (!(minLength > 0.0) || length >= minLength) return {};
  return makeError(ErrorCode::BadStroke, name + ": " + millimetres(length) +
                                             " mm long on the head, shorter than a grid cell (" +
                                             millimetres(minLength) + " mm); draw it longer");
}

}  // namespace

double distanceToPolyline(const Eigen::Vector3d& p, const std::vector<Eigen::Vector3d>& line) {
  if (line.empty()) return 0.0;
  double best = (p - line.front()).squaredNorm();
  for (std::size_t i = 1; i < line.size(); ++i) {
    const Eigen::Vector3d a = line[i - 1], ab = line[i] - a;
    const double l2 = ab.squaredNorm();
    const double t = l2 > 0.0 ? std::clamp((p - a).dot(ab) / l2, 0.0, 1.0) : 0.0;
    best = std::min(best, (p - (a + t * ab)).squaredNorm());
  }
  return std::sqrt(best);
}

std::pair<Eigen::Vector3d, Eigen::Vector3d> pixelRay(const Camera& camera, const Eigen::Vector2d& px) {
  const CameraFrame f = frameOf(camera);
  const double x = 2.0 * px.x() / camera.width - 1.0;
  const double y = 1.0 - 2.0 * px.y() / camera.height;
  const Eigen::Vector3d dir =
      (f.forward + f.tanHalf * (y * f.up + x * f.aspect * f.right)).normalized();
  return {f.eye, dir};
}

Eigen::Vector2d projectToPixel(const Camera& camera, const Eigen::Vector3d& p) {
  const CameraFrame f = frameOf(camera);
  const Eigen::Vector3d d = p - f.eye;
  const double depth = d.dot(f.forward);
  const double x = d.dot(f.right) / (depth * f.tanHalf * f.aspect);
  const double y = d.dot(f.up) / (depth * f.tanHalf);
  return {0.5 * (x + 1.0) * camera.width, 0.5 * (1.0 - y) * camera.height};
}

Expected<std::vector<Eigen::Vector3d>> unprojectStroke(const Stroke& stroke, const HeadModel& head) {
  if (auto ok = checkCamera(stroke.camera); !ok) return Unexpected{ok.error()};
  if (stroke.points.size() < 2) {
    return makeError(ErrorCode::BadStroke, "a stroke needs at least two samples");
  }
  const CameraFrame f = frameOf(stroke.camera);
  const auto [origin, dir] = pixelRay(stroke.camera, stroke.points.front());
  const auto hit = head.scalpRayHit(origin, dir);
  if (!hit) {
    const bool onHead = head.headRayHit(origin, dir).has_value();
    return makeError(ErrorCode::BadStroke,
                     onHead ? "the stroke starts on the head but not on the scalp"
                            : "the stroke's first point misses the head");
  }
  // Every other sample goes on the plane through p facing the camera (same depth as p).
  const double depth = (hit->point - f.eye).dot(f.forward);
  std::vector<Eigen::Vector3d> points{hit->point};
  for (std::size_t i = 1; i < stroke.points.size(); ++i) {
    const auto [o, d] = pixelRay(stroke.camera, stroke.points[i]);
    points.push_back(o + d * (depth / d.dot(f.forward)));
  }
  return points;
}

std::vector<Eigen::Vector3d> liftOffHead(std::vector<Eigen::Vector3d> points, const HeadModel& head, double clearance,
                                         const Stroke* stroke) {
  if (!(clearance > 0.0)) return points;
  for (std::size_t i = 1; i < points.size(); ++i) {
    if (!points[i].allFinite()) continue;  // refused later, naming the point
    const ClosestPoint near = head.closestHeadPoint(points[i]);
    if (!near.inside && near.distance >= clearance) continue;
    Eigen::Vector3d surface = near.point, normal = near.normal;
    if (near.inside && stroke != nullptr && i < stroke->points.size()) {
      const auto [origin, dir] = pixelRay(stroke->camera, stroke->points[i]);
      if (const auto hit = head.headRayHit(origin, dir)) {
        surface = hit->point;
        normal = head.closestHeadPoint(hit->point).normal;
      }
    }
    points[i] = surface + clearance * normal;
  }
  return points;
}

std::vector<Eigen::Vector3d> unprojectAtDepth(const Stroke& stroke, const Eigen::Vector3d& depthPoint) {
  const CameraFrame f = frameOf(stroke.camera);
  const double depth = (depthPoint - f.eye).dot(f.forward);
  std::vector<Eigen::Vector3d> points;
  points.reserve(stroke.points.size());
  for (const auto& px : stroke.points) {
    const auto [o, d] = pixelRay(stroke.camera, px);
    points.push_back(o + d * (depth / d.dot(f.forward)));
  }
  return points;
}

Expected<std::vector<Eigen::Vector3d>> projectStrokeOnScalp(const Stroke& stroke,
                                                            const HeadModel& head) {
  if (auto ok = checkCamera(stroke.camera); !ok) return Unexpected{ok.error()};
  std::vector<Eigen::Vector3d> points;
  for (const auto& px : stroke.points) {
    const auto [o, d] = pixelRay(stroke.camera, px);
    if (const auto hit = head.scalpRayHit(o, d)) points.push_back(hit->point);
  }
  if (points.size() < 3) {
    return makeError(ErrorCode::BadStroke, "only " + std::to_string(points.size()) + " of " +
                                               std::to_string(stroke.points.size()) +
                                               " circle samples hit the scalp (at least 3 must)");
  }
  return points;
}

Expected<void> checkStroke(const Stroke& stroke, CurveType type, const HeadModel& head,
                           const GridSpec& grid) {
  const std::string name = strokeName(type);
  if (auto ok = checkPixelLength(stroke, name); !ok) return ok;
  const auto points = unprojectStroke(stroke, head);
  if (!points) return prefixed(name, points.error());
  return checkHeadLength(*points, grid.cell, name);
}

Expected<void> checkCircleStroke(const Stroke& circle, const HeadModel& head) {
  const std::string name = "ponytail circle";
  if (auto ok = checkCamera(circle.camera); !ok) return prefixed(name, ok.error());
  if (auto ok = checkPixelLength(circle, name); !ok) return ok;
  std::size_t onScalp = 0, onFace = 0;
  for (const auto& px : circle.points) {
    const auto [o, d] = pixelRay(circle.camera, px);
    if (head.scalpRayHit(o, d)) {
      ++onScalp;
    } else if (head.headRayHit(o, d)) {
      ++onFace;
    }
  }
  const std::size_t n = circle.points.size();
  if (onScalp >= 3 && 2 * onScalp >= n) return {};
  return makeError(ErrorCode::BadStroke,
                   name + ": only " + std::to_string(onScalp) + " of " + std::to_string(n) +
                       " samples are on the scalp (" + std::to_string(onFace) + " on the face, " +
                       std::to_string(n - onScalp - onFace) +
                       " miss the head); draw the circle on the scalp");
}

std::vector<Eigen::Vector3d> resampleCurve(const std::vector<Eigen::Vector3d>& points,
                                           double spacing, int passes) {
  if (points.size() < 2 || !(spacing > 0.0)) return points;
  const std::vector<double> s = arcLengths(points);
  const double total = s.back();
  if (!(total > 0.0) || !std::isfinite(total)) return {points.front()};
  // Callers refuse curves longer than kMaxCurveSamples steps (checkCurveLength); the clamp
  // keeps the count, and the cast, bounded for any other input.
  const double wanted = std::min(std::ceil(total / spacing - kWholeSpacingSlack),
                                 static_cast<double>(kMaxCurveSamples));
  const auto segments = std::max<std::size_t>(1, static_cast<std::size_t>(wanted));
  std::vector<Eigen::Vector3d> out;
  out.reserve(segments + 1);
  std::size_t j = 0;
  for (std::size_t i = 0; i <= segments; ++i) {
    const double target = total * static_cast<double>(i) / static_cast<double>(segments);
    while (j + 2 < s.size() && s[j + 1] < target) ++j;
    const double len = s[j + 1] - s[j];
    const double t = len > 0.0 ? std::clamp((target - s[j]) / len, 0.0, 1.0) : 0.0;
    out.push_back((1.0 - t) * points[j] + t * points[j + 1]);
  }
  for (int pass = 0; pass < passes; ++pass) {
    std::vector<Eigen::Vector3d> next = out;
    for (std::size_t i = 1; i + 1 < out.size(); ++i) {
      next[i] = 0.5 * out[i] + 0.25 * (out[i - 1] + out[i + 1]);
    }
    out = std::move(next);
  }
  return out;
}

Expected<void> checkCurveLength(const std::vector<Eigen::Vector3d>& points, double spacing) {
  if (points.size() < 2) return {};
  const double length = arcLengths(points).back();
  if (spacing > 0.0 && length / spacing <= static_cast<double>(kMaxCurveSamples)) return {};
  return makeError(ErrorCode::BadDocument,
                   "is " + shortText(length) + " m long; resampled every " + shortText(spacing) +
                       " m a curve may be at most " + shortText(spacing * kMaxCurveSamples) + " m");
}

Expected<CurveGeometry> fitCurl(const std::vector<Eigen::Vector3d>& wavy, double spacing) {
  if (wavy.size() < 5) {
    return makeError(ErrorCode::BadStroke, "a curl curve needs at least five samples");
  }
  // The stroke's plane: the eigenvector of the smallest covariance eigenvalue is its normal.
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& p : wavy) mean += p;
  mean /= static_cast<double>(wavy.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const auto& p : wavy) cov += (p - mean) * (p - mean).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  const Eigen::Vector3d normal = eig.eigenvectors().col(0);

  // Signed curvature about the plane normal; its sign changes are the inflexions, which on a
  // wave lie on the centre curve.
  std::vector<double> kappa(wavy.size(), 0.0);
  for (std::size_t i = 1; i + 1 < wavy.size(); ++i) {
    kappa[i] = (wavy[i] - wavy[i - 1]).cross(wavy[i + 1] - wavy[i]).dot(normal);
  }
  kappa.front() = kappa[1];
  kappa.back() = kappa[wavy.size() - 2];
  double kmax = 0.0;
  for (const double k : kappa) kmax = std::max(kmax, std::abs(k));
  const double noise = 0.05 * kmax;  // sign flips of tiny curvature are jitter, not waves
  CurlFit fit;
  std::vector<double> inflexionArc;
  const std::vector<double> arc = arcLengths(wavy);
  int lastSign = 0;
  std::size_t lastIndex = 0;
  for (std::size_t i = 1; i + 1 < wavy.size(); ++i) {
    if (std::abs(kappa[i]) < noise) continue;
    const int sign = kappa[i] > 0.0 ? 1 : -1;
    if (lastSign != 0 && sign != lastSign) {
      // Interpolate the zero crossing between the two significant samples.
      const double k0 = kappa[lastIndex], k1 = kappa[i];
      const double t = k0 / (k0 - k1);
      const double a = arc[lastIndex] + t * (arc[i] - arc[lastIndex]);
      std::size_t j = lastIndex;
      while (j + 1 < i && arc[j + 1] < a) ++j;
      const double len = arc[j + 1] - arc[j];
      const double u = len > 0.0 ? (a - arc[j]) / len : 0.0;
      fit.inflexions.push_back((1.0 - u) * wavy[j] + u * wavy[j + 1]);
      inflexionArc.push_back(a);
    }
    lastSign = sign;
    lastIndex = i;
  }
  if (fit.inflexions.size() < 2) {
    return makeError(ErrorCode::BadStroke,
                     "a curl curve needs at least two inflexions (draw at least one full wave); found " +
                         std::to_string(fit.inflexions.size()));
  }
  // Centre curve: the root, the inflexions, and the end projected onto the last wave's axis.
  std::vector<Eigen::Vector3d> centre{wavy.front()};
  for (const auto& p : fit.inflexions) centre.push_back(p);
  const Eigen::Vector3d& last = fit.inflexions.back();
  const Eigen::Vector3d axis = (last - fit.inflexions[fit.inflexions.size() - 2]).normalized();
  const double beyond = (wavy.back() - last).dot(axis);
  if (beyond > 0.25 * spacing) centre.push_back(last + beyond * axis);

  double halfPeriod = 0.0;
  for (std::size_t i = 1; i < fit.inflexions.size(); ++i) {
    halfPeriod += (fit.inflexions[i] - fit.inflexions[i - 1]).norm();
  }
  halfPeriod /= static_cast<double>(fit.inflexions.size() - 1);
  fit.frequency = 1.0 / (2.0 * halfPeriod);
  // A: mean over the complete half-waves of the largest distance from the centre curve.
  // One pass over the samples (arc ascends), each measured against the centre curve near its
  // half-wave (half-wave w runs between centre points w + 1 and w + 2; one segment more on
  // either side), so a stroke of many waves costs linear time, not samples x waves.
  double amplitude = 0.0;
  std::size_t i = 0;
  for (std::size_t w = 0; w + 1 < inflexionArc.size(); ++w) {
    double peak = 0.0;
    while (i < wavy.size() && !(arc[i] > inflexionArc[w])) ++i;
    const std::size_t from = w, to = std::min(centre.size(), w + 4);
    const std::vector<Eigen::Vector3d> near(centre.begin() + static_cast<std::ptrdiff_t>(from),
                                            centre.begin() + static_cast<std::ptrdiff_t>(to));
    for (std::size_t k = i; k < wavy.size() && arc[k] < inflexionArc[w + 1]; ++k) {
      peak = std::max(peak, distanceToPolyline(wavy[k], near));
    }
    amplitude += peak;
  }
  fit.amplitude = amplitude / static_cast<double>(inflexionArc.size() - 1);

  CurveGeometry geometry;
  geometry.type = CurveType::Curl;
  geometry.points = resampleCurve(centre, spacing, 2);
  geometry.wavy = wavy;
  geometry.curl = std::move(fit);
  return geometry;
}

Expected<CurveGeometry> buildCurveGeometry(const HairCurve& curve, std::size_t index,
                                           const HeadModel& head, const FieldSpec& field,
                                           const CurveOptions& options) {
  const std::string name = curveName(index);
  std::vector<Eigen::Vector3d> raw, onPlane;
  if (curve.stroke) {
    auto unprojected = unprojectStroke(*curve.stroke, head);
    if (!unprojected) return prefixed(name + ".stroke", unprojected.error());
    onPlane = *unprojected;
    raw = liftOffHead(std::move(*unprojected), head, options.headClearance, &*curve.stroke);
  } else {
    raw = liftOffHead(curve.points, head, options.headClearance);
  }
  if (raw.size() < 2) {
    return makeError(ErrorCode::BadDocument, name + ": a curve needs at least two points");
  }
  for (std::size_t i = 0; i < raw.size(); ++i) {
    if (!raw[i].allFinite()) {
      return makeError(ErrorCode::BadDocument,
                       name + ".points[" + std::to_string(i) + "]: not a finite point");
    }
  }
  // A stroke's length on §2.1.1's plane, as it was checked when drawn (checkStroke): lifting
  // lengthens a stroke that dips into the head, and must not let a too-short one through.
  if (auto ok = checkHeadLength(curve.stroke ? onPlane : raw, options.minLength, curve.stroke ? name + ".stroke" : name); !ok) {
    return Unexpected{ok.error()};
  }
  // Smoothing happens in resampleCurve; the curl needs its wave intact, so it gets one pass.
  const double spacing = curve.type == CurveType::Curl ? 0.5 * options.spacing : options.spacing;
  if (auto ok = checkCurveLength(raw, spacing); !ok) return prefixed(name, ok.error());
  CurveGeometry geometry;
  switch (curve.type) {
    case CurveType::Straight:
      geometry.type = CurveType::Straight;
      geometry.points = resampleCurve(raw, options.spacing, options.smoothingPasses);
      break;
    case CurveType::Curl: {
      const auto wavy = resampleCurve(raw, 0.5 * options.spacing, 1);
      auto fitted = fitCurl(wavy, options.spacing);
      if (!fitted) return prefixed(name, fitted.error());
      geometry = std::move(*fitted);
      break;
    }
    case CurveType::Ponytail: {
      std::vector<Eigen::Vector3d> circle;
      if (curve.circleStroke) {
        if (auto ok = checkCircleStroke(*curve.circleStroke, head); !ok) {
          return prefixed(name + ".circle_stroke", ok.error());
        }
        auto projected = projectStrokeOnScalp(*curve.circleStroke, head);
        if (!projected) return prefixed(name + ".circle_stroke", projected.error());
        circle = std::move(*projected);
      } else {
        circle = curve.circle;
      }
      if (circle.size() < 3) {
        return makeError(ErrorCode::BadDocument, name + ".circle: a ponytail circle needs at least three points");
      }
      Eigen::Vector3d centre = Eigen::Vector3d::Zero();
      for (const auto& p : circle) centre += p;
      centre /= static_cast<double>(circle.size());
      // O: the circle's centre taken to the scalp, then moved out along the normal (§2.1.2).
      const ClosestPoint onScalp = head.closestScalpPoint(centre);
      geometry.type = CurveType::Ponytail;
      geometry.circle = std::move(circle);
      geometry.tiePoint = onScalp.point + field.tieOffset * onScalp.normal;
      // The tail starts at O.
      raw.front() = geometry.tiePoint;
      if (auto ok = checkCurveLength(raw, options.spacing); !ok) return prefixed(name, ok.error());
      geometry.points = resampleCurve(raw, options.spacing, options.smoothingPasses);
      break;
    }
  }
  if (geometry.points.size() < 2) {
    return makeError(ErrorCode::BadDocument, name + ": the curve has no length");
  }
  return geometry;
}

namespace {

/// Calls visit(p) for every point of `g` the field grid must cover: none when `g` starts
/// outside the scalp's box plus `padding`.
template <class Visit>
void forEachCoveredPoint(const CurveGeometry& g, const Box3& scalp, double padding, Visit&& visit) {
  const Eigen::Vector3d pad = Eigen::Vector3d::Constant(padding);
  if (g.points.empty() || !Box3{scalp.min - pad, scalp.max + pad}.contains(g.points.front())) return;
  for (const auto& p : g.points) visit(p);
  for (const auto& p : g.wavy) visit(p);
  for (const auto& p : g.circle) visit(p);
  if (g.type == CurveType::Ponytail) visit(g.tiePoint);
}

}  // namespace

Box3 fieldGridBox(const Box3& scalp, const std::vector<CurveGeometry>& curves, double cell, double padding) {
  Box3 reach;
  for (const auto& g : curves) forEachCoveredPoint(g, scalp, padding, [&](const Eigen::Vector3d& p) { reach.extend(p); });
  if (scalp.empty() || reach.empty() || !(cell > 0.0)) return scalp;
  Box3 box = scalp;
  const double step = kGridGrowthCells * cell;
  for (int a = 0; a < 3; ++a) {
    if (reach.min[a] < box.min[a]) box.min[a] -= step * std::ceil((box.min[a] - reach.min[a]) / step);
    if (reach.max[a] > box.max[a]) box.max[a] += step * std::ceil((reach.max[a] - box.max[a]) / step);
  }
  return box;
}

CurveReach farthestCurveReach(const Box3& scalp, const std::vector<CurveGeometry>& curves, double padding) {
  // Per axis and side: {below, above} on y, {behind, in front of} on z, beside on x.
  static constexpr const char* kWords[3][2] = {{"beside", "beside"}, {"below", "above"}, {"behind", "in front of"}};
  CurveReach out;
  for (std::size_t k = 0; k < curves.size(); ++k) {
    forEachCoveredPoint(curves[k], scalp, padding, [&](const Eigen::Vector3d& p) {
      for (int a = 0; a < 3; ++a) {
        const double under = scalp.min[a] - p[a], over = p[a] - scalp.max[a];
        const double d = std::max(under, over);
        if (d > out.distance) {
          out.curve = static_cast<std::int64_t>(k);
          out.distance = d;
          out.direction = kWords[a][over >= under ? 1 : 0];
        }
      }
    });
  }
  return out;
}

}  // namespace hf
