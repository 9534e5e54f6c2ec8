// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "hf/document/parameters.h"
#include "hf/expected.h"
#include "hf/geometry/head_model.h"

namespace hf {

// === The hairstyle document: user intent only, never derived data

/// \brief A pinhole camera as VTK describes it, with the viewport size in pixels.
struct Camera {
  Eigen::Vector3d position{0.0, 0.2, 1.0};
  Eigen::Vector3d focalPoint{0.0, 0.2, 0.0};
  Eigen::Vector3d viewUp{0.0, 1.0, 0.0};
  double viewAngle = 30.0;  ///< vertical field of view, degrees
  int width = 800;          ///< pixels
  int height = 600;         ///< pixels
  bool operator==(const Camera&) const = default;
};

/// \brief A 2D stroke as drawn: pixels from the top-left corner, v downward, and its camera.
struct Stroke {
  Camera camera;
  std::vector<Eigen::Vector2d> points;
  bool operator==(const Stroke&) const = default;
};

/// \brief The three hairstyle curves of §2.1.
enum class CurveType { Straight, Ponytail, Curl };

/// \brief One hairstyle curve: either 3D points in head space or a stroke to replay.
///
/// For a ponytail, `circle`/`circleStroke` is the circle drawn on the scalp and
/// `points`/`stroke` is its tail (a straight curve).
struct HairCurve {
  CurveType type = CurveType::Straight;
  std::vector<Eigen::Vector3d> points;        ///< head space, root first
  std::optional<Stroke> stroke;               ///< replaces `points` when set
  std::vector<Eigen::Vector3d> circle;        ///< ponytail only
  std::optional<Stroke> circleStroke;         ///< ponytail only, replaces `circle` when set
  bool operator==(const HairCurve&) const = default;
};

/// \brief The wisp edits of §2.2, replayed in order after growth.
enum class EditType { Cut, Curl, Drag, Regenerate };

/// \brief One entry of the document's edit list: an operation on the master strands of the
/// wisps it names (their members are rebuilt from the edited masters).
struct WispEdit {
  EditType type = EditType::Cut;
  std::vector<std::int32_t> wisps;  ///< the selected wisps (scalp region indices)
  /// Where the chosen hair is: the scalp root of each wisp of `wisps` (same order) when the edit
  /// was made, head space. When set, replay re-resolves the edit to the current wisp whose region
  /// holds each root, so it keeps its hair when the regions change (another `wisps.count`);
  /// empty (documents before issue 9): `wisps` alone.
  std::vector<Eigen::Vector3d> roots;
  bool enabled = true;              ///< disabled edits are kept but not applied
  /// Cut (§2.2.1): the roughly straight cutting stroke; curl (§2.2.2): the wavy stroke.
  Stroke stroke;
  /// Drag (§2.2.3): index of the grabbed node on the grabbed master; without `grab` (documents
  /// before issue 9), the grabbed node of every master.
  std::int32_t node = 0;
  /// Drag: where every master is grabbed, as a fraction of its length in nodes: node
  /// round(grab * n) of a master whose last node is n, so masters of any length bend alike.
  /// Negative: not set (use `node`).
  double grab = -1.0;
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();  ///< drag: v = p' - p, metres
  std::vector<HairCurve> curves;  ///< regenerate (§2.2.4): the new straight curves
  bool operator==(const WispEdit&) const = default;
};

/// \brief Text name of an edit type as the document spells it ("cut", "curl", ...).
const char* editTypeName(EditType type);

/// \brief How a scalp is chosen when the mesh has no `scalp` group.
struct ScalpSpec {
  std::string mesh;  ///< separate scalp mesh file, relative to the document; empty: none
  HairlineRule rule;
  bool operator==(const ScalpSpec& o) const {
    return mesh == o.mesh && rule.crownDepth == o.rule.crownDepth &&
           rule.foreheadDepth == o.rule.foreheadDepth && rule.faceNormalZ == o.rule.faceNormalZ;
  }
};

struct HeadSpec {
  std::string mesh;    ///< path relative to the document; empty: the built-in mannequin head
  double scale = params::kHeadScale.defaultValue;  ///< multiplies the file's coordinates to give metres
  ScalpSpec scalp;
  bool operator==(const HeadSpec&) const = default;
};

struct GridSpec {
  double cell = params::kGridCell.defaultValue;        ///< node spacing, metres
  double padding = params::kGridPadding.defaultValue;  ///< added to each side of the scalp's bounding box, metres
  bool operator==(const GridSpec&) const = default;
};

enum class Sampling { InverseDistance, Trilinear };
/// \brief How the field is computed (`field.method`): equation (1), or the harmonic field of
/// the same constraints (hf/field/laplace_field.h).
enum class FieldMethod { Propagation, Laplace };

struct FieldSpec {
  double sigma = params::kFieldSigma.defaultValue;  ///< decrease parameter of equation (1)
  Sampling sampling = Sampling::InverseDistance;  ///< equation (2), or trilinear
  double tieOffset = params::kTieOffset.defaultValue;  ///< ponytail tie point O above the scalp, metres
  FieldMethod method = FieldMethod::Propagation;  ///< equation (1), or a Laplace solve
  bool operator==(const FieldSpec&) const = default;
};

struct GrowthSpec {
  double step = params::kGrowthStep.defaultValue;  ///< segment length l, metres
  double stop = params::kGrowthStop.defaultValue;   ///< growth stops where |v(p)| < s
  int maxNodes = params::kMaxNodes.defaultInt();    ///< most nodes per strand, root included
  bool operator==(const GrowthSpec&) const = default;
};

/// \brief The default d(s) knots of `wisps.deviation` (kDefaultDeviation).
inline std::vector<Eigen::Vector2d> defaultDeviation() {
  std::vector<Eigen::Vector2d> knots;
  for (const auto& [s, d] : kDefaultDeviation) knots.emplace_back(s, d);
  return knots;
}

struct WispSpec {
  int count = params::kWispCount.defaultInt();        ///< K, scalp regions and wisps
  int strands = params::kWispStrands.defaultInt();    ///< N, most roots per wisp (master included)
  double density = params::kWispDensity.defaultValue;  ///< fraction of N actually grown, (0, 1]
  int lengthSpread = params::kLengthSpread.defaultInt();  ///< L: member node counts are uniform in [n - L, n]
  /// d(s): piecewise-linear deviation, (s, d) knots with s ascending in [0, 1].
  std::vector<Eigen::Vector2d> deviation = defaultDeviation();
  double twist = params::kTwist.defaultValue;  ///< θ, degrees of rotation about the master at the tip
  bool operator==(const WispSpec&) const = default;
};

/// \brief Everything needed to reproduce a hairstyle; serialised by `hf/io/document_io.h`.
struct HairstyleDocument {
  static constexpr int kVersion = 1;

