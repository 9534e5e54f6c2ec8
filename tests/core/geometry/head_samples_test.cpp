// SPDX-License-Identifier: GPL-3.0-or-later
#include "hf/geometry/head_samples.h"

#include <gtest/gtest.h>

#include <random>

#include "support/builders.h"

namespace hf {
namespace {

TEST(HeadSamples, GridLookupMatchesTreeQueries) {
  const auto head = test::sphereHead(4);
  const Grid grid = Grid::covering(head->scalpBounds(), 0.006, 0.05);
  const HeadSamples samples(head, grid);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < 300; ++i) {
    const Eigen::Vector3d p = grid.origin + Eigen::Vector3d(u(rng), u(rng), u(rng)).cwiseProduct(grid.extent() - grid.origin);
    const SurfaceSample s = samples.sample(p);
    const double exact = head->signedDistance(p);
    if (std::abs(exact) < 2.0 * grid.cell) {
      // Near the surface, trilinear signed distance is within a fraction of a cell of the truth.
      EXPECT_NEAR(s.signedDistance, exact, 0.25 * grid.cell);
      EXPECT_NEAR(samples.sampleNearSurface(p).signedDistance, exact, 1e-9);
    } else {
      // Farther out, the samples keep the side and bound the distance from below.
      EXPECT_EQ(s.signedDistance < 0.0, exact < 0.0);
      EXPECT_LE(std::abs(s.signedDistance), std::abs(exact) + 0.25 * grid.cell);
    }
  }
}

TEST(HeadSamples, NodesKnowScalpDistanceAndBlocking) {
  const auto head = test::sphereHead(4);
  const Grid grid = Grid::covering(head->scalpBounds(), 0.01, 0.05);
  const HeadSamples samples(head, grid);
  std::size_t blocked = 0;
  for (std::int64_t i = 0; i < grid.nodeCount(); ++i) {
    const Eigen::Vector3d p = grid.position(i);
    EXPECT_EQ(samples.blocked(i), head->inside(p));
    blocked += samples.blocked(i) ? 1 : 0;
    const double scalp = (head->closestScalpPoint(p).point - p).norm();
    if (scalp < 2.0 * grid.cell) {
      EXPECT_NEAR(samples.scalpDistance(i), scalp, 1e-5);
    } else {
      EXPECT_GE(samples.scalpDistance(i), 2.0 * grid.cell);  // beyond the band: only "far"
    }
  }
  EXPECT_GT(blocked, 0u);
}

TEST(HeadSamples, PushOutLeavesNoPointInside) {
  const auto head = test::sphereHead(4);
  const Grid grid = Grid::covering(head->scalpBounds(), 0.008, 0.05);
  const HeadSamples samples(head, grid);
  std::mt19937_64 rng(3);
  std::normal_distribution<double> n(0.0, 1.0);
  for (int i = 0; i < 500; ++i) {
    const Eigen::Vector3d dir = Eigen::Vector3d(n(rng), std::abs(n(rng)) + 0.5, n(rng)).normalized();
    const Eigen::Vector3d p = Eigen::Vector3d(0, 0.2, 0) + (0.09 + 0.015 * (i % 3)) * dir;
    const Eigen::Vector3d q = samples.pushOut(p, 0.0005);
    EXPECT_FALSE(head->inside(q)) << "point " << i;
    EXPECT_GE(head->signedDistance(q), 0.0002);
    if (head->signedDistance(p) > 0.001) {
      EXPECT_EQ(q, p);
    }
  }
}

}  // namespace
}  // namespace hf
