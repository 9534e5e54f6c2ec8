// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "hf/document/parameters.h"  // the document defaults
#include "hf/geometry/head_model.h"

namespace hf {

/// \brief The scalp divided into K regions of roughly equal area, one wisp each (§1.3).
struct WispRegions {
  std::vector<Eigen::Vector3d> centres;      ///< master roots, on the scalp
  std::vector<Eigen::Vector3d> centreNormals;  ///< scalp normals at the master roots
  /// Member roots, uniform over each region: roots of wisp w are
  /// memberRoots[memberOffsets[w] .. memberOffsets[w+1]).
  std::vector<Eigen::Vector3d> memberRoots;
  std::vector<std::uint32_t> memberOffsets{0};
  /// Scalp samples used to shape the regions, with the region of each (for display).
  std::vector<Eigen::Vector3d> samples;
  std::vector<std::int32_t> sampleRegion;
  /// Per entry of RegionOptions::curveRoots (the document's curves, in order): the wisp whose
  /// centre is that curve's root, or -1 when it seeded none.
  std::vector<std::int32_t> curveWisp;
};

struct RegionOptions {
  int count = params::kWispCount.defaultInt();  ///< K
  int membersPerWisp = params::kWispStrands.defaultInt() - 1;  ///< member roots per region (density * N - 1)
  std::uint64_t seed = static_cast<std::uint64_t>(params::kSeed.defaultValue);
  int lloydIterations = 6;
  int samplesPerRegion = 24;   ///< area-uniform scalp samples per region for the partition
  /// The curves' roots, one per document curve (for a ponytail, its circle's centre): each,
  /// projected on the scalp, is a fixed region centre that the Lloyd iterations do not move, so
  /// a master starts exactly there. A root nearer than kSharedSeedRadius region diameters to an
  /// earlier curve's seed shares that seed (both curves then map to the one wisp). With more
  /// seeds than count (a quick preview with few wisps), the first count seed a wisp each, in
  /// document order, and the later curves have none (curveWisp -1).
  std::vector<Eigen::Vector3d> curveRoots;
};

/// Two curve roots nearer than this many region diameters (sqrt(scalp area / K), 3 cm at the
/// built-in head's K = 100) share one seed: two centres that close would leave both regions a
/// small fraction of the others' area. Roots farther apart (a parting's two sides, Fig. 10's
/// two crown curves 8 mm apart) seed a wisp each.
inline constexpr double kSharedSeedRadius = 0.2;

/// \brief Partitions the scalp by Lloyd's algorithm on area-uniform samples (a centroidal
/// Voronoi tessellation, so regions have roughly equal area); each region's centre, projected on
/// the scalp, is its master root. Member roots are area-uniform scalp samples that fall in the
/// region (rejection by nearest centre). Deterministic for a given seed (std::mt19937_64), and
/// independent of the number of threads. The curve roots are fixed centres (see RegionOptions);
/// the free centres start farthest from them and from each other, and relax around them.
///
/// Complexity: about K log K for the farthest-point seeds and linear in the samples for each
/// Lloyd iteration and the member roots (nearest centres through a grid of buckets).
/// \pre `options.count >= 1` and `options.membersPerWisp >= 0` (validateDocument checks
///   wisps.count and wisps.strands; HF_ASSERT).
/// \see Wang 2009, Sketch-Based Interactive Hairstyling, §1.3 (density).
WispRegions partitionScalp(const HeadModel& head, const RegionOptions& options);

}  // namespace hf
