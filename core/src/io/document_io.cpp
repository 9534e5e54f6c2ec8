// SPDX-License-Identifier: GPL-3.0-or-later
#include "hf/io/document_io.h"

#include <atomic>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <initializer_list>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <span>
#include <sstream>
#include <string_view>
#include <system_error>
#include <utility>
#include <variant>
#include <vector>

#include "hf/assert.h"
#include "hf/error_text.h"

#if defined(__unix__) || defined(__APPLE__)
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#define HF_DOCUMENT_IO_POSIX 1
#endif

namespace hf {

namespace {

// The document keeps the key order it was written in (ordered_json), so an unknown-key error
// names the first typo in file order and edits come back with their keys as the user wrote them.
using Json = nlohmann::ordered_json;

// === Paths and messages

/// The key path of `key` inside `parent`; a key the user wrote is escaped so that the message
/// naming it stays on one line.
std::string childPath(const std::string& parent, std::string_view key) {
  std::string out = parent;
  if (!out.empty()) out += '.';
  out += printable(key);
  return out;
}

std::string indexPath(const std::string& parent, std::size_t index) {
  return parent + "[" + std::to_string(index) + "]";
}

/// A JSON value as it appears in an error message: its text, shortened if long.
std::string quoteValue(const Json& value) {
  std::string text = value.dump(-1, ' ', false, Json::error_handler_t::replace);
  constexpr std::size_t kMaxLength = 40;
  if (text.size() > kMaxLength) text = text.substr(0, kMaxLength - 3) + "...";
  return printable(text);
}

// Ranges of values that are not parameters of the table (hf/document/parameters.h holds those).
constexpr Bound kAnyNumber{};
constexpr Bound kUnitClosed{0.0, false, 1.0, false};  // an edit's grab
constexpr Bound kViewAngle{0.0, true, 180.0, true};
constexpr Bound kCoordinate{-kMaxCoordinate, false, kMaxCoordinate, false};
constexpr Bound kPixel{-kMaxStrokePixel, false, kMaxStrokePixel, false};
constexpr Bound kDeviationSlope{-kMaxDeviation, false, kMaxDeviation, false};
const Bound& kDeviationRange = params::kDeviation.range;

// === Reading: every function returns false after recording the first error in `Reader`

class Reader {
 public:
  const Error& error() const { return error_; }

  bool fail(const std::string& path, const std::string& what) {
    error_ = Error{ErrorCode::BadDocument, (path.empty() ? "document" : path) + ": " + what};
    return false;
  }

  /// Checks that `value` is an object whose keys are all in `allowed`.
  bool object(const Json& value, const std::string& path,
              std::initializer_list<std::string_view> allowed) {
    return object(value, path, std::span<const std::string_view>(allowed.begin(), allowed.size()));
  }

  bool object(const Json& value, const std::string& path, std::span<const std::string_view> allowed) {
    if (!value.is_object()) {
      return fail(path, std::string("expected an object, got ") + value.type_name());
    }
    for (const auto& item : value.items()) {
      bool known = false;
      for (const auto key : allowed) known = known || item.key() == key;
      if (!known) return fail(childPath(path, item.key()), "unknown key");
    }
    return true;
  }

  /// An array of at most `maxCount` entries.
  bool array(const Json& value, const std::string& path, std::size_t maxCount, const char* what) {
    if (!value.is_array()) return fail(path, std::string("expected an array, got ") + value.type_name());
    if (value.size() > maxCount) {
      return fail(path, "at most " + std::to_string(maxCount) + " " + what + ", got " +
                            std::to_string(value.size()));
    }
    return true;
  }

  bool number(const Json& value, const std::string& path, const Bound& bound, double& out) {
    if (!value.is_number()) {
      return fail(path, std::string("expected a number, got ") + value.type_name());
    }
    const double x = value.get<double>();
    if (!std::isfinite(x)) return fail(path, "expected a finite number, got " + quoteValue(value));
    if (!bound.contains(x)) {
      return fail(path, "must be " + bound.describe() + ", got " + quoteValue(value));
    }
    out = x;
    return true;
  }

