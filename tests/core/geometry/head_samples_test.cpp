// SPDX-License-Identifier: GPL-3.0-or-later
#include "hf/geometry/head_samples.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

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

/// Random points near `head`'s surface (offset along the normal of a random face point by -3 to
/// +3 mm, and by up to two cells outward), checked against the exact tree: the near-surface
/// sample is exact, the clearance bound never exceeds the truth, and pushOut leaves every point
/// outside with the full clearance, whatever the interpolated distance says.
void expectExactNearSurface(const std::shared_ptr<const HeadModel>& head, double cell, std::uint64_t seed,
                            int maxPockets) {
  const Grid grid = Grid::covering(head->scalpBounds(), cell, 0.05);
  const HeadSamples samples(head, grid);
  const TriangleMesh& mesh = head->mesh();
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::uniform_int_distribution<std::size_t> pick(0, mesh.faces.size() - 1);
  constexpr double kClearance = 0.0005;
  int checked = 0, near = 0, leftAlone = 0, pockets = 0;
  for (int i = 0; i < 4000; ++i) {
    const auto& tri = mesh.faces[pick(rng)];
    const Eigen::Vector3d& a = mesh.vertices[static_cast<std::size_t>(tri[0])];
    const Eigen::Vector3d& b = mesh.vertices[static_cast<std::size_t>(tri[1])];
    const Eigen::Vector3d& c = mesh.vertices[static_cast<std::size_t>(tri[2])];
    const Eigen::Vector3d normal = (b - a).cross(c - a);
    if (!(normal.norm() > 1e-18)) continue;
    double s = u(rng), t = u(rng);
    if (s + t > 1.0) s = 1.0 - s, t = 1.0 - t;
    const double offset = i % 2 ? (u(rng) - 0.5) * 0.006 : u(rng) * 2.0 * cell;
    const Eigen::Vector3d p = a + s * (b - a) + t * (c - a) + offset * normal.normalized();
    if (!grid.contains(p)) continue;
    const ClosestPoint e = head->headIndex().closestPoint(p);
    const double exact = e.inside ? -e.distance : e.distance;
    if (e.distance < 0.5 * cell) {
      EXPECT_NEAR(samples.sampleNearSurface(p).signedDistance, exact, 1e-9) << "point " << i;
      ++near;
    }
    // A positive bound means a ball free of faces reaches p from outside. Where the exact
    // (pseudonormal) side still says inside, the mesh folds through itself (the scan's eyelids)
    // and inside is not defined there: such pockets are counted, not judged.
    const double bound = samples.clearanceBound(p);
    if (bound > 0.0 && exact < 0.0) {
      ++pockets;
      continue;
    }
    if (bound > 0.0) {
      EXPECT_LE(bound, exact + 1e-6) << "point " << i;
    }
    const Eigen::Vector3d q = samples.pushOut(p, kClearance);
    EXPECT_FALSE(head->inside(q)) << "point " << i;
    EXPECT_GE(head->signedDistance(q), kClearance - 1e-7) << "point " << i;
    if (q == p) ++leftAlone;
    ++checked;
  }
  EXPECT_GT(checked, 2000);
  EXPECT_GT(near, 1000);
  EXPECT_GT(leftAlone, 1000);  // the corner test proves most outward points clear
  EXPECT_LE(pockets, maxPockets);
}

TEST(HeadSamples, NearSurfaceSamplesMatchTreeOnMannequin) {
  expectExactNearSurface(test::mannequinHeadModel(), 0.0075, 11, 0);
}

TEST(HeadSamples, RealHeadNearSurfaceSamplesMatchTree) {
  HF_REQUIRE_SHARED_HEADS();
  expectExactNearSurface(test::sharedHeadModel("lps_head.obj"), 0.0075, 12, 6);
}

TEST(HeadSamples, UndefinedBehaviourFaceFarFromAFineGridIsSkipped) {
  // A skin face 900 m away is 9e9 cells of 1e-7 m from a tiny scalp's grid: its cell range
  // overflowed the int cast. It is simply outside the grid.
  TriangleMesh mesh = test::sphereMesh(1e-5, Eigen::Vector3d::Zero(), 2);
  const auto scalpFaces = static_cast<std::int32_t>(mesh.faces.size());
  const auto base = static_cast<std::int32_t>(mesh.vertices.size());
  mesh.vertices.insert(mesh.vertices.end(), {{900.0, 0.0, 0.0}, {900.0, 1.0, 0.0}, {900.0, 0.0, 1.0}});
  mesh.faces.push_back({base, base + 1, base + 2});
  std::vector<std::int32_t> scalp(static_cast<std::size_t>(scalpFaces));
  for (std::int32_t f = 0; f < scalpFaces; ++f) scalp[static_cast<std::size_t>(f)] = f;
  const auto head = std::make_shared<const HeadModel>(std::move(mesh), std::move(scalp));
  const Grid grid = Grid::covering(head->scalpBounds(), 1e-7, 2e-6);
  const HeadSamples samples(head, grid);
  const Eigen::Vector3d outside(0.0, 1.5e-5, 0.0);
  EXPECT_GT(samples.sample(outside).signedDistance, 0.0);
  EXPECT_LT(samples.sample(Eigen::Vector3d::Zero()).signedDistance, 0.0);
}

}  // namespace
}  // namespace hf
