// SPDX-License-Identifier: GPL-3.0-or-later
#include "hf/strands/curve_fidelity.h"

#include <gtest/gtest.h>

namespace hf {
namespace {

/// A vertical line from (x, top, z) down by `length`, sampled every `step`.
std::vector<Eigen::Vector3d> hanging(double x, double z, double top, double length, double step) {
  std::vector<Eigen::Vector3d> out;
  for (double t = 0.0; t <= length + 1e-12; t += step) out.emplace_back(x, top - t, z);
  return out;
}

CurveGeometry straight(std::vector<Eigen::Vector3d> points) {
  CurveGeometry g;
  g.type = CurveType::Straight;
  g.points = std::move(points);
  return g;
}

TEST(CurveFidelity, DistanceToPolylineIsToTheNearestSegment) {
  const std::vector<Eigen::Vector3d> line{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}};
  EXPECT_DOUBLE_EQ(distanceToPolyline({0.5, 0.2, 0}, line), 0.2);
  EXPECT_DOUBLE_EQ(distanceToPolyline({1.3, 0.5, 0}, line), 0.3);
  EXPECT_DOUBLE_EQ(distanceToPolyline({-1, 0, 0}, line), 1.0);
  EXPECT_DOUBLE_EQ(distanceToPolyline({2, 2, 2}, {{2, 2, 0}}), 2.0);
}

TEST(CurveFidelity, AMasterOnItsCurveIsFullyFollowed) {
  const std::vector<CurveGeometry> curves{straight(hanging(0.0, 0.1, 0.2, 0.2, 0.004))};
  StrandSet paths;
  paths.add(hanging(0.3, 0.1, 0.2, 0.3, 0.005), 0, true, StopReason::WeakField);      // elsewhere
  paths.add(hanging(0.002, 0.1, 0.2, 0.3, 0.005), 1, true, StopReason::WeakField);    // 2 mm off
  const auto figures = measureCurveFidelity(curves, paths, {1});
  ASSERT_EQ(figures.size(), 1u);
  EXPECT_EQ(figures[0].wisp, 1);
  EXPECT_NEAR(figures[0].length, 0.2, 1e-9);
  EXPECT_NEAR(figures[0].meanDistance, 0.002, 1e-9);
  EXPECT_NEAR(figures[0].followedShare, 1.0, 1e-9);
}

TEST(CurveFidelity, HairThatStopsHalfWayOrRunsBackwardsFollowsOnlyWhereItMatches) {
  const std::vector<CurveGeometry> curves{straight(hanging(0.0, 0.1, 0.2, 0.2, 0.004))};
  StrandSet paths;
  paths.add(hanging(0.0, 0.1, 0.2, 0.1, 0.005), 0, true, StopReason::WeakField);  // half the length
  auto up = hanging(0.001, 0.1, 0.2, 0.2, 0.005);
  std::reverse(up.begin(), up.end());  // along the curve, but growing upwards
  paths.add(up, 1, true, StopReason::WeakField);
  const auto figures = measureCurveFidelity(curves, paths, {});  // no seeded wisp: nearest root
  ASSERT_EQ(figures.size(), 1u);
  EXPECT_EQ(figures[0].wisp, 0);
  EXPECT_NEAR(figures[0].followedShare, 0.5, 0.03);
  EXPECT_DOUBLE_EQ(figures[0].meanDistance, 0.0);
}

TEST(CurveFidelity, PonytailCountsMastersPassingItsTie) {
  CurveGeometry tail = straight(hanging(0.0, -0.1, 0.1, 0.15, 0.004));
  tail.type = CurveType::Ponytail;
  tail.tiePoint = Eigen::Vector3d(0.0, 0.1, -0.1);
  StrandSet paths;
  for (int i = 0; i < 4; ++i) {  // three pass through the tie, one hangs 5 cm beside it
    std::vector<Eigen::Vector3d> path{{0.05 * i - 0.05, 0.2, -0.05}};
    path.push_back(i < 3 ? tail.tiePoint : Eigen::Vector3d(0.05, 0.1, -0.1));
    paths.add(path, i, true, StopReason::WeakField);
  }
  const auto figures = measureCurveFidelity({tail}, paths, {});
  ASSERT_EQ(figures.size(), 1u);
  EXPECT_EQ(figures[0].tieMasters, 4u);
  EXPECT_DOUBLE_EQ(figures[0].throughTie, 0.75);
}

}  // namespace
}  // namespace hf
