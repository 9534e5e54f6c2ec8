// SPDX-License-Identifier: GPL-3.0-or-later
#include "hf/geometry/spatial_index.h"

#include <gtest/gtest.h>

#include <limits>

#include "geometry/cgal_errors.h"
#include "hf/exception.h"
#include "support/builders.h"

namespace hf {
namespace {

constexpr double kSphereTol = 2e-3;  // faceting of a level-4 icosphere of radius 0.1 m

TEST(SpatialIndex, ClosestPointOnSphereIsRadial) {
  const TriangleMesh mesh = test::sphereMesh(0.1, Eigen::Vector3d::Zero(), 4);
  const SpatialIndex index(mesh);
  for (const Eigen::Vector3d& p : {Eigen::Vector3d(0.3, 0.1, -0.2), Eigen::Vector3d(0.01, 0.02, 0.0)}) {
    const ClosestPoint c = index.closestPoint(p);
    EXPECT_NEAR(c.point.norm(), 0.1, kSphereTol);
    EXPECT_GT(c.normal.dot(p.normalized()), 0.99);
    EXPECT_NEAR(c.normal.norm(), 1.0, 1e-9);
  }
}

TEST(SpatialIndex, InsideOutsideOfAClosedSphere) {
  const TriangleMesh mesh = test::sphereMesh(0.1, Eigen::Vector3d::Zero(), 3);
  const SpatialIndex index(mesh);
  EXPECT_TRUE(index.closestPoint(Eigen::Vector3d(0.0, 0.0, 0.0)).inside);
  EXPECT_TRUE(index.closestPoint(Eigen::Vector3d(0.09, 0.0, 0.0)).inside);
  EXPECT_FALSE(index.closestPoint(Eigen::Vector3d(0.11, 0.0, 0.0)).inside);
  EXPECT_FALSE(index.closestPoint(Eigen::Vector3d(1.0, 1.0, 1.0)).inside);
  // Points whose nearest feature is a vertex or an edge are classified too.
  for (const auto& v : mesh.vertices) {
    EXPECT_FALSE(index.closestPoint(1.05 * v).inside);
    EXPECT_TRUE(index.closestPoint(0.95 * v).inside);
  }
}

TEST(SpatialIndex, RayHitsTheNearSide) {
  const TriangleMesh mesh = test::sphereMesh(0.1, Eigen::Vector3d::Zero(), 3);
  const SpatialIndex index(mesh);
  const auto hit = index.rayHit(Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(0, 0, -2));
  ASSERT_TRUE(hit.has_value());
  EXPECT_NEAR(hit->point.z(), 0.1, kSphereTol);
  EXPECT_NEAR(hit->t, 0.9, kSphereTol);
  EXPECT_FALSE(index.rayHit(Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(0, 0, 1)).has_value());
  EXPECT_FALSE(index.rayHit(Eigen::Vector3d(0.5, 0, 1), Eigen::Vector3d(0, 0, -1)).has_value());
}

TEST(SpatialIndex, SubsetIndexesOnlyItsFaces) {
  const TriangleMesh mesh = test::sphereMesh(0.1, Eigen::Vector3d::Zero(), 3);
  std::vector<std::int32_t> top;
  for (std::size_t f = 0; f < mesh.faceCount(); ++f) {
    if (mesh.faceNormal(f).y() > 0.5) top.push_back(static_cast<std::int32_t>(f));
  }
  const SpatialIndex index(mesh, top);
  EXPECT_EQ(index.faces().size(), top.size());
  const ClosestPoint c = index.closestPoint(Eigen::Vector3d(0, -1, 0));
  EXPECT_GT(c.point.y(), 0.0);
}

TEST(SpatialIndex, DegenerateMeshIsRejected) {
  TriangleMesh mesh;
  mesh.vertices = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
  mesh.faces = {{0, 1, 2}};
  EXPECT_THROW(SpatialIndex index(mesh), InvalidInput);
}

// === Issue 8, section 6

TEST(SpatialIndex, MessageCgalFailureIsOneLineAndCgalPrintsNothing) {
  // CGAL's own handler printed five lines before throwing, and its what() has four.
  detail::installCgalHandlers();
  testing::internal::CaptureStderr();
  std::string message;
  try {
    try {
      CGAL::precondition_fail("!is_degenerate()", "Ray_3.h", 42, "a ray needs\ntwo points");
    } catch (const CGAL::Failure_exception& e) {
      EXPECT_NE(std::string(e.what()).find('\n'), std::string::npos) << "CGAL's own message spans lines";
      detail::rethrowCgal(e, "ray query");
    }
  } catch (const InvalidInput& e) {
    message = e.what();
  }
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
  EXPECT_EQ(message, R"(ray query: CGAL CGAL check failed: !is_degenerate() (a ray needs\ntwo points))");
}

TEST(SpatialIndex, CrashQueriesFromFarAwayOrNotFiniteAreNoHitsNotCgalFailures) {
  // From 1e300 m a unit step does not move the ray's second point: CGAL's ray was degenerate.
  const SpatialIndex index(test::sphereMesh(0.1, Eigen::Vector3d::Zero(), 3));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(index.rayHit(Eigen::Vector3d(0, 0, 1e300), Eigen::Vector3d(0, 0, -1)).has_value());
  EXPECT_FALSE(index.rayHit(Eigen::Vector3d(nan, 0, 1), Eigen::Vector3d(0, 0, -1)).has_value());
  EXPECT_FALSE(index.rayHit(Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(nan, 0, -1)).has_value());
  EXPECT_THROW((void)index.closestPoint(Eigen::Vector3d(nan, 0, 0)), InvalidInput);
}

}  // namespace
}  // namespace hf
