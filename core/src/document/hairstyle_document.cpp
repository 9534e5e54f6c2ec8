// SPDX-License-Identifier: GPL-3.0-or-later
#include "hf/document/hairstyle_document.h"

#include "hf/document/size_budget.h"

#include <cmath>
#include <sstream>
#include <type_traits>
#include <variant>

#include "hf/assert.h"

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

ParameterValue parameterValue(HairstyleDocument& d, const Parameter& parameter) {
  const std::string_view key = parameter.key;
  HairlineRule& rule = d.head.scalp.rule;
  if (key == params::kHeadMesh.key) return &d.head.mesh;
  if (key == params::kHeadScale.key) return &d.head.scale;
  if (key == params::kScalpMesh.key) return &d.head.scalp.mesh;
  if (key == params::kCrownDepth.key) return &rule.crownDepth;
  if (key == params::kForeheadDepth.key) return &rule.foreheadDepth;
  if (key == params::kFaceNormalZ.key) return &rule.faceNormalZ;
  if (key == params::kGridCell.key) return &d.grid.cell;
  if (key == params::kGridPadding.key) return &d.grid.padding;
  if (key == params::kFieldSigma.key) return &d.field.sigma;
  if (key == params::kFieldSampling.key) return &d.field.sampling;
  if (key == params::kTieOffset.key) return &d.field.tieOffset;
  if (key == params::kFieldMethod.key) return &d.field.method;
  if (key == params::kGrowthStep.key) return &d.growth.step;
  if (key == params::kGrowthStop.key) return &d.growth.stop;
  if (key == params::kMaxNodes.key) return &d.growth.maxNodes;
  if (key == params::kWispCount.key) return &d.wisps.count;
  if (key == params::kWispStrands.key) return &d.wisps.strands;
  if (key == params::kWispDensity.key) return &d.wisps.density;
  if (key == params::kLengthSpread.key) return &d.wisps.lengthSpread;
  if (key == params::kDeviation.key) return &d.wisps.deviation;
  if (key == params::kTwist.key) return &d.wisps.twist;
  HF_ASSERT(key == params::kSeed.key, "a parameter of the table");
  return &d.seed;
}

bool sameParameter(const HairstyleDocument& a, const HairstyleDocument& b,
                   const Parameter& parameter) {
  // Only read through these: parameterValue takes a mutable document to hand out one binding.
  const ParameterValue x = parameterValue(const_cast<HairstyleDocument&>(a), parameter);
  const ParameterValue y = parameterValue(const_cast<HairstyleDocument&>(b), parameter);
  return std::visit(
      [&y](auto* p) { return *p == *std::get<decltype(p)>(y); }, x);
}

double parameterNumber(const HairstyleDocument& d, const Parameter& parameter) {
  const ParameterValue value = parameterValue(const_cast<HairstyleDocument&>(d), parameter);
  if (const auto* integer = std::get_if<int*>(&value)) return **integer;
  HF_ASSERT(std::holds_alternative<double*>(value), "a number or integer parameter");
  return *std::get<double*>(value);
}

void setParameterNumber(HairstyleDocument& d, const Parameter& parameter, double value) {
  const ParameterValue target = parameterValue(d, parameter);
  if (auto* const* integer = std::get_if<int*>(&target)) {
    **integer = static_cast<int>(std::lround(value));
    return;
  }
  HF_ASSERT(std::holds_alternative<double*>(target), "a number or integer parameter");
  *std::get<double*>(target) = value;
}

std::size_t choiceIndex(const HairstyleDocument& d, const Parameter& parameter) {
  const ParameterValue value = parameterValue(const_cast<HairstyleDocument&>(d), parameter);
  if (const auto* sampling = std::get_if<Sampling*>(&value)) return static_cast<std::size_t>(**sampling);
  HF_ASSERT(std::holds_alternative<FieldMethod*>(value), "a choice parameter");
  return static_cast<std::size_t>(*std::get<FieldMethod*>(value));
}

void setChoiceIndex(HairstyleDocument& d, const Parameter& parameter, std::size_t index) {
  HF_ASSERT(index < parameter.choices.size(), "one of the parameter's choices");
  const ParameterValue target = parameterValue(d, parameter);
  if (auto* const* sampling = std::get_if<Sampling*>(&target)) {
    **sampling = static_cast<Sampling>(index);
    return;
  }
  HF_ASSERT(std::holds_alternative<FieldMethod*>(target), "a choice parameter");
  *std::get<FieldMethod*>(target) = static_cast<FieldMethod>(index);
}

namespace {

/// Every number and integer of the table within its range (a number also finite).
Expected<void> checkRanges(const HairstyleDocument& d) {
  for (const ParameterSection& section : kParameterSections) {
    for (const Parameter* p : section.parameters) {
      if (p->type != ParameterType::Number && p->type != ParameterType::Integer) continue;
      const double value = parameterNumber(d, *p);
      if (std::isfinite(value) && p->range.contains(value)) continue;
      const std::string text = p->type == ParameterType::Integer
                                   ? std::to_string(static_cast<long long>(value))
                                   : numberText(value);
      const bool any = std::isinf(p->range.lo) && std::isinf(p->range.hi);
      const std::string range = rangeText(*p);
      const std::string must = any ? "a finite number" : range[0] == '[' || range[0] == '(' ? "in " + range : range;
      return bad(std::string(p->key), "must be " + must + ", got " + text);
    }
  }
  return {};
}

Expected<void> checkDeviation(const std::vector<Eigen::Vector2d>& knots) {
  if (knots.empty()) return bad("wisps.deviation", "needs at least one [s, d] knot");
  if (knots.size() > kMaxPoints) {
    return bad("wisps.deviation", "at most " + std::to_string(kMaxPoints) + " knots, got " +
                                      std::to_string(knots.size()));
  }
  const Bound& dRange = params::kDeviation.range;
  for (std::size_t i = 0; i < knots.size(); ++i) {
    const auto& k = knots[i];
    const std::string key = "wisps.deviation[" + std::to_string(i) + "]";
    if (!(std::isfinite(k.x()) && k.x() >= 0.0 && k.x() <= 1.0)) return bad(key, "s must be in [0, 1], got " + show(k.x()));
    if (!dRange.contains(k.y())) return bad(key, "d must be " + dRange.describe() + ", got " + show(k.y()));
    if (i > 0 && !(k.x() > knots[i - 1].x())) return bad(key, "s values must ascend strictly");
  }
  return {};
}

Expected<void> checkEdit(const WispEdit& edit, const std::string& key, const GridSpec& grid) {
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
    if (auto ok = checkCurve(edit.curves[c], key + ".curves[" + std::to_string(c) + "]", grid); !ok) return ok;
  }
  return {};
}

}  // namespace

Expected<void> validateDocument(const HairstyleDocument& d) {
  if (auto ok = checkRanges(d); !ok) return ok;
  if (static_cast<double>(d.wisps.count) * d.wisps.strands > 2.0e6) {
    return bad("wisps", "count x strands must not exceed 2,000,000, got " +
                            std::to_string(static_cast<long long>(d.wisps.count) * d.wisps.strands));
  }
  if (auto fits = checkSizeBudget(d); !fits) return fits;  // memory, before anything is allocated
  if (auto ok = checkDeviation(d.wisps.deviation); !ok) return ok;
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
    if (auto ok = checkEdit(d.edits[e], "edits[" + std::to_string(e) + "]", d.grid); !ok) return ok;
  }
  return {};
}

}  // namespace hf
