// SPDX-License-Identifier: GPL-3.0-or-later
#include "hf/field/vector_field.h"

#include <gtest/gtest.h>

#include "support/builders.h"

namespace hf {
namespace {

constexpr double kTol = 1e-5;

/// A head far away from the grid's interest: nothing is blocked near the constraints.
struct FreeSpace {
  std::shared_ptr<const HeadModel> head = test::sphereHead(2);
  HeadSamples samples{head, Grid::covering(head->scalpBounds(), 0.02, 0.2)};
};

TEST(VectorField, ConstantConstraintsGiveConstantDirections) {
  FreeSpace s;
  ConstraintSet set;
  set.grid = s.samples.grid();
  // Constrain every unblocked node of one x-slab to +x.
  for (std::int64_t i = 0; i < set.grid.nodeCount(); ++i) {
    if (set.grid.ijk(i)[0] == 0 && !s.samples.blocked(i)) {
      set.nodes.push_back(i);
      set.vectors.emplace_back(1.0f, 0.0f, 0.0f);
      set.curves.push_back(0);
    }
  }
  const VectorField field = solveField(set, s.samples, FieldOptions{0.9});
  for (std::int64_t i = 0; i < set.grid.nodeCount(); ++i) {
    const auto idx = static_cast<std::size_t>(i);
    if (field.hops[idx] < 0) continue;
    const Eigen::Vector3f v = field.vectors[idx];
    EXPECT_NEAR(v.normalized().x(), 1.0, kTol);
    // Layer by layer, each hop multiplies by sigma.
    EXPECT_NEAR(v.norm(), std::pow(0.9, field.hops[idx]), 1e-4) << "hop " << field.hops[idx];
  }
}

TEST(VectorField, HopsAreSixConnectedDistancesAndBlockedStaysEmpty) {
  FreeSpace s;
  ConstraintSet set;
  set.grid = s.samples.grid();
  const std::int64_t corner = set.grid.index(0, 0, 0);
  set.nodes = {corner};
  set.vectors = {Eigen::Vector3f(0, 1, 0)};
  set.curves = {3};
  const VectorField field = solveField(set, s.samples, FieldOptions{1.0});
  EXPECT_EQ(field.curve[static_cast<std::size_t>(corner)], 3);
  EXPECT_EQ(field.constrained[static_cast<std::size_t>(corner)], 1);
  EXPECT_EQ(field.hops[static_cast<std::size_t>(set.grid.index(2, 3, 1))], 6);
  for (std::int64_t i = 0; i < set.grid.nodeCount(); ++i) {
    if (s.samples.blocked(i)) {
      EXPECT_EQ(field.hops[static_cast<std::size_t>(i)], VectorField::kBlocked);
      EXPECT_EQ(field.vectors[static_cast<std::size_t>(i)].norm(), 0.0f);
    }
  }
}

TEST(VectorField, SamplingInterpolatesAndHitsNodesExactly) {
  FreeSpace s;
  ConstraintSet set;
  set.grid = s.samples.grid();
  for (std::int64_t i = 0; i < set.grid.nodeCount(); ++i) {
    if (!s.samples.blocked(i)) {
      set.nodes.push_back(i);
      set.vectors.push_back(Eigen::Vector3f(static_cast<float>(set.grid.ijk(i)[0]), 0.0f, 0.0f));
      set.curves.push_back(0);
    }
  }
  const VectorField field = solveField(set, s.samples, FieldOptions{1.0});
  const Eigen::Vector3d node = set.grid.position(1, 1, 1);
  EXPECT_NEAR(field.sample(node, Sampling::InverseDistance).x(), 1.0, kTol);
  EXPECT_NEAR(field.sample(node, Sampling::Trilinear).x(), 1.0, kTol);
  // Trilinear reproduces a linear field; inverse distance stays between the corner values.
  const Eigen::Vector3d mid = set.grid.position(1, 1, 1) + Eigen::Vector3d(0.25, 0.5, 0.5) * set.grid.cell;
  EXPECT_NEAR(field.sample(mid, Sampling::Trilinear).x(), 1.25, kTol);
  const double idw = field.sample(mid, Sampling::InverseDistance).x();
  EXPECT_GT(idw, 1.0);
  EXPECT_LT(idw, 2.0);
  EXPECT_EQ(field.sample(set.grid.origin - Eigen::Vector3d::Ones(), Sampling::Trilinear).norm(), 0.0);
}

}  // namespace
}  // namespace hf

namespace hf {
namespace {

TEST(VectorField, ProbeReportsTheNearestNodesProvenance) {
  FreeSpace s;
  ConstraintSet set;
  set.grid = s.samples.grid();
  const std::int64_t node = set.grid.index(1, 2, 3);
  set.nodes = {node};
  set.vectors = {Eigen::Vector3f(0, 0, 2)};
  set.curves = {4};
  const VectorField field = solveField(set, s.samples, FieldOptions{0.5});
  const Eigen::Vector3d nearNode = set.grid.position(1, 2, 3) + Eigen::Vector3d(0.2, -0.1, 0.3) * set.grid.cell;
  const FieldProbe probe = probeField(field, nearNode, Sampling::Trilinear);
  ASSERT_TRUE(probe.insideGrid);
  EXPECT_EQ(probe.node, node);
  EXPECT_TRUE(probe.constrained);
  EXPECT_EQ(probe.curve, 4);
  EXPECT_EQ(probe.hops, 0);
  EXPECT_NEAR(probe.nodeVector.z(), 2.0, kTol);
  EXPECT_NEAR((probe.vector - field.sample(nearNode, Sampling::Trilinear)).norm(), 0.0, kTol);
  const FieldProbe neighbour = probeField(field, set.grid.position(2, 2, 3), Sampling::Trilinear);
  EXPECT_FALSE(neighbour.constrained);
  EXPECT_EQ(neighbour.hops, 1);
  EXPECT_NEAR(neighbour.nodeVector.z(), 1.0, kTol);  // sigma * mean of the one set neighbour
  EXPECT_FALSE(probeField(field, set.grid.origin - Eigen::Vector3d::Ones(), Sampling::Trilinear).insideGrid);
}

}  // namespace
}  // namespace hf
