// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <Eigen/Core>
#include <vector>

#include "hf/document/hairstyle_document.h"
#include "hf/expected.h"
#include "hf/geometry/head_model.h"

namespace hf {

// === Options

struct CurveOptions {
  double spacing = 0.004;    ///< resampling step along the curve, metres
  int smoothingPasses = 2;   ///< light Laplacian passes after resampling (end points kept)
  /// Shortest curve accepted, metres, measured in head space before resampling (the pipeline
  /// passes `grid.cell`: a shorter curve sets a node or two of the field and restyles a region
  /// it was never drawn over). 0 accepts any length.
  double minLength = 0.0;
  /// Curve points (all but the root; a stroke's samples where §2.1.1's plane puts them) inside
  /// the head, or nearer it than this, are lifted this far off it, a stroke's onto the surface
  /// the user drew over (see liftOffHead; the pipeline passes half a grid cell). 0 keeps them.
  double headClearance = 0.0;
};

// === Results

/// \brief Curl parameters of equation (4) fitted to a curl stroke (§2.1.3).
struct CurlFit {
  double amplitude = 0.0;  ///< A, metres: mean distance of the wave's peaks from the centre curve
  double frequency = 0.0;  ///< P, 1/metre: crossings of the centre curve are 1/(2P) apart
  std::vector<Eigen::Vector3d> inflexions;  ///< where the stroke crosses its centre curve
};

/// \brief A hairstyle curve in head space, ready to make constraints.
struct CurveGeometry {
  CurveType type = CurveType::Straight;
  /// Resampled, smoothed polyline, root first. For a curl curve: its centre curve.
  std::vector<Eigen::Vector3d> points;
  /// For a curl curve, the wavy curve itself (resampled); empty otherwise.
  std::vector<Eigen::Vector3d> wavy;
  CurlFit curl;                            ///< curl curves only
  std::vector<Eigen::Vector3d> circle;     ///< ponytail only: circle points on the scalp
  Eigen::Vector3d tiePoint = Eigen::Vector3d::Zero();  ///< ponytail only: O
};

// === Functions

/// \brief Unprojects a stroke as §2.1.1 says: the eye ray through the first sample hits the
/// scalp at p; every other sample is placed on the plane through p facing the camera.
/// \returns an error (ErrorCode::BadStroke) naming the failure when the first ray misses the
///   scalp, or fewer than two samples are given.
/// \see Wang 2009, Sketch-Based Interactive Hairstyling, §2.1.1.
Expected<std::vector<Eigen::Vector3d>> unprojectStroke(const Stroke& stroke, const HeadModel& head);

/// \brief `points` with every point but the root that lies inside the head, or nearer it than
/// `clearance`, moved to `clearance` off the head. With `stroke` (`points` being
/// unprojectStroke's, one per sample), a point inside goes to the surface its pixel's ray meets
/// first, the surface the user saw and drew over, then out along the normal there; every other
/// point goes out along the normal of its nearest head point. The paper is silent here: its plane
/// through the root cuts the head when a front-view stroke starts at the crown (and a curve given
/// by points may dip into it), and hair, which stays outside, could not follow the part inside.
/// Non-finite points are left for the caller to refuse. Returns `points` unchanged when
/// `clearance` is not positive.
/// \see Wang 2009, Sketch-Based Interactive Hairstyling, §2.1.1.
std::vector<Eigen::Vector3d> liftOffHead(std::vector<Eigen::Vector3d> points, const HeadModel& head, double clearance,
                                         const Stroke* stroke = nullptr);

/// \brief Unprojects every sample of a stroke onto the plane facing the camera through
/// `depthPoint` (for edit strokes, which need not start on the scalp).
std::vector<Eigen::Vector3d> unprojectAtDepth(const Stroke& stroke, const Eigen::Vector3d& depthPoint);

/// \brief Projects every sample of a circle stroke onto the scalp along its eye ray (§2.1.2).
/// Samples whose rays miss the scalp are dropped.
/// \returns an error when fewer than three samples hit the scalp.
/// \see Wang 2009, Sketch-Based Interactive Hairstyling, §2.1.2.
Expected<std::vector<Eigen::Vector3d>> projectStrokeOnScalp(const Stroke& stroke,
                                                            const HeadModel& head);

/// \brief The eye ray through pixel (u, v) of `camera` (v downward from the top-left corner),
/// matching VTK's perspective camera with a vertical view angle. Returns {origin, unit dir}.
std::pair<Eigen::Vector3d, Eigen::Vector3d> pixelRay(const Camera& camera, const Eigen::Vector2d& px);

/// \brief The pixel where `camera` sees `p` (the inverse of `pixelRay`).
Eigen::Vector2d projectToPixel(const Camera& camera, const Eigen::Vector3d& p);

/// \brief Most samples a resampled curve may have: longer curves are refused (checkCurveLength).
constexpr std::size_t kMaxCurveSamples = 100000;

/// \brief An error ("is 1e+07 m long; resampled every 0.004 m a curve may be at most 400 m")
/// when resampling `points` at `spacing` would take more than kMaxCurveSamples samples.
Expected<void> checkCurveLength(const std::vector<Eigen::Vector3d>& points, double spacing);

/// \brief Even arc-length resampling at `spacing` (the last point kept), then `passes` of
/// Laplacian smoothing with fixed ends. At most kMaxCurveSamples segments: a longer curve is
/// resampled more coarsely (callers refuse it first with checkCurveLength).
std::vector<Eigen::Vector3d> resampleCurve(const std::vector<Eigen::Vector3d>& points,
                                           double spacing, int passes);

/// \brief Distance from `p` to the polyline `line` (to its point when it has one; 0 when empty).
double distanceToPolyline(const Eigen::Vector3d& p, const std::vector<Eigen::Vector3d>& line);

/// \brief Finds a wavy curve's inflexions and centre curve and fits A and P (§2.1.3).
/// The centre curve starts at the first point and runs through the inflexions themselves
/// (the zero crossings of the signed curvature); when the stroke runs on more than a quarter of
/// `spacing` past the last inflexion, it ends at the stroke's end projected onto the axis of the
/// last half-wave (from the second-to-last inflexion to the last), otherwise at the last
/// inflexion.
/// \returns an error when fewer than two inflexions are found.
/// \see Wang 2009, Sketch-Based Interactive Hairstyling, §2.1.3 (Fig. 5(b)).
Expected<CurveGeometry> fitCurl(const std::vector<Eigen::Vector3d>& wavy, double spacing);

/// \brief Checks a finished sketch stroke of a straight or curl curve, or a ponytail's tail,
/// before it becomes a curve: it runs at least kMinStrokePixels, its first eye ray meets the
/// scalp, and its unprojected curve is at least one grid cell (`grid.cell`) long.
/// \returns ErrorCode::BadStroke with one line naming the stroke and the reason
///   ("straight stroke: 3 px long, draw at least 8 px").
/// \see Wang 2009, Sketch-Based Interactive Hairstyling, §2.1.1 (a stroke starts on the scalp).
Expected<void> checkStroke(const Stroke& stroke, CurveType type, const HeadModel& head,
                           const GridSpec& grid);

/// \brief Checks a finished ponytail circle stroke on the scalp: it runs at least
/// kMinStrokePixels and at least half of its samples (and at least three) see the scalp first
/// (not the face, not past the head), so the circle is where it was drawn.
/// \returns ErrorCode::BadStroke naming the circle ("ponytail circle: only 0 of 25 samples are
///   on the scalp (25 on the face, 0 miss the head); draw the circle on the scalp").
Expected<void> checkCircleStroke(const Stroke& circle, const HeadModel& head);

/// Whole cells a curve grows the field grid's box by at a time (see fieldGridBox).
inline constexpr int kGridGrowthCells = 4;

/// \brief The box the field grid covers (before grid.padding): the scalp's box, grown to hold
/// every point (a curl's wavy curve too, a ponytail's circle and tie) of every curve that starts
/// within the scalp's box plus `padding` (a curve starting farther off cannot carry hair from
/// the scalp, and is left to "sets no constraint"). Each side moves out in whole steps of
/// kGridGrowthCells x `cell`, so a curve edited a little keeps the grid (and its head samples);
/// a document whose curves lie within the scalp's box keeps that box.
Box3 fieldGridBox(const Box3& scalp, const std::vector<CurveGeometry>& curves, double cell, double padding);

/// \brief Of the curves that fieldGridBox covers, the one (its index) that reaches farthest out
/// of `scalp`, how far, and the direction in words ("below", "above", "in front of", "behind",
/// "beside"); curve -1 when none reaches out.
struct CurveReach {
  std::int64_t curve = -1;
  double distance = 0.0;
  const char* direction = "beside";
};
CurveReach farthestCurveReach(const Box3& scalp, const std::vector<CurveGeometry>& curves, double padding);

/// \brief Turns a document curve into head-space geometry (strokes replayed through the head).
/// `index` is used in error messages ("curves[2]: ..."). A circle stroke must pass
/// checkCircleStroke; a curve shorter than `options.minLength` is refused.
/// \returns BadStroke / BadDocument errors naming the curve.
/// \see Wang 2009, Sketch-Based Interactive Hairstyling, §2.1 (the three hairstyle curves).
Expected<CurveGeometry> buildCurveGeometry(const HairCurve& curve, std::size_t index,
                                           const HeadModel& head, const FieldSpec& field,
                                           const CurveOptions& options = {});

}  // namespace hf