  bool integer(const Json& value, const std::string& path, std::int64_t lo, std::int64_t hi,
               std::int64_t& out) {
    std::int64_t n = 0;
    if (value.is_number_unsigned()) {
      // Every caller's upper bound is non-negative.
      const auto u = value.get<std::uint64_t>();
      if (u > static_cast<std::uint64_t>(hi)) return outOfRange(value, path, lo, hi, false);
      n = static_cast<std::int64_t>(u);
    } else if (value.is_number_integer()) {
      n = value.get<std::int64_t>();
    } else if (value.is_number_float()) {
      // JSON has one number type; 3.0 is accepted as the integer 3.
      const double x = value.get<double>();
      if (!std::isfinite(x) || std::trunc(x) != x) {
        return fail(path, "expected an integer, got " + quoteValue(value));
      }
      constexpr double kTwoTo63 = 9223372036854775808.0;  // first double past int64
      if (x < static_cast<double>(lo) || x >= kTwoTo63 || x > static_cast<double>(hi)) {
        return outOfRange(value, path, lo, hi, x < static_cast<double>(lo));
      }
      n = static_cast<std::int64_t>(x);
    } else {
      return fail(path, std::string("expected an integer, got ") + value.type_name());
    }
    if (n < lo || n > hi) return outOfRange(value, path, lo, hi, n < lo);
    out = n;
    return true;
  }

  bool integer(const Json& value, const std::string& path, std::int64_t lo, std::int64_t hi,
               int& out) {
    std::int64_t n = 0;
    if (!integer(value, path, lo, hi, n)) return false;
    out = static_cast<int>(n);
    return true;
  }

  bool string(const Json& value, const std::string& path, std::string& out) {
    if (!value.is_string()) {
      return fail(path, std::string("expected a string, got ") + value.type_name());
    }
    out = value.get<std::string>();
    return true;
  }

  /// A fixed-size array of finite numbers: [x, y, z] in head space or [u, v] in pixels, each
  /// within the document's limits.
  template <int N>
  bool vector(const Json& value, const std::string& path, Eigen::Matrix<double, N, 1>& out) {
    const char* shape = N == 3 ? "[x, y, z]" : "[u, v]";
    if (!value.is_array() || value.size() != static_cast<std::size_t>(N)) {
      const std::string got = value.is_array()
                                  ? "an array of " + std::to_string(value.size())
                                  : std::string(value.type_name());
      return fail(path, std::string("expected ") + shape + ", got " + got);
    }
    for (int i = 0; i < N; ++i) {
      const auto index = static_cast<std::size_t>(i);
      if (!number(value[index], indexPath(path, index), N == 3 ? kCoordinate : kPixel, out[i])) {
        return false;
      }
    }
    return true;
  }

  /// An array of at least `minCount` fixed-size vectors.
  template <int N>
  bool vectors(const Json& value, const std::string& path, std::size_t minCount,
               std::vector<Eigen::Matrix<double, N, 1>>& out) {
    if (!array(value, path, kMaxPoints, "points")) return false;
    if (value.size() < minCount) {
      return fail(path, "needs at least " + std::to_string(minCount) + " points, got " +
                            std::to_string(value.size()));
    }
    std::vector<Eigen::Matrix<double, N, 1>> result(value.size());
    for (std::size_t i = 0; i < value.size(); ++i) {
      if (!vector<N>(value[i], indexPath(path, i), result[i])) return false;
    }
    out = std::move(result);
    return true;
  }

 private:
  /// `below`: the value is under `lo` (else over `hi`). A bound at the type's limit is not
  /// mentioned unless the value passed it.
  bool outOfRange(const Json& value, const std::string& path, std::int64_t lo, std::int64_t hi,
                  bool below) {
    std::string range;
    if (hi >= std::numeric_limits<int>::max()) {
      range = below ? ">= " + std::to_string(lo) : "<= " + std::to_string(hi);
    } else {
      range = "in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
    }
    return fail(path, "must be " + range + ", got " + quoteValue(value));
  }

