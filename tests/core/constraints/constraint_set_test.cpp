// SPDX-License-Identifier: GPL-3.0-or-later
#include "hf/constraints/constraint_set.h"

#include <gtest/gtest.h>

#include <limits>
#include <utility>

#include "support/builders.h"

namespace hf {
namespace {

TEST(ConstraintSet, StraightCurveSetsTangentsWithFallingMagnitude) {
  const auto head = test::sphereHead();
  const HeadSamples samples(head, Grid::covering(head->scalpBounds(), 0.01, 0.1));
  CurveGeometry curve;
  curve.points = resampleCurve({{0.0, 0.31, 0.0}, {0.0, 0.31, 0.15}, {0.0, 0.2, 0.2}}, 0.004, 0);
  ConstraintOptions options;
  const ConstraintSet set = buildConstraints({curve}, samples, options);
  ASSERT_FALSE(set.nodes.empty());
  double firstMag = 0.0, lastMag = 1e9;
  for (std::size_t i = 0; i < set.nodes.size(); ++i) {
    const Eigen::Vector3d g = samples.grid().position(set.nodes[i]);
    EXPECT_FALSE(samples.blocked(set.nodes[i]));
    EXPECT_EQ(set.curves[i], 0);
    EXPECT_LE(set.vectors[i].norm(), options.startMagnitude + 1e-6);
    EXPECT_GE(set.vectors[i].norm(), options.endMagnitude - 1e-6);
    if ((g - curve.points.front()).norm() < 0.012) firstMag = std::max(firstMag, double(set.vectors[i].norm()));
    if ((g - curve.points.back()).norm() < 0.012) lastMag = std::min(lastMag, double(set.vectors[i].norm()));
  }
  EXPECT_GT(firstMag, 0.9);
  EXPECT_LT(lastMag, 0.2);
}

// Two curves a cell apart running away from each other (a parting): a node halfway between them
// takes both (their mean), whichever comes first in the document. The later one used to take
// it, and the hair rooted at the earlier one, reading its neighbour's vectors there, left its
// own curve (Fig. 10's curves 7 and 8: 14 mm and 4 mm from their masters, now 4 mm each).
TEST(ConstraintSet, ANodeHalfwayBetweenTwoCurvesTakesBoth) {
  const auto head = test::sphereHead();
  const HeadSamples samples(head, Grid::covering(head->scalpBounds(), 0.01, 0.1));
  const Grid& grid = samples.grid();
  const Eigen::Vector3d mid = grid.position(grid.dims[0] / 2, grid.dims[1] - 4, grid.dims[2] / 2);
  ASSERT_FALSE(samples.blocked(grid.index(grid.dims[0] / 2, grid.dims[1] - 4, grid.dims[2] / 2)));
  const Eigen::Vector3d half(0.004, 0.0, 0.0);
  CurveGeometry right, left;
  right.points = resampleCurve({mid + half, mid + 10.0 * half}, 0.004, 0);
  left.points = resampleCurve({mid - half, mid - 10.0 * half}, 0.004, 0);
  const auto vectorAtMid = [&](const std::vector<CurveGeometry>& curves) {
    const ConstraintSet set = buildConstraints(curves, samples);
    const std::int64_t node = grid.index(grid.dims[0] / 2, grid.dims[1] - 4, grid.dims[2] / 2);
    for (std::size_t i = 0; i < set.nodes.size(); ++i) {
      if (set.nodes[i] == node) return std::pair{Eigen::Vector3f(set.vectors[i]), set.curves[i]};
    }
    return std::pair{Eigen::Vector3f(Eigen::Vector3f::Constant(std::numeric_limits<float>::quiet_NaN())), -1};
  };
  const auto [a, curveA] = vectorAtMid({right, left});
  const auto [b, curveB] = vectorAtMid({left, right});
  EXPECT_NEAR(a.x(), 0.0f, 1e-6f) << a.transpose();  // +x and -x: the mean
  EXPECT_NEAR(b.x(), 0.0f, 1e-6f) << b.transpose();
  EXPECT_EQ(curveA, 0);  // the first curve's index names it
  EXPECT_EQ(curveB, 0);
}

/// A ponytail tied behind the sphere head, its tail falling from the tie.
CurveGeometry ponytailBehind() {
  CurveGeometry pony;
  pony.type = CurveType::Ponytail;
  pony.tiePoint = Eigen::Vector3d(0.0, 0.2, -0.13);
  pony.points = {pony.tiePoint, Eigen::Vector3d(0.0, 0.05, -0.14)};
  return pony;
}

TEST(ConstraintSet, PonytailPointsAlongTheScalpTowardO) {
  const auto head = test::sphereHead();
  const HeadSamples samples(head, Grid::covering(head->scalpBounds(), 0.01, 0.1));
  const CurveGeometry pony = ponytailBehind();
  const ConstraintSet set = buildConstraints({pony}, samples);
  std::size_t scalpNodes = 0;
  for (std::size_t i = 0; i < set.nodes.size(); ++i) {
    const auto idx = set.nodes[i];
    if (samples.scalpDistance(idx) > samples.grid().cell) continue;
    const Eigen::Vector3d v = set.vectors[i].cast<double>();
    const Eigen::Vector3d n = samples.scalpNormal(idx).cast<double>();
    const Eigen::Vector3d toO = pony.tiePoint - samples.grid().position(idx);
    if ((samples.grid().position(idx) - pony.tiePoint).norm() < 0.03) continue;  // the tail's nodes
    ++scalpNodes;
    EXPECT_GE(v.dot(n), -1e-5);   // never into the head
    EXPECT_GT(v.dot(toO), 0.0);   // toward the tie point
  }
  EXPECT_GT(scalpNodes, 50u);
}

// Issue 9 item 1: near a sketched straight curve the ponytail sets no scalp constraint (there
// the curve wins), farther off it still does; with the clearance off, it reaches the curve's root.
TEST(ConstraintSet, PonytailLeavesTheScalpNearAStraightCurveToIt) {
  const auto head = test::sphereHead();
  const HeadSamples samples(head, Grid::covering(head->scalpBounds(), 0.01, 0.1));
  const CurveGeometry pony = ponytailBehind();
  CurveGeometry straight;
  const Eigen::Vector3d root = head->closestScalpPoint(Eigen::Vector3d(0.15, 0.1, 0.05)).point;
  straight.points = resampleCurve({root, root + Eigen::Vector3d(0.04, -0.02, 0.0), root + Eigen::Vector3d(0.06, -0.12, 0.0)}, 0.004, 0);
  ConstraintOptions options;
  auto ponytailNodesNear = [&](const ConstraintSet& set, double radius) {
    std::size_t near = 0, far = 0;
    for (std::size_t i = 0; i < set.nodes.size(); ++i) {
      if (set.curves[i] != 0) continue;
      const Eigen::Vector3d g = samples.grid().position(set.nodes[i]);
      double d = std::numeric_limits<double>::infinity();
      for (const auto& p : straight.points) d = std::min(d, (p - g).norm());
      (d < radius ? near : far) += 1;
    }
    return std::pair{near, far};
  };
  const auto [near, far] = ponytailNodesNear(buildConstraints({pony, straight}, samples, options), options.curveClearance);
  EXPECT_EQ(near, 0u);
  EXPECT_GT(far, 50u);
  options.curveClearance = 0.0;
  EXPECT_GT(ponytailNodesNear(buildConstraints({pony, straight}, samples, options), 0.02).first, 0u);
}

// === Issue 8, section 6

TEST(ConstraintSet, UndefinedBehaviourCurveFarFromTheGridReachesNothingAndWalksNoFarIndices) {
  // A segment from 1e300 m away (its float -> int index casts were undefined behaviour), one of
  // a million metres that never comes near, and one 2 m above the head: none reaches a node.
  const auto head = test::sphereHead();
  const HeadSamples samples(head, Grid::covering(head->scalpBounds(), 0.01, 0.1));
  CurveGeometry far, long_, above;
  far.points = {{1e300, 0.0, 0.0}, {-1e300, 1e300, 0.0}};
  long_.points = {{-1e6, 5.0, 0.0}, {1e6, 5.0, 0.0}};
  above.points = {{0.0, 2.3, 0.0}, {0.0, 2.6, 0.1}};
  const ConstraintSet set = buildConstraints({far, long_, above}, samples);
  EXPECT_TRUE(set.nodes.empty());
  ASSERT_EQ(set.reached.size(), 3u);
  for (const auto n : set.reached) EXPECT_EQ(n, 0);
  const auto error = checkEveryCurveConstrains(set, "curves");
  ASSERT_FALSE(error.has_value());
  EXPECT_EQ(error.error().message.rfind("curves[0]: sets no constraint: no point of it lies in the field grid [", 0), 0u)
      << error.error().message;
}

TEST(ConstraintSet, UndefinedBehaviourSegmentCrossingTheGridFromAfarConstrainsItsInsidePart) {
  // A two-million-metre segment through the grid sets the same nodes as its part in the grid.
  const auto head = test::sphereHead();
  const HeadSamples samples(head, Grid::covering(head->scalpBounds(), 0.01, 0.1));
  const Grid& grid = samples.grid();
  const double y = grid.extent().y() - 0.02, z = 0.5 * (grid.origin.z() + grid.extent().z());
  CurveGeometry crossing, inside;
  crossing.points = {{-1e6, y, z}, {1e6, y, z}};
  inside.points = {{grid.origin.x(), y, z}, {grid.extent().x(), y, z}};
  const ConstraintSet a = buildConstraints({crossing}, samples);
  const ConstraintSet b = buildConstraints({inside}, samples);
  ASSERT_FALSE(a.nodes.empty());
  EXPECT_EQ(a.nodes, b.nodes);
  EXPECT_TRUE(checkEveryCurveConstrains(a, "curves").has_value());
}

}  // namespace
}  // namespace hf
