// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <span>
#include <string>
#include <string_view>

#include "hf/geometry/head_model.h"

namespace hf {

// === Ranges

/// \brief The interval a value must lie in: each end closed or open; an infinite end is
/// unbounded.
struct Bound {
  double lo = -std::numeric_limits<double>::infinity();
  bool loOpen = true;
  double hi = std::numeric_limits<double>::infinity();
  bool hiOpen = true;

  /// \brief Whether `x` lies in the interval (never for NaN).
  constexpr bool contains(double x) const noexcept {
    const bool aboveLo = loOpen ? x > lo : x >= lo;
    const bool belowHi = hiOpen ? x < hi : x <= hi;
    return aboveLo && belowHi;
  }
  /// \brief The same interval in other units (`factor` > 0: 1000 for metres shown as mm).
  constexpr Bound scaled(double factor) const noexcept {
    return {lo * factor, loOpen, hi * factor, hiOpen};
  }
  /// \brief The interval as the document reference writes it: "> 0", ">= 1e-05", "(0, 1]",
  /// "[1, 100000]", or "any" when both ends are unbounded.
  std::string text() const;
  /// \brief The interval as error messages say it after "must be ": "> 0", "in (0, 1]".
  std::string describe() const;
};

/// \brief Shortest text that reads back as `value` ("0.5", "180", "1e-05").
std::string numberText(double value);

// === Parameters: each generation parameter of the document, declared once

/// \brief How a parameter is written in the document.
enum class ParameterType {
  Number,    ///< a finite JSON number
  Integer,   ///< a JSON integer (or a number without fraction), within `range`
  Seed,      ///< an integer in [0, 2^64 - 1]
  Text,      ///< a JSON string
  Choice,    ///< one of a few strings (`choices`)
  Knots,     ///< `wisps.deviation`: [s, d] knots, or a line {"a", "b"}; `range` bounds d
};

/// \brief The unit a parameter is stored in (the GUI shows metres as millimetres).
enum class Unit { None, Metres, Degrees };

/// \brief One generation parameter: its key path as docs/document-format.md spells it, type,
/// default, range, unit and a one-line meaning (the GUI's tooltip, the reference's first
/// sentence).
struct Parameter {
  std::string_view key;            ///< "grid.cell"
  ParameterType type = ParameterType::Number;
  double defaultValue = 0.0;       ///< Number, Integer, Seed
  Bound range{};                   ///< Number, Integer; Knots: the range of d
  Unit unit = Unit::None;
  std::string_view meaning;        ///< one line, no final full stop
  std::string_view defaultText{};  ///< Text, Choice: the default string
  std::span<const std::string_view> choices{};  ///< Choice: the allowed strings, in order

