// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <optional>
#include <vector>

#include "hf/constraints/curve_geometry.h"
#include "hf/geometry/head_samples.h"
#include "hf/strands/strand_set.h"

namespace hf {

// === Gathering a tied ponytail (§2.1.2)

/// \brief Radius of the band that a tie holds around a full head of hair (metres); the
/// share-through-the-tie measure counts the strands within it.
inline constexpr double kTieRadius = 0.015;

struct PonytailOptions {
  /// Radius (metres) of the bundle at the tie when every master of the head passes it. A tie
  /// holding a part of the head holds a bundle of the same density: a tie through which a share
  /// s of the masters pass gathers them into a disc of radius fullHeadRadius * sqrt(s) (the
  /// wisps have close to equal scalp areas, so s is also the share of the head's hair).
  double fullHeadRadius = 0.0125;
  /// A master passes the tie when it crosses the tie plane (through O, normal to the tail's
  /// first segment), moving along the tail, within this distance (metres) of O.
  double captureRadius = 0.04;
  /// A master that misses the tie plane but joins the tail within this arc length (metres)
  /// past O (crosses a plane normal to the tail there within captureRadius of it) passes the
  /// tie too: its approach ends at its node nearest O, and it goes from there to the tie.
  double joinLength = 0.08;
  /// Arc length (metres) of a master before its tie crossing over which it is drawn into the
  /// bundle (smoothstep); shorter when the master's root is nearer the tie.
  double fadeIn = 0.04;
  /// Nodes moved inside the head are pushed out to this clearance (metres).
  double clearance = 0.0005;
};

/// \brief Where a strand crosses a plane: `index` is the fractional node index (the crossing
/// lies between nodes floor(index) and floor(index) + 1), `point` the crossing point.
struct PlaneCrossing {
  double index = 0.0;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
};

/// \brief The first crossing of `strand` (points root first) through the plane through
/// `centre` with unit normal `normal`, in the normal's direction (from the side behind the
/// plane to the side in front of it), within `radius` of `centre`; nullopt when there is none.
std::optional<PlaneCrossing> crossPlane(const Eigen::Vector3d* strand, std::size_t size,
                                        const Eigen::Vector3d& centre, const Eigen::Vector3d& normal,
                                        double radius);

/// \brief Gathers the masters that pass each ponytail's tie into a round bundle (§2.1.2).
///
/// The paper's scalp constraints point every scalp-adjacent node at the tie point O and the tail
/// constrains a single line, so the field carries the masters onto that line, where they keep
/// their positions across it: they hang as a flat ribbon as wide as the head's spread of roots
/// and a few millimetres deep. The paper says nothing of the tie's width; a tied ponytail is a
/// round bundle. This post-growth step takes the masters that pass the tie (see
/// PonytailOptions::captureRadius and joinLength) and lays the ends of their approaches (the tie
/// plane crossing, or for a master that joins the tail below the tie its node nearest O) out
/// over a disc of radius fullHeadRadius * sqrt(share) around O, in order: in columns left to
/// right along the ribbon's width, and in each column along its depth (equal counts per column
/// and row), mapped from the square onto the disc by Shirley and Chiu's concentric map (equal
/// area). Each approach is drawn into its place with a smoothstep over `fadeIn` of arc length
/// before it (the root never moves); from there the master follows the tail curve at its place
/// in the disc, carried along the curve by the rotation from each tail segment to the next, so
/// the tail hangs as a round bundle along the sketched curve. The new path is resampled at the
/// master's own step with its own node count (its length is kept) and nodes inside the head are
/// pushed out. Masters that do not pass a tie are unchanged; with no ponytail the set is
/// returned as is. Each master goes to the first tie it passes, in curve order.
/// \param masters one master per wisp, in wisp order.
/// \see Wang 2009, Sketch-Based Interactive Hairstyling, §2.1.2.
StrandSet gatherPonytailMasters(const StrandSet& masters, const std::vector<CurveGeometry>& curves,
                                const HeadSamples& samples, const PonytailOptions& options = {});

/// \brief Narrows the member strands of every wisp whose master passes a tie (§1.3 members
/// around a §2.1.2 tied master): a member node's offset from its master's nearest point is
/// scaled, along the same fade as gatherPonytailMasters, down to the size of the master's share
/// of the bundle (an RMS offset of the bundle radius / sqrt(masters through the tie) at the
/// tie), and held so along the tail. A member node's master point is its node index plus the
/// shift along the master measured where the narrowing starts, and the narrowing also grows in
/// over `fadeIn` from the member's own root. Where buildMembers swung a member round the turn at
/// the tie, no segment of a narrowed member is left longer than 1.5 of its master's steps.
/// Roots never move; nodes moved inside the head are pushed out. Call it with the gathered
/// masters the members were built from.
/// \param members members in wisp order (as buildMembers returns them), any subset of wisps.
/// \param masters one master per wisp, in wisp order.
/// \see Wang 2009, Sketch-Based Interactive Hairstyling, §1.3 and §2.1.2.
StrandSet gatherPonytailMembers(const StrandSet& members, const StrandSet& masters,
                                const std::vector<CurveGeometry>& curves, const HeadSamples& samples,
                                const PonytailOptions& options = {});

// === Measuring a ponytail

/// \brief Whether the polyline `p` of `n` points passes through a tie at `tie`: comes within
/// `radius` of it. This counts a strand from below the tie that turns into the tail there as well
/// as one that crosses the tie plane. The one definition of "through the tie": shareThroughTie
/// and the report's curve fidelity (`curveFidelityOf`, over the masters this tie pulls) use it.
bool passesThroughTie(const Eigen::Vector3d* p, std::size_t n, const Eigen::Vector3d& tie, double radius = kTieRadius);

/// \brief Share (0 to 1) of the strands of `masters` that pass through the tie of `ponytail`
/// (passesThroughTie at its tie point O, the tail's first point). 0 for an empty set, or when
/// `ponytail` is not a ponytail.
double shareThroughTie(const StrandSet& masters, const CurveGeometry& ponytail,
                       double radius = kTieRadius);

/// \brief The spread of the strands across a tail at one distance along it.
struct TailSection {
  double distance = 0.0;  ///< arc length along the tail from its first point (O), metres
  std::size_t crossings = 0;  ///< strands that cross the section's plane within its radius
  /// Offset (metres) of the crossings' mean from the tail's point.
  double centreOffset = 0.0;
  /// 2 standard deviations of the crossings along the first (widest) and second principal
  /// axis of the plane, metres.
  double width = 0.0;
  double depth = 0.0;
  /// The 5 %-95 % extents of the crossings along the same two axes, metres.
  double width90 = 0.0;
  double depth90 = 0.0;
};

/// \brief Cross-section of `strands` by the plane normal to `tail` (root first, e.g. a
/// ponytail's CurveGeometry::points) at arc length `distance` along it: every strand's first
/// crossing of that plane in the tail's direction within `radius` of the tail's point.
/// A distance past the tail's end measures at its end.
TailSection measureTailSection(const StrandSet& strands, const std::vector<Eigen::Vector3d>& tail,
                               double distance, double radius = 0.08);

}  // namespace hf
