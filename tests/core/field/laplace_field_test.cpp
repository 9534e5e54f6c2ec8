// SPDX-License-Identifier: GPL-3.0-or-later
#include "hf/field/laplace_field.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "hf/exception.h"

#include "support/builders.h"

namespace hf {
namespace {

/// Constraints on two opposite x-slabs of a grid around a small sphere head: +x on one, +y on
/// the other, so the harmonic field between them is a real interpolation.
struct TwoSlabs {
  std::shared_ptr<const HeadModel> head = test::sphereHead(2);
  HeadSamples samples{head, Grid::covering(head->scalpBounds(), 0.02, 0.1)};
  ConstraintSet set;
  VectorField propagated;

  explicit TwoSlabs(Eigen::Vector3f far = {0.0f, 1.0f, 0.0f}) {
    set = test::slabConstraints(samples, {{0, Eigen::Vector3f::UnitX(), 0}, {samples.grid().dims[0] - 1, far, 1}});
    propagated = solveField(set, samples, FieldOptions{0.9});
  }
};

TEST(LaplaceField, IsHarmonicAtFreeNodes) {
  TwoSlabs s;
  const LaplaceField solved = solveLaplaceField(s.propagated, LaplaceOptions{1e-10, 5000});
  EXPECT_TRUE(solved.stats.converged);
  EXPECT_GT(solved.stats.unknowns, 1000);
  EXPECT_LE(solved.stats.residual, 1e-10);
  EXPECT_GT(solved.stats.iterations, 0);
  // The propagated field is far from harmonic; the solved one is harmonic to float precision.
  EXPECT_GT(harmonicResidual(s.propagated), 1e-2);
  EXPECT_LT(harmonicResidual(solved.field), 1e-5);
}

TEST(LaplaceField, KeepsConstraintsAndReach) {
  TwoSlabs s;
  const LaplaceField solved = solveLaplaceField(s.propagated);
  for (std::size_t c = 0; c < s.set.nodes.size(); ++c) {
    const auto node = static_cast<std::size_t>(s.set.nodes[c]);
    EXPECT_EQ(solved.field.vectors[node], s.set.vectors[c]) << "node " << node;
  }
  EXPECT_EQ(solved.field.hops, s.propagated.hops);
  EXPECT_EQ(solved.field.constrained, s.propagated.constrained);
  EXPECT_EQ(solved.field.curve, s.propagated.curve);
  for (std::size_t i = 0; i < solved.field.vectors.size(); ++i) {
    if (solved.field.hops[i] < 0) {
      EXPECT_EQ(solved.field.vectors[i], Eigen::Vector3f::Zero()) << "node " << i;
    }
    EXPECT_TRUE(solved.field.vectors[i].allFinite()) << "node " << i;
  }
}

TEST(LaplaceField, ConstantConstraintsGiveAConstantField) {
  TwoSlabs s(Eigen::Vector3f(1.0f, 0.0f, 0.0f));
  const LaplaceField solved = solveLaplaceField(s.propagated, LaplaceOptions{1e-10, 5000});
  for (std::size_t i = 0; i < solved.field.vectors.size(); ++i) {
    if (solved.field.hops[i] < 0) continue;
    EXPECT_NEAR((solved.field.vectors[i] - Eigen::Vector3f(1.0f, 0.0f, 0.0f)).norm(), 0.0, 1e-5) << "node " << i;
  }
  // Equation (1) instead decays by sigma per layer away from the slabs.
  const auto middle = static_cast<std::size_t>(s.set.grid.index(s.set.grid.dims[0] / 2, 0, 0));
  EXPECT_LT(s.propagated.vectors[middle].norm(), 0.9f);
}

TEST(LaplaceField, InterpolatesBetweenDifferentConstraints) {
  TwoSlabs s;
  const LaplaceField solved = solveLaplaceField(s.propagated, LaplaceOptions{1e-10, 5000});
  // Along the grid's bottom edge (far from the head) x falls and y rises monotonically.
  const Grid& g = s.set.grid;
  float lastX = 2.0f, lastY = -1.0f;
  for (int i = 0; i < g.dims[0]; ++i) {
    const Eigen::Vector3f v = solved.field.vectors[static_cast<std::size_t>(g.index(i, 0, 0))];
    EXPECT_LE(v.x(), lastX + 1e-6f) << "i " << i;
    EXPECT_GE(v.y(), lastY - 1e-6f) << "i " << i;
    EXPECT_GE(v.x(), -1e-6f);
    EXPECT_LE(v.y(), 1.0f + 1e-6f);
    lastX = v.x();
    lastY = v.y();
  }
}

TEST(LaplaceField, EveryPreconditionerGivesTheSameField) {
  TwoSlabs s;
  const LaplaceField multigrid = solveLaplaceField(s.propagated, LaplaceOptions{1e-9, 5000});
  for (const auto preconditioner : {LaplacePreconditioner::IncompleteCholesky, LaplacePreconditioner::Jacobi}) {
    const LaplaceField other = solveLaplaceField(s.propagated, LaplaceOptions{1e-9, 5000, preconditioner});
    EXPECT_TRUE(other.stats.converged);
    EXPECT_EQ(other.stats.unknowns, multigrid.stats.unknowns);
    float worst = 0.0f;
    for (std::size_t i = 0; i < other.field.vectors.size(); ++i) {
      worst = std::max(worst, (other.field.vectors[i] - multigrid.field.vectors[i]).norm());
    }
    EXPECT_LT(worst, 1e-5f) << "preconditioner " << static_cast<int>(preconditioner);
  }
  // The multigrid solve needs far fewer iterations than Jacobi's (x, y and z are solved together).
  const LaplaceField jacobi = solveLaplaceField(s.propagated, LaplaceOptions{1e-9, 5000, LaplacePreconditioner::Jacobi});
  EXPECT_LT(multigrid.stats.iterations * 3, jacobi.stats.iterations);
}

TEST(LaplaceField, CancelledDuringTheSolveThrows) {
  TwoSlabs s;
  // Cancels at the second progress report, which the multigrid solve makes from its iterations:
  // the next iteration throws.
  struct CancelOnProgress : ProgressSink {
    int reports = 0;
    void progress(double) override {
      if (++reports == 2) cancel();
    }
  } sink;
  EXPECT_THROW((void)solveLaplaceField(s.propagated, LaplaceOptions{1e-12, 5000}, &sink), Cancelled);
  EXPECT_EQ(sink.reports, 2);
}

TEST(LaplaceField, NoConstraintsSolvesNothing) {
  auto head = test::sphereHead(2);
  HeadSamples samples{head, Grid::covering(head->scalpBounds(), 0.04, 0.05)};
  ConstraintSet empty;
  empty.grid = samples.grid();
  const VectorField propagated = solveField(empty, samples, FieldOptions{0.9});
  const LaplaceField solved = solveLaplaceField(propagated);
  EXPECT_EQ(solved.stats.unknowns, 0);
  EXPECT_EQ(solved.field.vectors, propagated.vectors);
}

TEST(LaplaceField, CancelledSolveThrows) {
  TwoSlabs s;
  ProgressSink cancel;
  cancel.cancel();
  EXPECT_THROW((void)solveLaplaceField(s.propagated, {}, &cancel), Cancelled);
}

}  // namespace
}  // namespace hf
