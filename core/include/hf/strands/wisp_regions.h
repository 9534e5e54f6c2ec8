// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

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
};

struct RegionOptions {
  int count = 100;             ///< K
  int membersPerWisp = 99;     ///< member roots per region (density * N - 1)
  std::uint64_t seed = 1;
  int lloydIterations = 6;
  int samplesPerRegion = 24;   ///< area-uniform scalp samples per region for the partition
};

/// \brief Partitions the scalp by Lloyd's algorithm on area-uniform samples (a centroidal
/// Voronoi tessellation, so regions have roughly equal area); each region's centre, projected on
/// the scalp, is its master root. Member roots are area-uniform scalp samples that fall in the
/// region (rejection by nearest centre). Deterministic for a given seed (std::mt19937_64), and
/// independent of the number of threads.
///
/// Complexity: about K log K for the farthest-point seeds and linear in the samples for each
/// Lloyd iteration and the member roots (nearest centres through a grid of buckets).
/// \throws InvalidInput when count < 1 or membersPerWisp < 0.
WispRegions partitionScalp(const HeadModel& head, const RegionOptions& options);

}  // namespace hf
