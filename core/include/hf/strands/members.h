// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "hf/document/hairstyle_document.h"  // the document defaults
#include "hf/geometry/head_samples.h"
#include "hf/progress.h"
#include "hf/strands/strand_set.h"
#include "hf/strands/wisp_regions.h"

namespace hf {

struct MemberOptions {
  int lengthSpread = params::kLengthSpread.defaultInt();  ///< L
  std::vector<Eigen::Vector2d> deviation = defaultDeviation();  ///< d(s) knots
  double twistDegrees = params::kTwist.defaultValue;  ///< θ at the tip
  std::uint64_t seed = static_cast<std::uint64_t>(params::kSeed.defaultValue);
  double clearance = 0.0005;  ///< metres
  /// Deepest (metres) a member node may lie inside the head and still be pushed out to its
  /// nearest surface point; deeper nodes are first pulled toward their master node.
  double pushDepth = 0.0025;
  /// Largest change (metres) of that pull from one node of a member to the next (> 0).
  double pullRate = 0.0025;
};

/// \brief Evaluates the piecewise-linear d(s) through `knots` (clamped at the ends).
double evaluateDeviation(const std::vector<Eigen::Vector2d>& knots, double s);

/// \brief Builds the member strands of every wisp from its master (§1.3, equation (3)).
///
/// Our reading of equation (3), for member node k of a master P_0..P_n (n segments):
/// - **Frame.** A rotation-minimising frame (double reflection, Wang et al. 2008) is carried
///   along the master. Its tangent at P_k is the mean direction of the master segments on either
///   side (the paper's plane R takes one), so a sharp bend turns the offsets over four nodes.
/// - **Root offset.** The member's root offset r = root - P_0 is split in two:
///   - the part along the scalp in the master's first direction (its first segment projected
///     onto the tangent plane) becomes a *shift* along the master's path, in segments: node k is
///     offset from the path's point at fractional index k + shift. The shift grows in over its
///     own length in segments while that part of r fades out, so the member joins the master's
///     path without a jump at its root. Where that would make a step longer than 1.75 mean
///     segments, the shift grows in over more nodes (at most four times as many), and meanwhile
///     the frames are blended between nodes, fading to the nearest node's as it ends;
///   - the rest of r, written in the frame at P_0, is equation (3)'s offset: carried along the
///     frame, scaled by d(s) with s = k / n, and turned about the tangent by θ s. (The part along
///     the master is not carried rigidly: it would swing out of every bend.)
/// - **Length.** The node count is drawn uniformly from [n_nodes - L, n_nodes] (at least 1). A
///   member that would run past the master's tip has its indices compressed to end there, so no
///   member outgrows its master.
/// - **Head.** The root stays exactly on the scalp. Nodes inside the head are pushed out to the
///   nearest surface point by the precomputed samples; a node deeper than `pushDepth` is first
///   pulled toward its master node until the path to it is no deeper, the pull changing by at
///   most `pullRate` per node, so members go round a thin feature (the nose) on their master's
///   side instead of jumping across it.
///
/// Deterministic per seed: each wisp draws from its own std::mt19937_64 seeded by (seed, wisp),
/// so results do not depend on thread scheduling.
/// \see Wang 2009, Sketch-Based Interactive Hairstyling, §1.3 (equation (3)).
/// \param masters one master strand per wisp, in wisp order (strand w is wisp w).
/// \param onlyWisps when given, members are built for the wisps marked true only (in wisp
///   order); a wisp's members do not depend on the others, so they equal a full build's.
/// \param frameGuides when given, strand w (if it has at least as many nodes as master w) is
///   master w's path before curling: the frames and the step along the scalp come from it,
///   the positions from the master. The offsets then keep their direction round each curl, so
///   every member is curled as its master is (§2.1.3 curls the strands of a wisp) instead of
///   swinging round it with the helix's frames.
/// \pre one master per wisp region, L >= 0 (validateDocument checks wisps.length_spread),
///   `pushDepth` >= 0 and `pullRate` > 0 (HF_ASSERT).
/// \throws hf::Cancelled when `progress` was cancelled.
StrandSet buildMembers(const StrandSet& masters, const WispRegions& regions,
                       const HeadSamples& samples, const MemberOptions& options,
                       ProgressSink* progress = nullptr, const std::vector<bool>* onlyWisps = nullptr,
                       const StrandSet* frameGuides = nullptr);

/// \brief `base` (members of every wisp, in wisp order) with the members of the wisps marked in
/// `replaced` taken from `rebuilt` (members of those wisps only, in wisp order).
StrandSet spliceMembers(const StrandSet& base, const StrandSet& rebuilt, const std::vector<bool>& replaced,
                        std::size_t wispCount);

}  // namespace hf
