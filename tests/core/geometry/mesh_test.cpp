// SPDX-License-Identifier: GPL-3.0-or-later
#include "hf/geometry/mesh.h"

#include <gtest/gtest.h>

#include <numbers>

#include "hf/exception.h"
#include "hf/geometry/grid.h"
#include "support/builders.h"

namespace hf {
namespace {

constexpr double kTol = 1e-9;

TEST(TriangleMesh, SphereVolumeAndAreaApproachAnalytic) {
  const TriangleMesh mesh = test::sphereMesh(1.0, Eigen::Vector3d::Zero(), 4);
  double area = 0.0;
  for (std::size_t f = 0; f < mesh.faceCount(); ++f) area += mesh.faceArea(f);
  EXPECT_NEAR(area, 4.0 * std::numbers::pi, 0.02 * 4.0 * std::numbers::pi);
  EXPECT_NEAR(mesh.signedVolume(), 4.0 / 3.0 * std::numbers::pi,
              0.02 * 4.0 / 3.0 * std::numbers::pi);
}

TEST(TriangleMesh, AppendMeshAddsAGroup) {
  TriangleMesh a = test::sphereMesh(1.0);
  const TriangleMesh b = test::sphereMesh(0.5, Eigen::Vector3d(3, 0, 0), 1);
  const std::size_t faces = a.faceCount();
  appendMesh(a, b, "scalp");
  EXPECT_EQ(a.faceCount(), faces + b.faceCount());
  EXPECT_EQ(a.groupIndex("scalp"), 1);
  EXPECT_EQ(a.groups.back(), 1);
  EXPECT_NEAR(a.bounds().max.x(), 3.5, kTol);
}

TEST(Grid, CoveringPadsAndCentresTheBox) {
  Box3 box;
  box.extend(Eigen::Vector3d(0, 0, 0));
  box.extend(Eigen::Vector3d(1, 0.5, 0.25));
  const Grid grid = Grid::covering(box, 0.1, 0.2);
  EXPECT_TRUE(grid.contains(Eigen::Vector3d(-0.19, -0.19, -0.19)));
  EXPECT_TRUE(grid.contains(Eigen::Vector3d(1.19, 0.69, 0.44)));
  EXPECT_EQ(grid.dims[0], 15);
  const auto ijk = grid.ijk(grid.index(3, 4, 5));
  EXPECT_EQ(ijk[0], 3);
  EXPECT_EQ(ijk[1], 4);
  EXPECT_EQ(ijk[2], 5);
}

TEST(Grid, LocateFindsTheCellAndFraction) {
  Box3 box;
  box.extend(Eigen::Vector3d(0, 0, 0));
  box.extend(Eigen::Vector3d(1, 1, 1));
  const Grid grid = Grid::covering(box, 0.25, 0.0);
  const auto at = grid.locate(grid.position(1, 2, 3) + Eigen::Vector3d(0.1, 0.2, 0.3) * grid.cell);
  ASSERT_TRUE(at.has_value());
  EXPECT_EQ(at->corner, (std::array<int, 3>{1, 2, 3}));
  EXPECT_NEAR(at->fraction.x(), 0.1, kTol);
  EXPECT_NEAR(at->fraction.z(), 0.3, kTol);
  // The far corner belongs to the last cell; beyond it there is no cell.
  const auto last = grid.locate(grid.extent());
  ASSERT_TRUE(last.has_value());
  EXPECT_EQ(last->corner[0], grid.dims[0] - 2);
  EXPECT_NEAR(last->fraction.x(), 1.0, kTol);
  EXPECT_FALSE(grid.locate(grid.extent() + Eigen::Vector3d(1e-6, 0, 0)).has_value());
  EXPECT_FALSE(grid.locate(grid.origin - Eigen::Vector3d(0, 1e-6, 0)).has_value());
}

TEST(Grid, AbsurdSizesAreRejected) {
  Box3 box;
  box.extend(Eigen::Vector3d(0, 0, 0));
  box.extend(Eigen::Vector3d(1, 1, 1));
  EXPECT_THROW(Grid::covering(box, 0.0, 0.1), InvalidInput);
  EXPECT_THROW(Grid::covering(box, 0.1, -1.0), InvalidInput);
  EXPECT_THROW(Grid::covering(box, 1e-5, 0.1), InvalidInput);
}

}  // namespace
}  // namespace hf
