// SPDX-License-Identifier: GPL-3.0-or-later
#include "hf/strands/wisp_regions.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <cmath>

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

/// Each region's share of the area-uniform samples, over the mean share, in ascending order.
std::vector<double> areaRatios(const WispRegions& regions) {
  const std::size_t K = regions.centres.size();
  std::vector<double> ratio(K, 0.0);
  const double mean = static_cast<double>(regions.samples.size()) / static_cast<double>(K);
  for (const auto r : regions.sampleRegion) ratio[static_cast<std::size_t>(r)] += 1.0 / mean;
  std::sort(ratio.begin(), ratio.end());
  return ratio;
}

TEST(WispRegions, RegionsHaveRoughlyEqualAreaOnTheBuiltInHead) {
  const auto head = test::mannequinHeadModel();
  for (const int K : {100, 1000}) {
    RegionOptions options;
    options.count = K;
    options.membersPerWisp = 0;
    options.samplesPerRegion = 200;  // enough samples per region to measure its area
    const std::vector<double> ratio = areaRatios(partitionScalp(*head, options));
    EXPECT_GT(ratio.front(), 0.5) << "K = " << K;
    EXPECT_LT(ratio.back(), 1.6) << "K = " << K;
  }
}

// Many regions (the grids' cells then hold few centres): every sample and member root is in the
// region of its nearest centre, checked by brute force, and the regions stay about equal (six
// Lloyd iterations leave a few more outliers as K grows: at K = 2000 the smallest region has
// half the mean area, the 1st and 99th percentiles 0.71 and 1.33).
TEST(WispRegions, ManyRegionsStayEqualAndExact) {
  const auto head = test::mannequinHeadModel();
  RegionOptions options;
  options.count = 2000;
  options.membersPerWisp = 2;
  options.samplesPerRegion = 200;
  const WispRegions regions = partitionScalp(*head, options);
  ASSERT_EQ(regions.centres.size(), 2000u);
  const std::vector<double> ratio = areaRatios(regions);
  EXPECT_GT(ratio[20], 0.6);
  EXPECT_LT(ratio[1980], 1.45);
  EXPECT_GT(ratio.front(), 0.4);
  EXPECT_LT(ratio.back(), 1.7);
  auto nearest = [&](const Eigen::Vector3d& p) {
    std::size_t best = 0;
    for (std::size_t c = 1; c < regions.centres.size(); ++c) {
      if ((regions.centres[c] - p).squaredNorm() < (regions.centres[best] - p).squaredNorm()) best = c;
    }
    return best;
  };
  for (std::size_t i = 0; i < regions.samples.size(); i += 197) {
    EXPECT_EQ(static_cast<std::size_t>(regions.sampleRegion[i]), nearest(regions.samples[i])) << "sample " << i;
  }
  for (std::size_t w = 0; w < 2000; ++w) {
    ASSERT_EQ(regions.memberOffsets[w + 1] - regions.memberOffsets[w], 2u);
    for (auto m = regions.memberOffsets[w]; m < regions.memberOffsets[w + 1]; ++m) {
      EXPECT_EQ(nearest(regions.memberRoots[m]), w) << "member root " << m;
    }
  }
}

// Farthest-point seeds are spread: no two centres closer than a fraction of a region's size.
TEST(WispRegions, CentresAreSpreadOut) {
  const auto head = test::mannequinHeadModel();
  RegionOptions options;
  options.count = 2000;
  options.membersPerWisp = 0;
  const WispRegions regions = partitionScalp(*head, options);
  const double diameter = std::sqrt(head->scalpArea() / 2000.0);
  double closest = 1e300;
  for (std::size_t a = 0; a < regions.centres.size(); ++a) {
    for (std::size_t b = a + 1; b < regions.centres.size(); ++b) {
      closest = std::min(closest, (regions.centres[a] - regions.centres[b]).norm());
    }
  }
  EXPECT_GT(closest, 0.25 * diameter);
}

TEST(WispRegions, SameRegionsOnOneThreadAsOnMany) {
  const auto head = test::mannequinHeadModel();
  RegionOptions options;
  options.count = 1500;
  options.membersPerWisp = 5;
  const WispRegions many = partitionScalp(*head, options);
  const tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
  const WispRegions single = partitionScalp(*head, options);
  EXPECT_EQ(single.centres, many.centres);
  EXPECT_EQ(single.sampleRegion, many.sampleRegion);
  EXPECT_EQ(single.memberRoots, many.memberRoots);
}

}  // namespace
}  // namespace hf

