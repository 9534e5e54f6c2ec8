// SPDX-License-Identifier: GPL-3.0-or-later
#include "hf/strands/wisp_regions.h"

#include <gtest/gtest.h>

#include "support/builders.h"

namespace hf {
namespace {

constexpr double kOnSurface = 1e-7;

TEST(WispRegions, RootsOnTheScalpWithExactCounts) {
  const auto head = test::sphereHead();
  RegionOptions options;
  options.count = 40;
  options.membersPerWisp = 25;
  const WispRegions regions = partitionScalp(*head, options);
  ASSERT_EQ(regions.centres.size(), 40u);
  ASSERT_EQ(regions.memberOffsets.size(), 41u);
  for (const auto& c : regions.centres) EXPECT_LT(head->closestScalpPoint(c).distance, kOnSurface);
  for (std::size_t w = 0; w < 40; ++w) {
    EXPECT_EQ(regions.memberOffsets[w + 1] - regions.memberOffsets[w], 25u);
    for (auto m = regions.memberOffsets[w]; m < regions.memberOffsets[w + 1]; ++m) {
      const Eigen::Vector3d& p = regions.memberRoots[m];
      EXPECT_LT(head->closestScalpPoint(p).distance, kOnSurface);
      // Each member root is in its own region: no centre is nearer than its master root.
      const double own = (p - regions.centres[w]).squaredNorm();
      for (const auto& c : regions.centres) EXPECT_GE((p - c).squaredNorm(), own - 1e-15);
    }
  }
}

/// K = 100 regions of `head`'s scalp each hold between half and 1.6 times the mean sample count.
void expectRoughlyEqualArea(const HeadModel& head) {
  RegionOptions options;
  options.count = 100;
  options.membersPerWisp = 0;
  options.samplesPerRegion = 200;  // enough samples per region to measure its area
  const WispRegions regions = partitionScalp(head, options);
  std::vector<int> count(100, 0);
  for (const auto r : regions.sampleRegion) ++count[static_cast<std::size_t>(r)];
  const double mean = static_cast<double>(regions.samples.size()) / 100.0;
  for (const int c : count) {
    EXPECT_GT(c, 0.5 * mean);
    EXPECT_LT(c, 1.6 * mean);
  }
}

TEST(WispRegions, RegionsHaveRoughlyEqualAreaOnMannequin) {
  expectRoughlyEqualArea(*test::mannequinHeadModel());
}

TEST(WispRegions, RealHeadRegionsHaveRoughlyEqualArea) {
  HF_REQUIRE_SHARED_HEADS();
  expectRoughlyEqualArea(*test::sharedHeadModel("lps_head.obj"));
}

TEST(WispRegions, SameSeedSameRegions) {
  const auto head = test::sphereHead();
  RegionOptions options;
  options.count = 20;
  options.membersPerWisp = 10;
  const WispRegions a = partitionScalp(*head, options);
  const WispRegions b = partitionScalp(*head, options);
  EXPECT_EQ(a.centres, b.centres);
  EXPECT_EQ(a.memberRoots, b.memberRoots);
  options.seed = 2;
  EXPECT_NE(partitionScalp(*head, options).memberRoots, a.memberRoots);
}

}  // namespace
}  // namespace hf
