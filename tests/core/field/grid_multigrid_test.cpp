// SPDX-License-Identifier: GPL-3.0-or-later
#include "field/grid_multigrid.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

namespace hf::detail {
namespace {

/// A 33 x 20 x 17 grid with a spherical hole (Out), a fixed plane at i = 0 and, with
/// `thinPlane`, a fixed plane one node thin at i = 21 (odd: injection alone would drop it).
GridMultigrid holedBox(bool thinPlane = false) {
  const std::array<int, 3> dims{33, 20, 17};
  std::vector<NodeRole> roles;
  for (int k = 0; k < dims[2]; ++k) {
    for (int j = 0; j < dims[1]; ++j) {
      for (int i = 0; i < dims[0]; ++i) {
        const double d2 = (i - 16.0) * (i - 16.0) + (j - 10.0) * (j - 10.0) + (k - 8.0) * (k - 8.0);
        const bool fixed = i == 0 || (thinPlane && i == 21);
        roles.push_back(d2 < 25.0 ? NodeRole::Out : fixed ? NodeRole::Fixed : NodeRole::Free);
      }
    }
  }
  return GridMultigrid(dims, std::move(roles));
}

Eigen::VectorXd randomVector(Eigen::Index n, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal;
  Eigen::VectorXd v(n);
  for (Eigen::Index i = 0; i < n; ++i) v[i] = normal(rng);
  return v;
}

TEST(GridMultigrid, CoarsensToADirectSolve) {
  const GridMultigrid mg = holedBox();
  ASSERT_GE(mg.levelCount(), 2);
  EXPECT_EQ(mg.level(1).dims, (std::array<int, 3>{17, 10, 9}));
  EXPECT_LE(mg.level(mg.levelCount() - 1).freeNodes.size(), 1500u);
  for (int l = 0; l < mg.levelCount(); ++l) {
    const MultigridLevel& level = mg.level(l);
    for (std::size_t q = 0; q < level.freeNodes.size(); ++q) EXPECT_GT(level.degree[q], 0) << "level " << l;
    // The two colours hold every free node once, each with its own stencil.
    EXPECT_EQ(level.colours[0].nodes.size() + level.colours[1].nodes.size(), level.freeNodes.size()) << "level " << l;
    for (std::size_t c = 0; c < 2; ++c) {
      for (std::size_t q = 0; q < level.colours[c].nodes.size(); ++q) {
        const auto at = std::lower_bound(level.freeNodes.begin(), level.freeNodes.end(), level.colours[c].nodes[q]);
        ASSERT_NE(at, level.freeNodes.end());
        const auto p = static_cast<std::size_t>(at - level.freeNodes.begin());
        const std::array<int, 3>& ijk = level.freeIjk[p];
        EXPECT_EQ(static_cast<std::size_t>((ijk[0] + ijk[1] + ijk[2]) & 1), c);
        EXPECT_EQ(level.colours[c].degree[q], level.degree[p]);
        EXPECT_EQ(level.colours[c].freeMask[q], level.freeMask[p]);
      }
    }
  }
}

// A coarse node takes the role of the fine node under it (2C), or is fixed because a fixed fine
// node beside 2C has no other fixed coarse node, so constraints stay thin on coarse levels but are
// never lost; prolongation interpolates the coarse nodes that are not Out with weights summing
// to one, beside the hole and on the last layer of the even side too.
TEST(GridMultigrid, CoarseNodesTakeTheFineRoleAndProlongationKeepsItsWeight) {
  const GridMultigrid mg = holedBox();
  for (int l = 1; l < mg.levelCount(); ++l) {
    const MultigridLevel& fine = mg.level(l - 1);
    const MultigridLevel& coarse = mg.level(l);
    for (int k = 0; k < coarse.dims[2]; ++k) {
      for (int j = 0; j < coarse.dims[1]; ++j) {
        for (int i = 0; i < coarse.dims[0]; ++i) {
          const auto C = static_cast<std::size_t>(i + coarse.dims[0] * (j + coarse.dims[1] * k));
          const auto F = static_cast<std::size_t>(2 * i + fine.dims[0] * (2 * j + fine.dims[1] * 2 * k));
          const bool isolated = fine.role[F] == NodeRole::Free && coarse.role[C] == NodeRole::Out;
          const bool keepsAConstraint = fine.role[F] == NodeRole::Free && coarse.role[C] == NodeRole::Fixed;
          if (!isolated && !keepsAConstraint) {
            EXPECT_EQ(coarse.role[C], fine.role[F]) << "level " << l << " node " << C;
          }
        }
      }
    }
    ASSERT_EQ(fine.prolongation.size(), fine.freeNodes.size());
    for (std::size_t q = 0; q < fine.freeNodes.size(); ++q) {
      const std::array<int, 3>& ijk = fine.freeIjk[q];
      double sum = 0.0;
      for (int ck = ijk[2] / 2; ck <= std::min(ijk[2] / 2 + ijk[2] % 2, coarse.dims[2] - 1); ++ck) {
        for (int cj = ijk[1] / 2; cj <= std::min(ijk[1] / 2 + ijk[1] % 2, coarse.dims[1] - 1); ++cj) {
          for (int ci = ijk[0] / 2; ci <= std::min(ijk[0] / 2 + ijk[0] % 2, coarse.dims[0] - 1); ++ci) {
            const auto C = static_cast<std::size_t>(ci + coarse.dims[0] * (cj + coarse.dims[1] * ck));
            if (coarse.role[C] != NodeRole::Out) {
              sum += (ijk[0] % 2 ? 0.5 : 1.0) * (ijk[1] % 2 ? 0.5 : 1.0) * (ijk[2] % 2 ? 0.5 : 1.0);
            }
          }
        }
      }
      if (sum > 0.0) {
        EXPECT_NEAR(fine.prolongation[q] * sum, 1.0, 1e-12) << "level " << l - 1 << " node " << q;
      }
    }
  }
  EXPECT_TRUE(mg.level(mg.levelCount() - 1).prolongation.empty());
}

// A constraint one node thin at an odd position survives coarsening: every level keeps fixed
// nodes at its place (on both sides of it on level 1).
TEST(GridMultigrid, ThinConstraintsKeepAFixedTraceOnEveryLevel) {
  const GridMultigrid mg = holedBox(true);
  double at = 21.0;
  for (int l = 1; l < mg.levelCount(); ++l) {
    at /= 2.0;
    const MultigridLevel& level = mg.level(l);
    int fixedNearPlane = 0;
    for (int k = 0; k < level.dims[2]; ++k) {
      for (int j = 0; j < level.dims[1]; ++j) {
        for (int i = 0; i < level.dims[0]; ++i) {
          const auto C = static_cast<std::size_t>(i + level.dims[0] * (j + level.dims[1] * k));
          if (level.role[C] == NodeRole::Fixed && std::abs(i - at) < 1.0) ++fixedNearPlane;
        }
      }
    }
    EXPECT_GT(fixedNearPlane, 0) << "level " << l;
  }
  EXPECT_GE(mg.levelCount(), 2);
}

// Conjugate gradient needs a symmetric positive definite preconditioner.
TEST(GridMultigrid, CycleIsSymmetricAndPositive) {
  const GridMultigrid mg = holedBox();
  const auto n = 3 * static_cast<Eigen::Index>(mg.level(0).freeNodes.size());  // x, y, z interleaved
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const Eigen::VectorXd x = randomVector(n, seed), y = randomVector(n, seed + 100);
    const Eigen::VectorXd mx = mg.apply(x), my = mg.apply(y);
    EXPECT_NEAR(x.dot(my), y.dot(mx), 1e-9 * std::abs(x.dot(my)) + 1e-9) << "seed " << seed;
    EXPECT_GT(x.dot(mx), 0.0) << "seed " << seed;
  }
}

}  // namespace
}  // namespace hf::detail
