// SPDX-License-Identifier: GPL-3.0-or-later
#include "hf/field/fill_layers.h"

#include <gtest/gtest.h>

#include <cmath>

#include "support/builders.h"

namespace hf {
namespace {

/// A grid around a small sphere head with one x-slab constrained to `v`, filled with σ = 0.9.
struct Slab {
  std::shared_ptr<const HeadModel> head = test::sphereHead(2);
  HeadSamples samples{head, Grid::covering(head->scalpBounds(), 0.02, 0.1)};
  ConstraintSet set;
  VectorField field;

  explicit Slab(Eigen::Vector3f v = {1.0f, 0.0f, 0.0f}, double sigma = 0.9) {
    set = test::slabConstraints(samples, {{0, v, 0}});
    field = solveField(set, samples, FieldOptions{sigma});
  }
};

TEST(FillLayers, CountEveryReachedNodeOnceAndDecayBySigma) {
  Slab s;
  const std::vector<FillLayer> layers = fillLayers(s.field);
  ASSERT_GT(layers.size(), 10u);
  EXPECT_EQ(layers[0].nodes, static_cast<std::int64_t>(s.set.nodes.size()));
  std::int64_t total = 0, reached = 0;
  for (const FillLayer& layer : layers) {
    EXPECT_GT(layer.nodes, 0);
    total += layer.nodes;
  }
  for (const std::int32_t h : s.field.hops) reached += h >= 0;
  EXPECT_EQ(total, reached);
  // Constant constraints: every node of layer k is σ^k long (equation (1)).
  for (std::size_t k = 0; k < layers.size(); ++k) {
    EXPECT_NEAR(layers[k].meanMagnitude, std::pow(0.9, static_cast<double>(k)), 1e-4) << "layer " << k;
    EXPECT_NEAR(layers[k].minMagnitude, layers[k].maxMagnitude, 1e-4) << "layer " << k;
  }
}

TEST(FillLayers, FieldAfterLayerIsTheFillStoppedThere) {
  Slab s(Eigen::Vector3f(0.6f, 0.8f, 0.0f), 0.95);
  const Grid& g = s.field.grid;
  const std::int32_t k = 5;
  const VectorField partial = fieldAfterLayer(s.field, k);
  for (std::size_t i = 0; i < partial.hops.size(); ++i) {
    if (s.field.hops[i] >= 0 && s.field.hops[i] <= k) {
      EXPECT_EQ(partial.hops[i], s.field.hops[i]);
      EXPECT_EQ(partial.vectors[i], s.field.vectors[i]);
    } else if (s.field.hops[i] > k) {
      EXPECT_EQ(partial.hops[i], VectorField::kUnreached);
      EXPECT_EQ(partial.vectors[i], Eigen::Vector3f::Zero());
    } else {
      EXPECT_EQ(partial.hops[i], s.field.hops[i]);  // blocked and unreached stay so
    }
  }
  // Layer k + 1 of the full fill is equation (1) applied to the partial field: σ times the mean
  // of its 6-neighbours that the partial field has set.
  int checked = 0;
  for (std::int64_t n = 0; n < g.nodeCount(); ++n) {
    if (s.field.hops[static_cast<std::size_t>(n)] != k + 1) continue;
    const auto ijk = g.ijk(n);
    Eigen::Vector3f sum = Eigen::Vector3f::Zero();
    int count = 0;
    for (int axis = 0; axis < 3; ++axis) {
      for (const int step : {-1, 1}) {
        auto at = ijk;
        at[static_cast<std::size_t>(axis)] += step;
        if (at[static_cast<std::size_t>(axis)] < 0 || at[static_cast<std::size_t>(axis)] >= g.dims[static_cast<std::size_t>(axis)]) continue;
        const auto m = static_cast<std::size_t>(g.index(at[0], at[1], at[2]));
        if (partial.hops[m] < 0) continue;
        sum += partial.vectors[m];
        ++count;
      }
    }
    ASSERT_GT(count, 0);
    EXPECT_LT((0.95f * sum / static_cast<float>(count) - s.field.vectors[static_cast<std::size_t>(n)]).norm(), 1e-6f);
    ++checked;
  }
  EXPECT_GT(checked, 100);
}

TEST(FillLayers, BeyondTheLastLayerAndBeforeTheFirst) {
  Slab s;
  const auto last = static_cast<std::int32_t>(fillLayers(s.field).size()) - 1;
  const VectorField all = fieldAfterLayer(s.field, last);
  EXPECT_EQ(all.vectors, s.field.vectors);
  EXPECT_EQ(all.hops, s.field.hops);
  const VectorField none = fieldAfterLayer(s.field, -1);
  for (std::size_t i = 0; i < none.hops.size(); ++i) {
    EXPECT_LT(none.hops[i], 0);
    EXPECT_EQ(none.vectors[i], Eigen::Vector3f::Zero());
  }
  EXPECT_TRUE(fillLayers(none).empty());
}

}  // namespace
}  // namespace hf