  Error error_;
};

const Json* member(const Json& object, std::string_view key) {
  const auto it = object.find(key);
  return it == object.end() ? nullptr : &*it;
}

/// Reads `key` of `object` into `out` when present; absent keys keep their default.
bool optionalNumber(Reader& reader, const Json& object, const std::string& path,
                    std::string_view key, const Bound& bound, double& out) {
  const Json* value = member(object, key);
  return value == nullptr || reader.number(*value, childPath(path, key), bound, out);
}

bool optionalInteger(Reader& reader, const Json& object, const std::string& path,
                     std::string_view key, std::int64_t lo, std::int64_t hi, int& out) {
  const Json* value = member(object, key);
  return value == nullptr || reader.integer(*value, childPath(path, key), lo, hi, out);
}

bool optionalVector3(Reader& reader, const Json& object, const std::string& path,
                     std::string_view key, Eigen::Vector3d& out) {
  const Json* value = member(object, key);
  return value == nullptr || reader.vector<3>(*value, childPath(path, key), out);
}

bool readDeviation(Reader& reader, const Json& value, const std::string& path,
                   std::vector<Eigen::Vector2d>& deviation);

/// The keys of `parameters` inside their object ("cell", "padding").
std::vector<std::string_view> names(std::span<const Parameter* const> parameters) {
  std::vector<std::string_view> out;
  for (const Parameter* p : parameters) out.push_back(p->name());
  return out;
}

/// The document's seed: any integer in [0, 2^64 - 1].
bool readSeed(Reader& reader, const Json& value, const std::string& path, std::uint64_t& seed) {
  std::int64_t signedSeed = 0;
  if (value.is_number_unsigned()) {
    seed = value.get<std::uint64_t>();
    return true;
  }
  if (!reader.integer(value, path, 0, std::numeric_limits<std::int64_t>::max(), signedSeed)) return false;
  seed = static_cast<std::uint64_t>(signedSeed);
  return true;
}

/// Reads `parameter` from `object` (its key is the parameter's name) into `document` when
/// present, checking its type and range; absent keys keep their default.
bool optionalParameter(Reader& reader, const Json& object, const std::string& parent,
                       const Parameter& parameter, HairstyleDocument& document) {
  const Json* value = member(object, parameter.name());
  if (value == nullptr) return true;
  const std::string path = childPath(parent, parameter.name());
  const ParameterValue target = parameterValue(document, parameter);
  switch (parameter.type) {
    case ParameterType::Number: return reader.number(*value, path, parameter.range, *std::get<double*>(target));
    case ParameterType::Integer: {
      // An unbounded end is the int's limit; the message then names only the end passed.
      const Bound& range = parameter.range;
      const auto lo = static_cast<std::int64_t>(std::isinf(range.lo) ? std::numeric_limits<int>::min() : range.lo);
      const auto hi = static_cast<std::int64_t>(std::isinf(range.hi) ? std::numeric_limits<int>::max() : range.hi);
      return reader.integer(*value, path, lo, hi, *std::get<int*>(target));
    }
    case ParameterType::Seed: return readSeed(reader, *value, path, *std::get<std::uint64_t*>(target));
    case ParameterType::Text: return reader.string(*value, path, *std::get<std::string*>(target));
    case ParameterType::Choice: {
      std::string name;
      if (!reader.string(*value, path, name)) return false;
      for (std::size_t i = 0; i < parameter.choices.size(); ++i) {
        if (name != parameter.choices[i]) continue;
        setChoiceIndex(document, parameter, i);
        return true;
      }
      return reader.fail(path, "unknown " + std::string(parameter.name()) + " " + quoteValue(*value) +
                                   " (expected " + rangeText(parameter) + ")");
    }
    case ParameterType::Knots:
      return readDeviation(reader, *value, path, *std::get<std::vector<Eigen::Vector2d>*>(target));
  }
  return true;
}

/// A section of plain parameters (grid, field, growth, wisps): an object of its table's keys.
bool readSection(Reader& reader, const Json& value, const ParameterSection& section,
                 HairstyleDocument& document) {
  const std::string path(section.name);
  const std::vector<std::string_view> keys = names(section.parameters);
  if (!reader.object(value, path, keys)) return false;
  for (const Parameter* parameter : section.parameters) {
    if (!optionalParameter(reader, value, path, *parameter, document)) return false;
  }
  return true;
}

/// The head: its mesh and scale, and the nested scalp {mesh, hairline {...}}.
bool readHead(Reader& reader, const Json& value, HairstyleDocument& document) {
  const std::string path = "head";
  using namespace params;
  const std::array<std::string_view, 3> headKeys{kHeadMesh.name(), kHeadScale.name(), "scalp"};
  if (!reader.object(value, path, headKeys) ||
      !optionalParameter(reader, value, path, kHeadMesh, document) ||
      !optionalParameter(reader, value, path, kHeadScale, document)) {
    return false;
  }
  const Json* scalp = member(value, "scalp");
  if (scalp == nullptr) return true;
  const std::string scalpPath = childPath(path, "scalp");
  const std::array<std::string_view, 2> scalpKeys{kScalpMesh.name(), "hairline"};
  if (!reader.object(*scalp, scalpPath, scalpKeys) ||
      !optionalParameter(reader, *scalp, scalpPath, kScalpMesh, document)) {
    return false;
  }
  const Json* hairline = member(*scalp, "hairline");
  if (hairline == nullptr) return true;
  const std::string rulePath = childPath(scalpPath, "hairline");
  const std::array<const Parameter*, 3> rule{&kCrownDepth, &kForeheadDepth, &kFaceNormalZ};
  if (!reader.object(*hairline, rulePath, names(rule))) return false;
  for (const Parameter* parameter : rule) {
    if (!optionalParameter(reader, *hairline, rulePath, *parameter, document)) return false;
  }
  return true;
}

/// d(s) as knots [[s, d], ...] or as the line {"a": a, "b": b}, d(s) = a s + b.
bool readDeviation(Reader& reader, const Json& value, const std::string& path,
                   std::vector<Eigen::Vector2d>& deviation) {
  if (value.is_object()) {
    // The paper's example d(s) = s + 1 (§3) is the default line.
    double a = 1.0;
    double b = 1.0;
    if (!reader.object(value, path, {"a", "b"}) ||
        !optionalNumber(reader, value, path, "a", kDeviationSlope, a) ||
        !optionalNumber(reader, value, path, "b", kDeviationRange, b)) {
      return false;
    }
    if (!kDeviationRange.contains(a + b)) {
      return reader.fail(path, "d(1) = a + b must be " + kDeviationRange.describe() + ", got " +
                                   numberText(a + b));
    }
    deviation = {{0.0, b}, {1.0, a + b}};
    return true;
  }
  if (!value.is_array()) {
    return reader.fail(path, std::string("expected an array of [s, d] knots or {\"a\", \"b\"}, "
                                         "got ") +
                                 value.type_name());
  }
  if (value.empty()) return reader.fail(path, "needs at least one [s, d] knot");
  if (value.size() > kMaxPoints) {
    return reader.fail(path, "at most " + std::to_string(kMaxPoints) + " knots, got " + std::to_string(value.size()));
  }
  std::vector<Eigen::Vector2d> knots(value.size());
  for (std::size_t i = 0; i < value.size(); ++i) {
    const std::string knotPath = indexPath(path, i);
    const Json& knot = value[i];
    if (!knot.is_array() || knot.size() != 2) {
      const std::string got = knot.is_array() ? "an array of " + std::to_string(knot.size())
                                              : std::string(knot.type_name());
      return reader.fail(knotPath, "expected [s, d], got " + got);
    }
    double s = 0.0;
    double d = 0.0;
    if (!reader.number(knot[0], indexPath(knotPath, 0), kAnyNumber, s) ||
        !reader.number(knot[1], indexPath(knotPath, 1), kAnyNumber, d)) {
      return false;
    }
    if (s < 0.0 || s > 1.0) {
      return reader.fail(knotPath, "s = " + numberText(s) + " is outside [0, 1]");
    }
    if (i > 0 && !(s > knots[i - 1].x())) {
      return reader.fail(knotPath, "s = " + numberText(s) +
                                       " must be greater than the previous knot's s = " +
                                       numberText(knots[i - 1].x()));
    }
    if (!kDeviationRange.contains(d)) {
      return reader.fail(knotPath, "d = " + numberText(d) + " must be " + kDeviationRange.describe());
    }
    knots[i] = {s, d};
  }
  deviation = std::move(knots);
  return true;
}

bool readCamera(Reader& reader, const Json& value, const std::string& path, Camera& camera) {
  if (!reader.object(value, path,
                     {"position", "focal_point", "view_up", "view_angle", "width", "height"}) ||
      !optionalVector3(reader, value, path, "position", camera.position) ||
      !optionalVector3(reader, value, path, "focal_point", camera.focalPoint) ||
      !optionalVector3(reader, value, path, "view_up", camera.viewUp) ||
      !optionalNumber(reader, value, path, "view_angle", kViewAngle, camera.viewAngle) ||
      !optionalInteger(reader, value, path, "width", 1, std::numeric_limits<int>::max(),
                       camera.width) ||
      !optionalInteger(reader, value, path, "height", 1, std::numeric_limits<int>::max(),
                       camera.height)) {
    return false;
  }
  if (camera.position == camera.focalPoint) {
    return reader.fail(path, "position and focal_point coincide");
  }
  if (camera.viewUp.isZero(0.0)) return reader.fail(childPath(path, "view_up"), "is zero");
  return true;
}

bool readStroke(Reader& reader, const Json& value, const std::string& path, std::size_t minPoints,
                Stroke& stroke) {
  if (!reader.object(value, path, {"camera", "points"})) return false;
  const Json* camera = member(value, "camera");
  if (camera != nullptr && !readCamera(reader, *camera, childPath(path, "camera"), stroke.camera)) {
    return false;
  }
  const Json* points = member(value, "points");
  if (points == nullptr) return reader.fail(path, "a stroke needs \"points\"");
  return reader.vectors<2>(*points, childPath(path, "points"), minPoints, stroke.points);
}

/// One of a pair of alternative keys ("points" or "stroke"): exactly one must be present.
bool readPointsOrStroke(Reader& reader, const Json& value, const std::string& path,
                        const char* what, const char* pointsKey, const char* strokeKey,
                        std::size_t minPoints, std::vector<Eigen::Vector3d>& points,
                        std::optional<Stroke>& stroke) {
  const Json* pointsValue = member(value, pointsKey);
  const Json* strokeValue = member(value, strokeKey);
  const std::string pair = std::string("\"") + pointsKey + "\" or \"" + strokeKey + "\"";
  if (pointsValue != nullptr && strokeValue != nullptr) {
    return reader.fail(path, "give " + pair + ", not both");
  }
  if (pointsValue == nullptr && strokeValue == nullptr) {
    return reader.fail(path, std::string(what) + " needs " + pair);
  }
  if (pointsValue != nullptr) {
    return reader.vectors<3>(*pointsValue, childPath(path, pointsKey), minPoints, points);
  }
  Stroke result;
  if (!readStroke(reader, *strokeValue, childPath(path, strokeKey), minPoints, result)) {
    return false;
  }
  stroke = std::move(result);
  return true;
}

bool readCurve(Reader& reader, const Json& value, const std::string& path, HairCurve& curve) {
  if (!reader.object(value, path, {"type", "points", "stroke", "circle", "circle_stroke"})) {
    return false;
  }
  if (const Json* type = member(value, "type")) {
    const std::string typePath = childPath(path, "type");
    std::string name;
    if (!reader.string(*type, typePath, name)) return false;
    if (name == "straight") {
      curve.type = CurveType::Straight;
    } else if (name == "ponytail") {
      curve.type = CurveType::Ponytail;
    } else if (name == "curl") {
      curve.type = CurveType::Curl;
    } else {
      return reader.fail(typePath, "unknown curve type " + quoteValue(*type) +
                                       " (expected straight, ponytail or curl)");
    }
  }
  const std::string what = std::string("a ") + curveTypeName(curve.type) + " curve";
  if (curve.type == CurveType::Ponytail) {
    if (!readPointsOrStroke(reader, value, path, what.c_str(), "circle", "circle_stroke", 3,
                            curve.circle, curve.circleStroke)) {
      return false;
    }
  } else {
    for (const char* key : {"circle", "circle_stroke"}) {
      if (member(value, key) != nullptr) {
        return reader.fail(childPath(path, key), "only a ponytail curve has a circle");
      }
    }
  }
  return readPointsOrStroke(reader, value, path, what.c_str(), "points", "stroke", 2,
                            curve.points, curve.stroke);
}

bool readEdit(Reader& reader, const Json& value, const std::string& path, WispEdit& edit) {
  if (!reader.object(value, path, {"type", "wisps", "roots", "enabled", "stroke", "node", "grab", "translation", "curves"})) {
    return false;
  }
  const Json* type = member(value, "type");
  if (type == nullptr) return reader.fail(path, "an edit needs a \"type\" (cut, curl, drag or regenerate)");
  std::string name;
  if (!reader.string(*type, childPath(path, "type"), name)) return false;
  if (name == "cut") {
    edit.type = EditType::Cut;
  } else if (name == "curl") {
    edit.type = EditType::Curl;
  } else if (name == "drag") {
    edit.type = EditType::Drag;
  } else if (name == "regenerate") {
    edit.type = EditType::Regenerate;
  } else {
    return reader.fail(childPath(path, "type"), "unknown edit type " + quoteValue(*type) +
                                                    " (expected cut, curl, drag or regenerate)");
  }
  const Json* wisps = member(value, "wisps");
  if (wisps == nullptr) return reader.fail(path, "an edit needs \"wisps\", the wisps it applies to");
  if (!reader.array(*wisps, childPath(path, "wisps"), static_cast<std::size_t>(kMaxCount), "wisps")) return false;
  for (std::size_t i = 0; i < wisps->size(); ++i) {
    std::int64_t w = 0;
    if (!reader.integer((*wisps)[i], indexPath(childPath(path, "wisps"), i), 0, 100000, w)) return false;
    edit.wisps.push_back(static_cast<std::int32_t>(w));
  }
  if (const Json* roots = member(value, "roots")) {
    // Where the chosen hair is (issue 9): one scalp root per wisp, in the order of "wisps".
    if (!reader.vectors<3>(*roots, childPath(path, "roots"), 0, edit.roots)) return false;
    if (edit.roots.size() != edit.wisps.size()) {
      return reader.fail(childPath(path, "roots"), "needs one [x, y, z] root per wisp (" + std::to_string(edit.wisps.size()) +
                                                       " wisps, " + std::to_string(edit.roots.size()) + " roots)");
    }
  }
  if (const Json* enabled = member(value, "enabled")) {
    if (!enabled->is_boolean()) return reader.fail(childPath(path, "enabled"), "expected true or false");
    edit.enabled = enabled->get<bool>();
  }
  const bool needsStroke = edit.type == EditType::Cut || edit.type == EditType::Curl;
  const std::string what = std::string("a ") + editTypeName(edit.type) + " edit";
  if (const Json* stroke = member(value, "stroke")) {
    if (!needsStroke) return reader.fail(childPath(path, "stroke"), what + " takes no stroke");
    if (!readStroke(reader, *stroke, childPath(path, "stroke"), 2, edit.stroke)) return false;
  } else if (needsStroke) {
    return reader.fail(path, what + " needs a \"stroke\"");
  }
  if (edit.type == EditType::Drag) {
    const Json* node = member(value, "node");
    const Json* grab = member(value, "grab");
    const Json* translation = member(value, "translation");
    if ((node == nullptr && grab == nullptr) || translation == nullptr) {
      return reader.fail(path, "a drag edit needs \"node\" and \"translation\"");
    }
    if (node != nullptr) {
      std::int64_t k = 0;
      if (!reader.integer(*node, childPath(path, "node"), 0, 100000, k)) return false;
      edit.node = static_cast<std::int32_t>(k);
    }
    if (grab != nullptr && !reader.number(*grab, childPath(path, "grab"), kUnitClosed, edit.grab)) return false;
    if (!reader.vector<3>(*translation, childPath(path, "translation"), edit.translation)) return false;
    if (!(edit.translation.norm() <= kMaxDragLength)) {
      return reader.fail(childPath(path, "translation"),
                         "must be at most " + numberText(kMaxDragLength) + " m long, got " +
                             numberText(edit.translation.norm()) + " m");
    }
  } else if (member(value, "node") != nullptr || member(value, "translation") != nullptr ||
             member(value, "grab") != nullptr) {
    return reader.fail(path, "only a drag edit takes \"node\", \"grab\" and \"translation\"");
  }
  if (const Json* curves = member(value, "curves")) {
    if (edit.type != EditType::Regenerate) return reader.fail(childPath(path, "curves"), what + " takes no curves");
    if (!reader.array(*curves, childPath(path, "curves"), kMaxCurves, "curves")) return false;
    edit.curves.resize(curves->size());
    for (std::size_t i = 0; i < curves->size(); ++i) {
      if (!readCurve(reader, (*curves)[i], indexPath(childPath(path, "curves"), i), edit.curves[i])) return false;
    }
  } else if (edit.type == EditType::Regenerate) {
    return reader.fail(path, "a regenerate edit needs \"curves\", the new straight curves");
  }
  return true;
}

bool readDocumentJson(Reader& reader, const Json& root, HairstyleDocument& document) {
  if (!root.is_object()) {
    return reader.fail("", std::string("expected an object, got ") + root.type_name());
  }
  // The version comes first: a newer document may have keys this version does not know.
  const Json* version = member(root, "hairflow");
  if (version == nullptr) {
    return reader.fail("hairflow", "missing (a HairFlow document starts with \"hairflow\": " +
                                       std::to_string(HairstyleDocument::kVersion) + ")");
  }
  std::int64_t number = 0;
  if (!reader.integer(*version, "hairflow", std::numeric_limits<std::int64_t>::min(),
                      std::numeric_limits<std::int64_t>::max() - 1, number)) {
    return false;
  }
  if (number > HairstyleDocument::kVersion) {
    return reader.fail("hairflow", "document version " + std::to_string(number) +
                                       " is newer than this HairFlow (" +
                                       std::to_string(HairstyleDocument::kVersion) + ")");
  }
  if (number < HairstyleDocument::kVersion) {
    return reader.fail("hairflow", "unsupported document version " + std::to_string(number) +
                                       " (expected " +
                                       std::to_string(HairstyleDocument::kVersion) + ")");
  }
  if (!reader.object(root, "", {"hairflow", "head", "grid", "field", "growth", "wisps", "seed",
                                "curves", "edits"})) {
    return false;
  }
  if (const Json* v = member(root, "head"); v && !readHead(reader, *v, document)) return false;
  for (const ParameterSection& section : kParameterSections) {
    if (section.name == "head") continue;
    if (section.name == params::kSeed.key) {
      if (!optionalParameter(reader, root, "", params::kSeed, document)) return false;
    } else if (const Json* v = member(root, section.name); v && !readSection(reader, *v, section, document)) {
      return false;
    }
  }
  if (const Json* curves = member(root, "curves")) {
    if (!reader.array(*curves, "curves", kMaxCurves, "curves")) return false;
    document.curves.resize(curves->size());
    for (std::size_t i = 0; i < curves->size(); ++i) {
      if (!readCurve(reader, (*curves)[i], indexPath("curves", i), document.curves[i])) {
        return false;
      }
    }
  }
  if (const Json* edits = member(root, "edits")) {
    if (!reader.array(*edits, "edits", kMaxEdits, "edits")) return false;
    document.edits.resize(edits->size());
    for (std::size_t i = 0; i < edits->size(); ++i) {
      if (!readEdit(reader, (*edits)[i], indexPath("edits", i), document.edits[i])) return false;
    }
  }
  return true;
}

// === Writing

Json vectorJson(const Eigen::Vector3d& v) { return Json::array({v.x(), v.y(), v.z()}); }
Json vectorJson(const Eigen::Vector2d& v) { return Json::array({v.x(), v.y()}); }

template <class Vector>
Json vectorsJson(const std::vector<Vector>& points) {
  Json out = Json::array();
  for (const auto& p : points) out.push_back(vectorJson(p));
  return out;
}

Json strokeJson(const Stroke& stroke) {
  Json camera = Json::object();
  camera["position"] = vectorJson(stroke.camera.position);
  camera["focal_point"] = vectorJson(stroke.camera.focalPoint);
  camera["view_up"] = vectorJson(stroke.camera.viewUp);
  camera["view_angle"] = stroke.camera.viewAngle;
  camera["width"] = stroke.camera.width;
  camera["height"] = stroke.camera.height;
  Json out = Json::object();
  out["camera"] = std::move(camera);
  out["points"] = vectorsJson(stroke.points);
  return out;
}

/// A stroke replaces the points it was replayed into, so only the stroke is written.
Json curveJson(const HairCurve& curve) {
  Json out = Json::object();
  out["type"] = curveTypeName(curve.type);
  if (curve.type == CurveType::Ponytail) {
    if (curve.circleStroke) {
      out["circle_stroke"] = strokeJson(*curve.circleStroke);
    } else {
      out["circle"] = vectorsJson(curve.circle);
    }
  }
  if (curve.stroke) {
    out["stroke"] = strokeJson(*curve.stroke);
  } else {
    out["points"] = vectorsJson(curve.points);
  }
  return out;
}

Json documentJson(const HairstyleDocument& document) {
  Json root = Json::object();
  root["hairflow"] = HairstyleDocument::kVersion;

  const HeadSpec& head = document.head;
  Json hairline = Json::object();
  hairline["crown_depth"] = head.scalp.rule.crownDepth;
  hairline["forehead_depth"] = head.scalp.rule.foreheadDepth;
  hairline["face_normal_z"] = head.scalp.rule.faceNormalZ;
  Json scalp = Json::object();
  scalp["mesh"] = head.scalp.mesh;
  scalp["hairline"] = std::move(hairline);
  Json headJson = Json::object();
  headJson["mesh"] = head.mesh;
  headJson["scale"] = head.scale;
  headJson["scalp"] = std::move(scalp);
  root["head"] = std::move(headJson);

  root["grid"] = Json::object();
  root["grid"]["cell"] = document.grid.cell;
  root["grid"]["padding"] = document.grid.padding;

  root["field"] = Json::object();
  root["field"]["sigma"] = document.field.sigma;
  root["field"]["sampling"] =
      document.field.sampling == Sampling::Trilinear ? "trilinear" : "idw";
  root["field"]["tie_offset"] = document.field.tieOffset;
  root["field"]["method"] = std::string(params::kFieldMethod.choices[choiceIndex(document, params::kFieldMethod)]);

  root["growth"] = Json::object();
  root["growth"]["step"] = document.growth.step;
  root["growth"]["stop"] = document.growth.stop;
  root["growth"]["max_nodes"] = document.growth.maxNodes;

  const WispSpec& wisps = document.wisps;
  root["wisps"] = Json::object();
  root["wisps"]["count"] = wisps.count;
  root["wisps"]["strands"] = wisps.strands;
  root["wisps"]["density"] = wisps.density;
  root["wisps"]["length_spread"] = wisps.lengthSpread;
  root["wisps"]["deviation"] = vectorsJson(wisps.deviation);
  root["wisps"]["twist"] = wisps.twist;

  root["seed"] = document.seed;

  Json curves = Json::array();
  for (const HairCurve& curve : document.curves) curves.push_back(curveJson(curve));
  root["curves"] = std::move(curves);

  Json edits = Json::array();
  for (const WispEdit& edit : document.edits) {
    Json e = Json::object();
    e["type"] = editTypeName(edit.type);
    e["wisps"] = edit.wisps;
    if (!edit.roots.empty()) e["roots"] = vectorsJson(edit.roots);
    e["enabled"] = edit.enabled;
    if (edit.type == EditType::Cut || edit.type == EditType::Curl) e["stroke"] = strokeJson(edit.stroke);
    if (edit.type == EditType::Drag) {
      e["node"] = edit.node;
      if (edit.grab >= 0.0) e["grab"] = edit.grab;
      e["translation"] = vectorJson(edit.translation);
    }
    if (edit.type == EditType::Regenerate) {
      Json newCurves = Json::array();
      for (const HairCurve& c : edit.curves) newCurves.push_back(curveJson(c));
      e["curves"] = std::move(newCurves);
    }
    edits.push_back(std::move(e));
  }
  root["edits"] = std::move(edits);
  return root;
}

std::string scalarText(const Json& value) {
  return value.dump(-1, ' ', false, Json::error_handler_t::replace);
}

/// Pretty-prints with a 2-space indent, except that an array of scalars ([x, y, z]) stays on
/// one line, so point lists read one point per line, and each edit is one compact line.
void prettyPrint(const Json& value, int indent, std::string& out, bool compactElements = false) {
  const std::string inner(static_cast<std::size_t>(indent + 2), ' ');
  const std::string outer(static_cast<std::size_t>(indent), ' ');
  if (value.is_object()) {
    if (value.empty()) {
      out += "{}";
      return;
    }
    out += "{\n";
    bool first = true;
    for (const auto& item : value.items()) {
      if (!first) out += ",\n";
      first = false;
      out += inner;
      out += scalarText(Json(item.key()));
      out += ": ";
      prettyPrint(item.value(), indent + 2, out, indent == 0 && item.key() == "edits");
    }
    out += "\n" + outer + "}";
  } else if (value.is_array()) {
    bool scalars = true;
    for (const Json& element : value) scalars = scalars && !element.is_structured();
    if (value.empty()) {
      out += "[]";
    } else if (scalars) {
      out += "[";
      for (std::size_t i = 0; i < value.size(); ++i) {
        if (i > 0) out += ", ";
        out += scalarText(value[i]);
      }
      out += "]";
    } else {
      out += "[\n";
      for (std::size_t i = 0; i < value.size(); ++i) {
        if (i > 0) out += ",\n";
        out += inner;
        if (compactElements) {
          out += scalarText(value[i]);
        } else {
          prettyPrint(value[i], indent + 2, out);
        }
      }
      out += "\n" + outer + "]";
    }
  } else {
    out += scalarText(value);
  }
}

}  // namespace

Expected<HairstyleDocument> parseDocument(const std::string& json) {
  Json root;
  try {
    root = Json::parse(json);
  } catch (const Json::parse_error& e) {
    // what() is "[json.exception.parse_error.101] parse error at line 1, column 2: <reason>".
    std::string what = e.what();
    std::string where;
    const auto at = what.find(" at line ");
    const auto colon = what.find(": ", at == std::string::npos ? 0 : at);
    if (at != std::string::npos && colon != std::string::npos) {
      where = " (" + what.substr(at + 4, colon - at - 4) + ")";
      what = what.substr(colon + 2);
    }
    return makeError(ErrorCode::BadDocument, "document: JSON parse error at byte " +
                                                 std::to_string(e.byte) + ": " + printable(what) + where);
  } catch (const Json::exception& e) {
    // Number overflow ("1e999") is reported as out_of_range, without a byte position.
    std::string what = e.what();
    const auto bracket = what.find("] ");
    if (bracket != std::string::npos) what = what.substr(bracket + 2);
    return makeError(ErrorCode::BadDocument, "document: JSON parse error: " + printable(what));
  }
  Reader reader;
  HairstyleDocument document;
  if (!readDocumentJson(reader, root, document)) return Unexpected{reader.error()};
  // Cross-key rules (such as the total strand budget) live with the document itself.
  if (auto valid = validateDocument(document); !valid) {
    return makeError(ErrorCode::BadDocument, valid.error().message);
  }
  return document;
}

Expected<HairstyleDocument> readDocument(const std::filesystem::path& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    return makeError(ErrorCode::FileNotFound, printable(path) + ": cannot open (is a directory)");
  }
  std::ifstream stream(path, std::ios::binary);
  if (!stream) {
    const std::string reason = std::filesystem::exists(path, ec) ? "permission denied or unreadable"
                                                                  : "no such file";
    return makeError(ErrorCode::FileNotFound, printable(path) + ": cannot open (" + reason + ")");
  }
  std::ostringstream text;
  text << stream.rdbuf();
  if (stream.bad()) return makeError(ErrorCode::FileNotFound, printable(path) + ": read error");
  return parseDocument(text.str());
}

std::string formatDocument(const HairstyleDocument& document) {
  std::string out;
  prettyPrint(documentJson(document), 0, out);
  out += '\n';
  return out;
}

Expected<void> writeDocument(const HairstyleDocument& document,
                             const std::filesystem::path& path) {
  return writeFileAtomically(path, formatDocument(document));
}

}  // namespace hf
