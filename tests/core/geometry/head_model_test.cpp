// SPDX-License-Identifier: GPL-3.0-or-later
#include "hf/geometry/head_model.h"

#include <gtest/gtest.h>

#include "hf/exception.h"
#include "support/builders.h"

namespace hf {
namespace {

TEST(HeadModel, ScalpQueriesOnTheSphereHead) {
  const auto head = test::sphereHead();
  const Eigen::Vector3d centre(0.0, 0.2, 0.0);
  EXPECT_GT(head->scalpCentroid().y(), 0.22);
  const ClosestPoint c = head->closestScalpPoint(Eigen::Vector3d(0.0, 0.5, 0.0));
  EXPECT_NEAR((c.point - centre).norm(), 0.1, 2e-3);
  EXPECT_GT(c.normal.y(), 0.99);
  EXPECT_TRUE(head->inside(centre));
  EXPECT_FALSE(head->inside(Eigen::Vector3d(0.0, 0.35, 0.0)));
  EXPECT_LT(head->signedDistance(centre), -0.09);
}

TEST(HeadModel, SketchRayMustLandOnTheScalp) {
  const auto head = test::sphereHead();
  // From the front: a ray at the top of the sphere hits scalp, one through the middle hits skin.
  EXPECT_TRUE(head->scalpRayHit(Eigen::Vector3d(0.0, 0.28, 1.0), Eigen::Vector3d(0, 0, -1)).has_value());
  EXPECT_FALSE(head->scalpRayHit(Eigen::Vector3d(0.0, 0.2, 1.0), Eigen::Vector3d(0, 0, -1)).has_value());
  EXPECT_FALSE(head->scalpRayHit(Eigen::Vector3d(0.5, 0.2, 1.0), Eigen::Vector3d(0, 0, -1)).has_value());
}

TEST(HeadModel, InwardWoundMeshIsFlipped) {
  TriangleMesh mesh = test::sphereMesh(0.1, Eigen::Vector3d(0.0, 0.2, 0.0), 3);
  for (auto& t : mesh.faces) std::swap(t[1], t[2]);
  const HeadModel head(mesh, {0, 1, 2});
  EXPECT_GT(head.mesh().signedVolume(), 0.0);
  EXPECT_TRUE(head.inside(Eigen::Vector3d(0.0, 0.2, 0.0)));
}

TEST(HeadModel, BrokenMeshesGiveClearErrors) {
  TriangleMesh empty;
  EXPECT_THROW(HeadModel(empty, {}), InvalidInput);
  TriangleMesh nan = test::sphereMesh(0.1);
  nan.vertices[3].x() = std::nan("");
  EXPECT_THROW(HeadModel(nan, {0}), InvalidInput);
  TriangleMesh bad = test::sphereMesh(0.1);
  bad.faces[0][1] = 100000;
  EXPECT_THROW(HeadModel(bad, {0}), InvalidInput);
  EXPECT_THROW(HeadModel(test::sphereMesh(0.1), {}), InvalidInput);
}

TEST(HeadModel, HairlineRuleSelectsTheCrownOnly) {
  TriangleMesh mesh = test::sphereMesh(0.1, Eigen::Vector3d(0.0, 0.2, 0.0), 4);
  const auto scalp = scalpFacesByRule(mesh, HairlineRule{});
  ASSERT_FALSE(scalp.empty());
  for (const auto f : scalp) {
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (const auto v : mesh.faces[static_cast<std::size_t>(f)]) c += mesh.vertices[static_cast<std::size_t>(v)] / 3.0;
    EXPECT_GE(c.y(), 0.3 - HairlineRule{}.crownDepth - 1e-9);
    EXPECT_FALSE(mesh.faceNormal(static_cast<std::size_t>(f)).z() > 0.55 && c.y() < 0.3 - 0.05);
  }
}

TEST(HeadModel, ScalpGroupWinsOverTheRuleAndAnEmptyGroupFallsBackToIt) {
  TriangleMesh mesh = test::sphereMesh(0.1, Eigen::Vector3d(0.0, 0.2, 0.0), 3);
  const std::vector<std::int32_t> rule = scalpFacesByRule(mesh, HairlineRule{});
  ASSERT_FALSE(rule.empty());
  // No group named scalp: the rule's faces.
  EXPECT_TRUE(scalpGroupFaces(mesh).empty());
  EXPECT_EQ(scalpFacesOf(mesh, HairlineRule{}), rule);
  // A scalp group with no face: still the rule.
  mesh.groupNames = {"skin", "scalp"};
  mesh.groups.assign(mesh.faces.size(), 0);
  EXPECT_TRUE(scalpGroupFaces(mesh).empty());
  EXPECT_EQ(scalpFacesOf(mesh, HairlineRule{}), rule);
  // Faces 2, 5 and 7 in the scalp group: exactly those, in face order, whatever the rule says.
  for (const std::size_t f : {7u, 2u, 5u}) mesh.groups[f] = 1;
  const std::vector<std::int32_t> grouped{2, 5, 7};
  EXPECT_EQ(scalpGroupFaces(mesh), grouped);
  EXPECT_EQ(scalpFacesOf(mesh, HairlineRule{}), grouped);
  EXPECT_EQ(HeadModel::withScalpGroupOrRule(mesh).scalpFaces(), grouped);
}

/// Just above the scalp is outside, just below is inside, and the middle of the skull is inside.
void expectScalpAndWorkingInsideTest(const HeadModel& head) {
  EXPECT_GT(head.scalpFaces().size(), 100u);
  for (std::size_t i = 0; i < head.scalpFaces().size(); i += 17) {
    const auto f = static_cast<std::size_t>(head.scalpFaces()[i]);
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (const auto v : head.mesh().faces[f]) c += head.mesh().vertices[static_cast<std::size_t>(v)] / 3.0;
    const Eigen::Vector3d n = head.mesh().faceNormal(f);
    EXPECT_FALSE(head.inside(c + 0.003 * n));
    EXPECT_TRUE(head.inside(c - 0.003 * n));
  }
  EXPECT_TRUE(head.inside(head.scalpCentroid() - 0.06 * Eigen::Vector3d::UnitY()));
}

TEST(HeadModel, MannequinHasScalpAndWorkingInsideTest) {
  expectScalpAndWorkingInsideTest(*test::mannequinHeadModel());
}

TEST(HeadModel, RealHeadsHaveScalpAndWorkingInsideTest) {
  HF_REQUIRE_SHARED_HEADS();
  // The closed scan and the open mesh.
  for (const char* name : {"lps_head.obj", "ponytail_head.obj"}) {
    SCOPED_TRACE(name);
    expectScalpAndWorkingInsideTest(*test::sharedHeadModel(name));
  }
}

}  // namespace
}  // namespace hf