namespace hf {
namespace {

/// Points spread over the built-in head's scalp: the centres of a coarse partition.
std::vector<Eigen::Vector3d> scalpPoints(const HeadModel& head, int count) {
  RegionOptions coarse;
  coarse.count = count;
  coarse.membersPerWisp = 0;
  coarse.seed = 7;
  return partitionScalp(head, coarse).centres;
}

// Issue 9 item 3: curve roots are fixed centres (a master starts exactly at each, after the
// Lloyd iterations), curveWisp names them, and the regions stay about equal in area.
TEST(WispRegions, CurveRootsAreFixedCentresAndRegionsStayEqual) {
  const auto head = test::mannequinHeadModel();
  RegionOptions options;
  options.count = 100;
  options.membersPerWisp = 0;
  options.samplesPerRegion = 200;
  for (const auto& p : scalpPoints(*head, 9)) options.curveRoots.push_back(p + 0.003 * head->closestScalpPoint(p).normal);
  const WispRegions regions = partitionScalp(*head, options);
  ASSERT_EQ(regions.curveWisp.size(), 9u);
  for (std::size_t k = 0; k < 9; ++k) {
    ASSERT_EQ(regions.curveWisp[k], static_cast<std::int32_t>(k));  // nine roots far apart: one seed each
    EXPECT_EQ(regions.centres[k], head->closestScalpPoint(options.curveRoots[k]).point);
  }
  const std::vector<double> ratio = areaRatios(regions);
  EXPECT_GT(ratio.front(), 0.5);
  EXPECT_LT(ratio.back(), 1.6);
  // Without roots the partition is the one of before, and curveWisp is empty.
  options.curveRoots.clear();
  const WispRegions plain = partitionScalp(*head, options);
  EXPECT_TRUE(plain.curveWisp.empty());
  EXPECT_NE(plain.centres, regions.centres);
}

// Two roots nearer than a fifth of a region diameter share one seed (the first curve's root); roots
// farther apart, as on both sides of a parting, seed a wisp each.
TEST(WispRegions, CloseCurveRootsShareOneSeed) {
  const auto head = test::mannequinHeadModel();
  RegionOptions options;
  options.count = 100;
  options.membersPerWisp = 4;
  const double diameter = std::sqrt(head->scalpArea() / 100.0);
  const Eigen::Vector3d a = scalpPoints(*head, 3)[1];
  const ClosestPoint at = head->closestScalpPoint(a);
  const Eigen::Vector3d side = at.normal.unitOrthogonal();
  auto onScalp = [&](double offset) { return head->closestScalpPoint(a + offset * diameter * side).point; };
  options.curveRoots = {a, onScalp(0.1), onScalp(-0.3)};
  const WispRegions regions = partitionScalp(*head, options);
  ASSERT_EQ(regions.curveWisp.size(), 3u);
  EXPECT_EQ(regions.curveWisp[0], regions.curveWisp[1]);
  EXPECT_NE(regions.curveWisp[0], regions.curveWisp[2]);
  EXPECT_EQ(regions.centres[static_cast<std::size_t>(regions.curveWisp[0])], at.point);
  EXPECT_EQ(regions.centres[static_cast<std::size_t>(regions.curveWisp[2])], head->closestScalpPoint(options.curveRoots[2]).point);
  EXPECT_EQ(regions.memberOffsets.back(), 400u);
}

// More curve roots than wisps (a preview with few wisps): the first K seed a wisp each, the
// later ones have none.
TEST(WispRegions, MoreCurveRootsThanWispsSeedTheFirstOnes) {
  const auto head = test::mannequinHeadModel();
  RegionOptions options;
  options.count = 3;
  options.curveRoots = scalpPoints(*head, 5);
  const WispRegions regions = partitionScalp(*head, options);
  ASSERT_EQ(regions.centres.size(), 3u);
  EXPECT_EQ(regions.curveWisp, (std::vector<std::int32_t>{0, 1, 2, -1, -1}));
  for (std::size_t k = 0; k < 3; ++k) EXPECT_EQ(regions.centres[k], head->closestScalpPoint(options.curveRoots[k]).point);
}

}  // namespace
}  // namespace hf
