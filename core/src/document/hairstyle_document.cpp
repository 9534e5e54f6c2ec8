// SPDX-License-Identifier: GPL-3.0-or-later
#include "hf/document/hairstyle_document.h"

#include "hf/document/size_budget.h"

#include <cmath>
#include <sstream>

namespace hf {
namespace {

std::string show(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

Unexpected bad(const std::string& key, const std::string& what) {
  return makeError(ErrorCode::BadParameter, key + ": " + what);
}

/// Head-space points within kMaxCoordinate of the origin on every axis.
Expected<void> checkPoints(const std::vector<Eigen::Vector3d>& points, const std::string& key) {
  if (points.size() > kMaxPoints) {
    return bad(key, "at most " + std::to_string(kMaxPoints) + " points, got " + std::to_string(points.size()));
  }
  for (std::size_t i = 0; i < points.size(); ++i) {
    // allFinite first: Eigen's maxCoeff skips a NaN coefficient.
    if (!points[i].allFinite() || !(points[i].cwiseAbs().maxCoeff() <= kMaxCoordinate)) {
      return bad(key + "[" + std::to_string(i) + "]", "coordinates must be in [-" + show(kMaxCoordinate) + ", " +
                                                          show(kMaxCoordinate) + "] m");
    }
  }
  return {};
}

Expected<void> checkStroke(const Stroke& stroke, const std::string& key) {
  const Camera& c = stroke.camera;
  for (const auto& [name, v] : {std::pair{"position", c.position}, {"focal_point", c.focalPoint}, {"view_up", c.viewUp}}) {
    if (!(v.cwiseAbs().maxCoeff() <= kMaxCoordinate)) {
      return bad(key + ".camera." + name, "coordinates must be in [-" + show(kMaxCoordinate) + ", " +
                                              show(kMaxCoordinate) + "]");
    }
  }
  if (stroke.points.size() > kMaxPoints) {
    return bad(key + ".points", "at most " + std::to_string(kMaxPoints) + " points, got " + std::to_string(stroke.points.size()));
  }
  for (std::size_t i = 0; i < stroke.points.size(); ++i) {
    if (!(stroke.points[i].cwiseAbs().maxCoeff() <= kMaxStrokePixel)) {
      return bad(key + ".points[" + std::to_string(i) + "]", "pixels must be in [-" + show(kMaxStrokePixel) + ", " +
                                                                 show(kMaxStrokePixel) + "]");
    }
  }
  return {};
}

/// A sketched stroke must run at least kMinStrokePixels (a click is not a curve).
Expected<void> checkStrokeLength(const Stroke& stroke, const std::string& key) {
  const double pixels = strokePixelLength(stroke);
  if (pixels >= kMinStrokePixels) return {};
  return bad(key, show(std::round(pixels * 10.0) / 10.0) + " px long, draw at least " +
                      show(kMinStrokePixels) + " px");
}

Expected<void> checkCurve(const HairCurve& curve, const std::string& key, const GridSpec& grid) {
  if (auto ok = checkPoints(curve.points, key + ".points"); !ok) return ok;
  if (auto ok = checkPoints(curve.circle, key + ".circle"); !ok) return ok;
  if (curve.stroke) {
    if (auto ok = checkStroke(*curve.stroke, key + ".stroke"); !ok) return ok;
    if (auto ok = checkStrokeLength(*curve.stroke, key + ".stroke"); !ok) return ok;
  } else if (curve.points.size() >= 2 && std::isfinite(grid.cell)) {
    // Shorter than a grid cell, a curve sets at most a node or two of the field.
    const double length = polylineLength(curve.points);
    if (!(length >= grid.cell)) {
      return bad(key + ".points", show(std::round(length * 1.0e4) / 10.0) +
                                      " mm long, shorter than a grid cell (grid.cell = " +
                                      show(grid.cell * 1000.0) + " mm)");
    }
  }
  if (curve.circleStroke) {
    if (auto ok = checkStroke(*curve.circleStroke, key + ".circle_stroke"); !ok) return ok;
    if (auto ok = checkStrokeLength(*curve.circleStroke, key + ".circle_stroke"); !ok) return ok;
  }
  return {};
}

}  // namespace

double strokePixelLength(const Stroke& stroke) {
  double length = 0.0;
  for (std::size_t i = 1; i < stroke.points.size(); ++i) {
    length += (stroke.points[i] - stroke.points[i - 1]).norm();
  }
  return length;
}

double polylineLength(const std::vector<Eigen::Vector3d>& points) {
  double length = 0.0;
  for (std::size_t i = 1; i < points.size(); ++i) length += (points[i] - points[i - 1]).norm();
  return length;
}

const char* curveTypeName(CurveType type) {
  switch (type) {
    case CurveType::Straight: return "straight";
    case CurveType::Ponytail: return "ponytail";
    case CurveType::Curl: return "curl";
  }
  return "straight";
}

const char* editTypeName(EditType type) {
  switch (type) {
    case EditType::Cut: return "cut";
    case EditType::Curl: return "curl";
    case EditType::Drag: return "drag";
    case EditType::Regenerate: return "regenerate";
  }
  return "cut";
}

Expected<void> validateDocument(const HairstyleDocument& d) {
  auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  if (!positive(d.head.scale)) return bad("head.scale", "must be a positive number, got " + show(d.head.scale));
  if (!positive(d.grid.cell)) return bad("grid.cell", "must be a positive length in metres, got " + show(d.grid.cell));
  if (!(std::isfinite(d.grid.padding) && d.grid.padding >= 0.0)) {
    return bad("grid.padding", "must be zero or a positive length in metres, got " + show(d.grid.padding));
  }
  if (!(std::isfinite(d.field.sigma) && d.field.sigma > 0.0 && d.field.sigma <= 1.0)) {
    return bad("field.sigma", "must be in (0, 1], got " + show(d.field.sigma));
  }
  if (!(d.field.tieOffset >= 0.0 && d.field.tieOffset <= kMaxTieOffset)) {
    return bad("field.tie_offset", "must be in [0, " + show(kMaxTieOffset) + "] m, got " + show(d.field.tieOffset));
  }
  if (!(std::isfinite(d.growth.step) && d.growth.step >= kMinGrowthStep)) {
    return bad("growth.step", "must be a length of at least " + show(kMinGrowthStep) + " m, got " + show(d.growth.step));
  }
  // Field magnitudes lie in [0, 1] (constraints fall from 1 to growth.stop along a curve).
  if (!(d.growth.stop >= 0.0 && d.growth.stop <= 1.0)) {
    return bad("growth.stop", "must be in [0, 1], got " + show(d.growth.stop));
  }
  if (d.growth.maxNodes < 1 || d.growth.maxNodes > 100000) {
    return bad("growth.max_nodes", "must be in [1, 100000], got " + std::to_string(d.growth.maxNodes));
  }
  if (d.wisps.count < 1 || d.wisps.count > 100000) {
    return bad("wisps.count", "must be in [1, 100000], got " + std::to_string(d.wisps.count));
  }
  if (d.wisps.strands < 1 || d.wisps.strands > 100000) {
    return bad("wisps.strands", "must be in [1, 100000], got " + std::to_string(d.wisps.strands));
  }
  if (static_cast<double>(d.wisps.count) * d.wisps.strands > 2.0e6) {
    return bad("wisps", "count x strands must not exceed 2,000,000, got " +
                            std::to_string(static_cast<long long>(d.wisps.count) * d.wisps.strands));
  }
  if (auto fits = checkSizeBudget(d); !fits) return fits;  // memory, before anything is allocated
  if (!(std::isfinite(d.wisps.density) && d.wisps.density > 0.0 && d.wisps.density <= 1.0)) {
    return bad("wisps.density", "must be in (0, 1], got " + show(d.wisps.density));
  }
  if (d.wisps.lengthSpread < 0) {
    return bad("wisps.length_spread", "must not be negative, got " + std::to_string(d.wisps.lengthSpread));
  }
  if (d.wisps.deviation.empty()) return bad("wisps.deviation", "needs at least one [s, d] knot");
  if (d.wisps.deviation.size() > kMaxPoints) {
    return bad("wisps.deviation", "at most " + std::to_string(kMaxPoints) + " knots, got " +
                                      std::to_string(d.wisps.deviation.size()));
  }
  for (std::size_t i = 0; i < d.wisps.deviation.size(); ++i) {
    const auto& k = d.wisps.deviation[i];
    const std::string key = "wisps.deviation[" + std::to_string(i) + "]";
    if (!(std::isfinite(k.x()) && k.x() >= 0.0 && k.x() <= 1.0)) return bad(key, "s must be in [0, 1], got " + show(k.x()));
    if (!(k.y() >= 0.0 && k.y() <= kMaxDeviation)) {
      return bad(key, "d must be in [0, " + show(kMaxDeviation) + "], got " + show(k.y()));
    }
    if (i > 0 && !(k.x() > d.wisps.deviation[i - 1].x())) return bad(key, "s values must ascend strictly");
  }
  if (!(std::abs(d.wisps.twist) <= kMaxTwistDegrees)) {
    return bad("wisps.twist", "must be an angle in [-" + show(kMaxTwistDegrees) + ", " + show(kMaxTwistDegrees) +
                                  "] degrees, got " + show(d.wisps.twist));
  }
  if (d.curves.size() > kMaxCurves) {
    return bad("curves", "at most " + std::to_string(kMaxCurves) + " curves, got " + std::to_string(d.curves.size()));
  }
  if (d.edits.size() > kMaxEdits) {
    return bad("edits", "at most " + std::to_string(kMaxEdits) + " edits, got " + std::to_string(d.edits.size()));
  }
  for (std::size_t c = 0; c < d.curves.size(); ++c) {
    if (auto ok = checkCurve(d.curves[c], "curves[" + std::to_string(c) + "]", d.grid); !ok) return ok;
  }
  for (std::size_t e = 0; e < d.edits.size(); ++e) {
    const WispEdit& edit = d.edits[e];
    const std::string key = "edits[" + std::to_string(e) + "]";
    for (std::size_t w = 0; w < edit.wisps.size(); ++w) {
      if (edit.wisps[w] < 0) return bad(key + ".wisps[" + std::to_string(w) + "]", "must not be negative");
    }
    if (!edit.roots.empty()) {
      if (auto ok = checkPoints(edit.roots, key + ".roots"); !ok) return ok;
      if (edit.roots.size() != edit.wisps.size()) {
        return bad(key + ".roots", "needs one root per wisp (" + std::to_string(edit.wisps.size()) + " wisps, " +
                                       std::to_string(edit.roots.size()) + " roots)");
      }
    }
    if (edit.type == EditType::Drag) {
      if (edit.node < 0) return bad(key + ".node", "must not be negative");
      if (!(edit.grab <= 1.0)) return bad(key + ".grab", "must be a fraction in [0, 1], got " + show(edit.grab));
      if (!(edit.translation.norm() <= kMaxDragLength)) {
        return bad(key + ".translation", "must be at most " + show(kMaxDragLength) + " m long, got " +
                                             show(edit.translation.norm()) + " m");
      }
    }
    if (edit.type == EditType::Cut || edit.type == EditType::Curl) {
      if (auto ok = checkStroke(edit.stroke, key + ".stroke"); !ok) return ok;
    }
    if (edit.curves.size() > kMaxCurves) {
      return bad(key + ".curves", "at most " + std::to_string(kMaxCurves) + " curves, got " + std::to_string(edit.curves.size()));
    }
    for (std::size_t c = 0; c < edit.curves.size(); ++c) {
      if (auto ok = checkCurve(edit.curves[c], key + ".curves[" + std::to_string(c) + "]", d.grid); !ok) return ok;
    }
  }
  return {};
}

}  // namespace hf