  HeadSpec head;
  GridSpec grid;
  FieldSpec field;
  GrowthSpec growth;
  WispSpec wisps;
  std::uint64_t seed = static_cast<std::uint64_t>(params::kSeed.defaultValue);
  std::vector<HairCurve> curves;
  /// Wisp edits (§2.2), replayed in order after growth.
  std::vector<WispEdit> edits;
  bool operator==(const HairstyleDocument&) const = default;
};

/// \brief Text name of a curve type as the document spells it.
const char* curveTypeName(CurveType type);

}  // namespace hf

namespace hf {

// === Limits: beyond them a value is refused, not clamped (issue 8, section 6)

/// \brief Largest |coordinate| of a head-space point a document may hold (curve points,
/// cameras), metres: far beyond any head, well inside single precision.
constexpr double kMaxCoordinate = 1000.0;
/// \brief Largest |u| or |v| of a stroke sample, pixels.
constexpr double kMaxStrokePixel = 1.0e7;
/// \brief Shortest path a sketched stroke may run, pixels: a shorter one is a click or a slip,
/// not a curve (a 4-pixel drag unprojects to a 2 mm curve that restyles a whole region).
constexpr double kMinStrokePixels = 8.0;
/// \brief A stroke's path length in pixels (the sum of its segments).
double strokePixelLength(const Stroke& stroke);
/// \brief Length of a polyline, in its units.
double polylineLength(const std::vector<Eigen::Vector3d>& points);
/// \brief Largest |translation| of a drag edit, metres.
constexpr double kMaxDragLength = 10.0;

/// \brief Most curves in a document, or in one regenerate edit.
constexpr std::size_t kMaxCurves = 1000;
/// \brief Most edits in a document.
constexpr std::size_t kMaxEdits = 1000;
/// \brief Most points in one point list or stroke, and most knots of `wisps.deviation`.
constexpr std::size_t kMaxPoints = 100000;

/// \brief Checks every parameter's range (the table of hf/document/parameters.h); the error
/// names the key path at fault ("grid.cell: must be > 0, got -1"). Curve strokes shorter than kMinStrokePixels and
/// curves given as points shorter than `grid.cell` are refused ("curves[2].stroke: 3 px long,
/// draw at least 8 px"); curves given as strokes are measured in head space when they run
/// (buildCurveGeometry).
Expected<void> validateDocument(const HairstyleDocument& document);

// === Parameter values: the one place each parameter key is bound to its member

/// \brief The member of a document that holds one parameter of the table.
using ParameterValue = std::variant<double*, int*, std::uint64_t*, std::string*, Sampling*,
                                    FieldMethod*, std::vector<Eigen::Vector2d>*>;
/// \brief Where `document` holds `parameter`.
ParameterValue parameterValue(HairstyleDocument& document, const Parameter& parameter);
/// \brief Whether `a` and `b` hold the same value of `parameter`.
bool sameParameter(const HairstyleDocument& a, const HairstyleDocument& b,
                   const Parameter& parameter);
/// \brief The value of a Number or Integer parameter.
/// \pre `parameter.type` is Number or Integer.
double parameterNumber(const HairstyleDocument& document, const Parameter& parameter);
/// \brief Sets a Number or Integer parameter (an Integer's value is rounded).
/// \pre `parameter.type` is Number or Integer.
void setParameterNumber(HairstyleDocument& document, const Parameter& parameter, double value);
/// \brief The index in `parameter.choices` of a Choice parameter's value.
/// \pre `parameter.type` is Choice.
std::size_t choiceIndex(const HairstyleDocument& document, const Parameter& parameter);
/// \brief Sets a Choice parameter to its `index`-th choice.
/// \pre `parameter.type` is Choice and `index` < `parameter.choices.size()`.
void setChoiceIndex(HairstyleDocument& document, const Parameter& parameter, std::size_t index);

}  // namespace hf
