// SPDX-License-Identifier: GPL-3.0-or-later
#include "hf/geometry/mannequin.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <set>
#include <utility>
#include <vector>

#include "hf/geometry/head_model.h"

namespace hf {
namespace {

constexpr double kCoordinateTolerance = 1e-9;  // metres
constexpr double kProportionTolerance = 0.012;  // metres

const TriangleMesh& mannequin() {
  static const TriangleMesh mesh = mannequinHead();
  return mesh;
}

Eigen::Vector3d centroid(const TriangleMesh& mesh, std::size_t f) {
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (const auto v : mesh.faces[f]) c += mesh.vertices[static_cast<std::size_t>(v)] / 3.0;
  return c;
}

/// The face whose centroid is nearest `p`.
std::size_t nearestFace(const TriangleMesh& mesh, const Eigen::Vector3d& p) {
  std::size_t best = 0;
  double bestDistance = std::numeric_limits<double>::infinity();
  for (std::size_t f = 0; f < mesh.faceCount(); ++f) {
    const double d = (centroid(mesh, f) - p).squaredNorm();
    if (d < bestDistance) {
      bestDistance = d;
      best = f;
    }
  }
  return best;
}

bool isScalp(const TriangleMesh& mesh, std::size_t f) {
  return mesh.groups[f] == mesh.groupIndex("scalp");
}

/// Largest |x| of the vertices with y in [yLow, yHigh].
double halfWidth(const TriangleMesh& mesh, double yLow, double yHigh) {
  double w = 0.0;
  for (const auto& v : mesh.vertices) {
    if (v.y() >= yLow && v.y() <= yHigh) w = std::max(w, std::abs(v.x()));
  }
  return w;
}

TEST(Mannequin, HasTheTriangleCountOfAnIcosphereOfLevelFive) {
  const TriangleMesh& mesh = mannequin();
  EXPECT_EQ(mesh.faceCount(), 20480u);
  EXPECT_EQ(mesh.vertexCount(), 10242u);
  EXPECT_GE(mesh.faceCount(), 10000u);
  EXPECT_LE(mesh.faceCount(), 30000u);
  EXPECT_EQ(mesh.groups.size(), mesh.faceCount());
}

TEST(Mannequin, SubdivisionLevelSetsTheResolution) {
  const TriangleMesh coarse = mannequinHead({.subdivisions = 3});
  EXPECT_EQ(coarse.faceCount(), 1280u);
  EXPECT_EQ(coarse.vertexCount(), 642u);
  EXPECT_GT(coarse.signedVolume(), 0.0);
}

TEST(Mannequin, IsClosedGenusZeroAndConsistentlyOriented) {
  const TriangleMesh& mesh = mannequin();
  // Every directed edge appears once and its twin once: each undirected edge has exactly two
  // faces that traverse it in opposite directions.
  std::map<std::pair<std::int32_t, std::int32_t>, int> directed;
  for (const auto& t : mesh.faces) {
    for (int k = 0; k < 3; ++k) ++directed[{t[k], t[(k + 1) % 3]}];
  }
  std::size_t badEdges = 0;
  for (const auto& [edge, count] : directed) {
    const auto twin = directed.find({edge.second, edge.first});
    if (count != 1 || twin == directed.end() || twin->second != 1) ++badEdges;
  }
  EXPECT_EQ(badEdges, 0u);
  const auto edges = static_cast<long long>(directed.size() / 2);
  const auto euler = static_cast<long long>(mesh.vertexCount()) - edges +
                     static_cast<long long>(mesh.faceCount());
  EXPECT_EQ(euler, 2);  // genus 0
}

TEST(Mannequin, EveryVertexIsUsedAndNoFaceIsDegenerate) {
  const TriangleMesh& mesh = mannequin();
  std::vector<bool> used(mesh.vertexCount(), false);
  double smallest = std::numeric_limits<double>::infinity();
  for (std::size_t f = 0; f < mesh.faceCount(); ++f) {
    for (const auto v : mesh.faces[f]) used[static_cast<std::size_t>(v)] = true;
    smallest = std::min(smallest, mesh.faceArea(f));
  }
  EXPECT_TRUE(std::all_of(used.begin(), used.end(), [](bool u) { return u; }));
  EXPECT_GT(smallest, 1e-7);  // m^2: no sliver collapses to a line
  for (const auto& v : mesh.vertices) EXPECT_TRUE(v.allFinite());
}

TEST(Mannequin, FacesPointOutwardWithAHeadSizedVolume) {
  const TriangleMesh& mesh = mannequin();
  const double volume = mesh.signedVolume();
  EXPECT_GT(volume, 0.0);
  // An adult head and a short neck: about 4 to 6 litres.
  EXPECT_GT(volume, 0.0035);
  EXPECT_LT(volume, 0.0065);
}

TEST(Mannequin, HasAdultProportionsInHeadSpace) {
  const TriangleMesh& mesh = mannequin();
  const Box3 box = mesh.bounds();
  EXPECT_NEAR(box.max.y(), 0.30, kProportionTolerance);  // crown
  EXPECT_NEAR(box.min.y(), 0.0, kCoordinateTolerance);   // flat neck cut
  EXPECT_NEAR(box.center().x(), 0.0, kCoordinateTolerance);

  // Skull breadth above the ears, about 15 cm.
  EXPECT_NEAR(2.0 * halfWidth(mesh, 0.20, 0.24), 0.15, kProportionTolerance);
  // Front to back, about 20 cm for the skull and a little more with the nose.
  EXPECT_NEAR(box.size().z(), 0.22, 2.0 * kProportionTolerance);

  // Chin to crown, about 23 cm: the chin is the lowest point of the face's midline.
  double chin = 1.0;
  for (const auto& v : mesh.vertices) {
    if (v.z() > 0.05 && std::abs(v.x()) < 0.01 && v.y() > 0.03) chin = std::min(chin, v.y());
  }
  EXPECT_NEAR(box.max.y() - chin, 0.23, kProportionTolerance);

  // The neck is narrower than the head.
  EXPECT_LT(2.0 * halfWidth(mesh, 0.02, 0.05), 0.115);
}

TEST(Mannequin, FacesTowardPlusZ) {
  const TriangleMesh& mesh = mannequin();
  // The nose tip is the front-most point, on the midline below the eyes.
  const auto tip = std::max_element(mesh.vertices.begin(), mesh.vertices.end(),
                                    [](const auto& a, const auto& b) { return a.z() < b.z(); });
  EXPECT_NEAR(tip->x(), 0.0, 0.005);
  EXPECT_GT(tip->y(), 0.13);
  EXPECT_LT(tip->y(), 0.18);
  EXPECT_GT(tip->z(), 0.10);
}

TEST(Mannequin, IsMirrorSymmetricInX) {
  const TriangleMesh& mesh = mannequin();
  const Box3 box = mesh.bounds();
  EXPECT_NEAR(box.min.x(), -box.max.x(), 1e-6);
  double left = 0.0;
  double right = 0.0;
  for (std::size_t f = 0; f < mesh.faceCount(); ++f) {
    (centroid(mesh, f).x() < 0.0 ? left : right) += mesh.faceArea(f);
  }
  EXPECT_NEAR(left, right, 0.01 * (left + right));
}

TEST(Mannequin, HasScalpAndSkinGroups) {
  const TriangleMesh& mesh = mannequin();
  const int scalp = mesh.groupIndex("scalp");
  const int skin = mesh.groupIndex("skin");
  ASSERT_GE(scalp, 0);
  ASSERT_GE(skin, 0);
  EXPECT_EQ(mesh.groupNames.size(), 2u);
  const auto scalpCount = std::count(mesh.groups.begin(), mesh.groups.end(), scalp);
  const auto skinCount = std::count(mesh.groups.begin(), mesh.groups.end(), skin);
  EXPECT_GT(scalpCount, 2000);
  EXPECT_GT(skinCount, scalpCount);
  EXPECT_EQ(static_cast<std::size_t>(scalpCount + skinCount), mesh.faceCount());
}

TEST(Mannequin, ScalpGroupIsTheHairlineRuleRegion) {
  const TriangleMesh& mesh = mannequin();
  const std::vector<std::int32_t> rule = scalpFacesByRule(mesh, HairlineRule{});
  std::vector<std::int32_t> group;
  for (std::size_t f = 0; f < mesh.faceCount(); ++f) {
    if (isScalp(mesh, f)) group.push_back(static_cast<std::int32_t>(f));
  }
  EXPECT_EQ(group, rule);
}

TEST(Mannequin, HairlineCoversCrownBackAndSidesButNotTheFace) {
  const TriangleMesh& mesh = mannequin();
  EXPECT_TRUE(isScalp(mesh, nearestFace(mesh, {0.0, 0.30, -0.01})));    // crown
  EXPECT_TRUE(isScalp(mesh, nearestFace(mesh, {0.0, 0.21, -0.11})));    // back of the head
  EXPECT_TRUE(isScalp(mesh, nearestFace(mesh, {0.075, 0.21, -0.01})));  // above the ear
  EXPECT_TRUE(isScalp(mesh, nearestFace(mesh, {0.0, 0.27, 0.08})));     // above the hairline
  EXPECT_FALSE(isScalp(mesh, nearestFace(mesh, {0.0, 0.22, 0.095})));   // forehead
  EXPECT_FALSE(isScalp(mesh, nearestFace(mesh, {0.0, 0.15, 0.12})));    // nose
  EXPECT_FALSE(isScalp(mesh, nearestFace(mesh, {0.085, 0.16, -0.01})));  // ear
  EXPECT_FALSE(isScalp(mesh, nearestFace(mesh, {0.0, 0.12, -0.08})));   // nape skin
  EXPECT_FALSE(isScalp(mesh, nearestFace(mesh, {0.0, 0.0, -0.02})));    // neck cut
  // No scalp below ear-top level.
  double lowest = 1.0;
  for (std::size_t f = 0; f < mesh.faceCount(); ++f) {
    if (isScalp(mesh, f)) lowest = std::min(lowest, centroid(mesh, f).y());
  }
  EXPECT_GT(lowest, 0.18);
}

TEST(Mannequin, IsDeterministic) {
  const TriangleMesh again = mannequinHead();
  const TriangleMesh& mesh = mannequin();
  // Bit-for-bit equality is the property under test, so exact comparison is intended.
  EXPECT_TRUE(again.vertices == mesh.vertices);
  EXPECT_EQ(again.faces, mesh.faces);
  EXPECT_EQ(again.groups, mesh.groups);
  EXPECT_EQ(again.groupNames, mesh.groupNames);
}

TEST(Mannequin, BuildsAHeadModelWithTheCentreInside) {
  const HeadModel head = HeadModel::withScalpGroupOrRule(mannequinHead());
  EXPECT_EQ(head.mesh().faceCount(), 20480u);
  EXPECT_TRUE(head.inside({0.0, 0.17, 0.0}));
  EXPECT_TRUE(head.inside({0.0, 0.05, -0.02}));  // in the neck
  EXPECT_FALSE(head.inside({0.0, 0.17, 0.2}));
  EXPECT_FALSE(head.inside({0.0, 0.35, 0.0}));
  EXPECT_GT(head.scalpCentroid().y(), 0.2);
}

}  // namespace
}  // namespace hf