  /// \brief The default of an Integer parameter.
  constexpr int defaultInt() const noexcept { return static_cast<int>(defaultValue); }
  /// \brief The last part of the key ("cell" of "grid.cell"), as written inside its object.
  constexpr std::string_view name() const noexcept {
    const auto dot = key.rfind('.');
    return dot == std::string_view::npos ? key : key.substr(dot + 1);
  }
};

/// \brief The document's words for the sampling of equation (2), in `Sampling`'s order.
inline constexpr std::array<std::string_view, 2> kSamplingNames{"idw", "trilinear"};
/// \brief The document's words for how the field is computed, in `FieldMethod`'s order.
inline constexpr std::array<std::string_view, 2> kFieldMethodNames{"propagation", "laplace"};

/// \brief Most wisps, strands per wisp and nodes per strand (`wisps.count`, `wisps.strands`,
/// `growth.max_nodes`), and most entries of an edit's wisp list.
inline constexpr int kMaxCount = 100000;
/// \brief Shortest `growth.step`, metres: below it successive nodes are no longer distinct.
inline constexpr double kMinGrowthStep = 1.0e-5;
/// \brief Largest `field.tie_offset`, metres.
inline constexpr double kMaxTieOffset = 1.0;
/// \brief Largest |`wisps.twist`|, degrees (ten turns).
inline constexpr double kMaxTwistDegrees = 3600.0;
/// \brief Largest d of `wisps.deviation`: members at most this many times their root offset
/// from the master.
inline constexpr double kMaxDeviation = 100.0;
/// \brief The default d(s) of `wisps.deviation` as [s, d] knots: the paper's d(s) = s + 1 (§3).
inline constexpr std::array<std::array<double, 2>, 2> kDefaultDeviation{{{0.0, 1.0}, {1.0, 2.0}}};

namespace params {

inline constexpr double kInf = std::numeric_limits<double>::infinity();
inline constexpr Bound kPositive{0.0, true, kInf, true};
inline constexpr Bound kNonNegative{0.0, false, kInf, true};
inline constexpr Bound kUnitOpenClosed{0.0, true, 1.0, false};
inline constexpr Bound kUnitClosed{0.0, false, 1.0, false};
inline constexpr Bound kCount{1.0, false, static_cast<double>(kMaxCount), false};

// --- head
inline constexpr Parameter kHeadMesh{"head.mesh", ParameterType::Text, 0.0, {}, Unit::None,
                                     "Head mesh file, relative to the document's folder", ""};
inline constexpr Parameter kHeadScale{"head.scale", ParameterType::Number, 1.0, kPositive,
                                      Unit::None, "Multiplies the file's coordinates to give metres"};
inline constexpr Parameter kScalpMesh{"head.scalp.mesh", ParameterType::Text, 0.0, {}, Unit::None,
                                      "A separate scalp mesh file, relative to the document", ""};
inline constexpr Parameter kCrownDepth{
    "head.scalp.hairline.crown_depth", ParameterType::Number, HairlineRule{}.crownDepth, kPositive,
    Unit::Metres, "Hairline rule: faces within this depth below the top of the head are scalp"};
inline constexpr Parameter kForeheadDepth{
    "head.scalp.hairline.forehead_depth", ParameterType::Number, HairlineRule{}.foreheadDepth,
    kNonNegative, Unit::Metres,
    "Hairline rule: forward-facing faces are scalp only within this depth of the top"};
inline constexpr Parameter kFaceNormalZ{
    "head.scalp.hairline.face_normal_z", ParameterType::Number, HairlineRule{}.faceNormalZ, {},
    Unit::None, "Hairline rule: faces whose normal's z (forward) exceeds this are forward-facing"};

// --- grid
inline constexpr Parameter kGridCell{"grid.cell", ParameterType::Number, 0.008, kPositive,
                                     Unit::Metres, "Node spacing of the field grid"};
inline constexpr Parameter kGridPadding{
    "grid.padding", ParameterType::Number, 0.12, kNonNegative, Unit::Metres,
    "Margin added to each side of the box the grid covers"};

// --- field
inline constexpr Parameter kFieldSigma{
    "field.sigma", ParameterType::Number, 0.985, kUnitOpenClosed, Unit::None,
    "σ, the decrease parameter of equation (1): each diffusion layer scales the mean of its "
    "neighbours by σ"};
inline constexpr Parameter kFieldSampling{
    "field.sampling", ParameterType::Choice, 0.0, {}, Unit::None,
    "How v(p) is interpolated between the 8 surrounding nodes (equation 2, or trilinear)", "idw",
    kSamplingNames};
inline constexpr Parameter kFieldMethod{
    "field.method", ParameterType::Choice, 0.0, {}, Unit::None,
    "How the field is computed from the constraints: equation (1)'s propagation, or a "
    "Laplace solve (every free node the mean of its neighbours, Fu et al. 2007)",
    "propagation", kFieldMethodNames};
inline constexpr Parameter kTieOffset{
    "field.tie_offset", ParameterType::Number, 0.03, {0.0, false, kMaxTieOffset, false},
    Unit::Metres, "Height of a ponytail's tie point O above the scalp (§2.1.2)"};

// --- growth
inline constexpr Parameter kGrowthStep{"growth.step", ParameterType::Number, 0.005,
                                       {kMinGrowthStep, false, kInf, true}, Unit::Metres,
                                       "Segment length l of a grown strand"};
inline constexpr Parameter kGrowthStop{"growth.stop", ParameterType::Number, 0.05, kUnitClosed,
                                       Unit::None,
                                       "Growth stops where the field is weaker than this, |v(p)| < s"};
inline constexpr Parameter kMaxNodes{"growth.max_nodes", ParameterType::Integer, 120.0, kCount,
                                     Unit::None, "Most nodes per strand, root included"};

// --- wisps
inline constexpr Parameter kWispCount{
    "wisps.count", ParameterType::Integer, 100.0, kCount, Unit::None,
    "K: the number of scalp regions, each growing one wisp around a master strand"};
inline constexpr Parameter kWispStrands{"wisps.strands", ParameterType::Integer, 100.0, kCount,
                                        Unit::None, "N: the most roots per wisp, master included"};
inline constexpr Parameter kWispDensity{"wisps.density", ParameterType::Number, 1.0,
                                        kUnitOpenClosed, Unit::None, "Fraction of N actually grown"};
inline constexpr Parameter kLengthSpread{
    "wisps.length_spread", ParameterType::Integer, 10.0, {0.0, false, kInf, true}, Unit::None,
    "L: each member strand's node count is drawn uniformly from [n − L, n], n being the master's"};
inline constexpr Parameter kDeviation{
    "wisps.deviation", ParameterType::Knots, 0.0, {0.0, false, kMaxDeviation, false}, Unit::None,
    "d(s), the deviation of member node k from the master's node at s = k/n (equation 3)"};
inline constexpr Parameter kTwist{
    "wisps.twist", ParameterType::Number, 0.0, {-kMaxTwistDegrees, false, kMaxTwistDegrees, false},
    Unit::Degrees, "θ, the rotation of the members about the master, reached at the tip (equation 3)"};

// --- seed
inline constexpr Parameter kSeed{
    "seed", ParameterType::Seed, 1.0, {}, Unit::None,
    "Seed of every random step (root sampling, member lengths)"};

}  // namespace params

/// \brief One section of the document ("grid") and its parameters, in the order the document
/// writes them.
struct ParameterSection {
  std::string_view name;
  std::span<const Parameter* const> parameters;
};

inline constexpr std::array<const Parameter*, 6> kHeadParameters{
    &params::kHeadMesh,   &params::kHeadScale,      &params::kScalpMesh,
    &params::kCrownDepth, &params::kForeheadDepth, &params::kFaceNormalZ};
inline constexpr std::array<const Parameter*, 2> kGridParameters{&params::kGridCell,
                                                                 &params::kGridPadding};
inline constexpr std::array<const Parameter*, 4> kFieldParameters{
    &params::kFieldSigma, &params::kFieldSampling, &params::kTieOffset, &params::kFieldMethod};
inline constexpr std::array<const Parameter*, 3> kGrowthParameters{
    &params::kGrowthStep, &params::kGrowthStop, &params::kMaxNodes};
inline constexpr std::array<const Parameter*, 6> kWispParameters{
    &params::kWispCount,    &params::kWispStrands, &params::kWispDensity,
    &params::kLengthSpread, &params::kDeviation,   &params::kTwist};
inline constexpr std::array<const Parameter*, 1> kSeedParameters{&params::kSeed};

/// \brief Every section, in document order: the table parsing, validation, the GUI, undo's
/// key names and the document reference derive from.
inline constexpr std::array<ParameterSection, 6> kParameterSections{{
    {"head", kHeadParameters},
    {"grid", kGridParameters},
    {"field", kFieldParameters},
    {"growth", kGrowthParameters},
    {"wisps", kWispParameters},
    {"seed", kSeedParameters},
}};

/// \brief The parameter whose key is `key`, or nullptr.
const Parameter* findParameter(std::string_view key);

/// \brief The type as the document reference names it ("number", "integer", "string",
/// "array or object").
std::string_view typeName(ParameterType type);
/// \brief The unit as the document reference writes it ("m", "degrees"; empty for none).
std::string_view unitName(Unit unit);
/// \brief The allowed values as the document reference writes them: the range of a number
/// (Bound::text), "[0, 2^64 − 1]" for the seed, the choices ("idw or trilinear"), the knots'
/// ranges; empty for text.
std::string rangeText(const Parameter& parameter);

}  // namespace hf
