// SPDX-License-Identifier: GPL-3.0-or-later
#include "field/grid_multigrid.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

namespace hf::detail {
namespace {

/// A 33 x 20 x 17 grid with a spherical hole (Out) and a fixed plane at i = 0.
GridMultigrid holedBox() {
  const std::array<int, 3> dims{33, 20, 17};
  std::vector<NodeRole> roles;
  for (int k = 0; k < dims[2]; ++k) {
    for (int j = 0; j < dims[1]; ++j) {
      for (int i = 0; i < dims[0]; ++i) {
        const double d2 = (i - 16.0) * (i - 16.0) + (j - 10.0) * (j - 10.0) + (k - 8.0) * (k - 8.0);
        roles.push_back(d2 < 25.0 ? NodeRole::Out : i == 0 ? NodeRole::Fixed : NodeRole::Free);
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
