// SPDX-License-Identifier: GPL-3.0-or-later
#include "hf/strands/growth.h"

#include <gtest/gtest.h>

#include <numbers>

#include "support/builders.h"

namespace hf {
namespace {

constexpr double kLengthTol = 1e-9;

TEST(Growth, ConstantFieldGrowsStraightStrandsOfEqualSegments) {
  const auto head = test::sphereHead();
  const HeadSamples samples(head, Grid::covering(head->scalpBounds(), 0.01, 0.15));
  const VectorField field = test::uniformField(samples, Eigen::Vector3f(0.0f, 1.0f, 0.0f));
  GrowOptions options;
  options.step = 0.004;
  options.maxNodes = 1000;
  const std::vector<Eigen::Vector3d> roots{{0.0, 0.3, 0.0}, {0.03, 0.295, 0.02}};
  const StrandSet strands = growMasters(field, samples, roots, {0, 1}, options);
  ASSERT_EQ(strands.strandCount(), 2u);
  for (std::size_t s = 0; s < 2; ++s) {
    EXPECT_EQ(strands.stop[s], StopReason::LeftGrid);
    const Eigen::Vector3d* p = strands.begin(s);
    EXPECT_EQ(p[0], roots[s]);
    for (std::size_t k = 1; k < strands.size(s); ++k) {
      EXPECT_NEAR((p[k] - p[k - 1]).norm(), options.step, kLengthTol);
      EXPECT_NEAR(p[k].x(), roots[s].x(), 1e-9);
      EXPECT_NEAR(p[k].z(), roots[s].z(), 1e-9);
    }
  }
}

TEST(Growth, InwardFieldSlidesOverTheScalpAndNeverEntersIt) {
  const auto head = test::sphereHead();
  const HeadSamples samples(head, Grid::covering(head->scalpBounds(), 0.008, 0.12));
  // Gravity: straight down, so hair on the crown is pressed onto the head.
  const VectorField field = test::uniformField(samples, Eigen::Vector3f(0.0f, -1.0f, 0.0f));
  GrowOptions options;
  options.maxNodes = 80;
  std::vector<Eigen::Vector3d> roots;
  std::vector<std::int32_t> ids;
  for (int i = 0; i < 12; ++i) {
    const double a = 2.0 * std::numbers::pi * i / 12.0;
    roots.push_back(head->closestScalpPoint(Eigen::Vector3d(0.05 * std::cos(a), 0.4, 0.05 * std::sin(a))).point);
    ids.push_back(i);
  }
  const StrandSet strands = growMasters(field, samples, roots, ids, options);
  for (std::size_t s = 0; s < strands.strandCount(); ++s) {
    EXPECT_GT(strands.size(s), 10u) << "strand " << s << " stopped: " << stopReasonName(strands.stop[s]);
    for (std::size_t k = 1; k < strands.size(s); ++k) {
      EXPECT_FALSE(head->inside(strands.begin(s)[k])) << "strand " << s << " node " << k;
      EXPECT_NEAR((strands.begin(s)[k] - strands.begin(s)[k - 1]).norm(), options.step, kLengthTol);
    }
    // It went down past the equator, around the sphere.
    EXPECT_LT(strands.begin(s)[strands.size(s) - 1].y(), 0.2);
  }
}

TEST(Growth, WeakFieldAndMaxNodesStop) {
  const auto head = test::sphereHead();
  const HeadSamples samples(head, Grid::covering(head->scalpBounds(), 0.01, 0.1));
  const VectorField weak = test::uniformField(samples, Eigen::Vector3f(0.0f, 0.01f, 0.0f));
  GrowOptions options;
  const std::vector<Eigen::Vector3d> roots{{0.0, 0.3, 0.0}};
  EXPECT_EQ(growMasters(weak, samples, roots, {0}, options).stop[0], StopReason::WeakField);
  EXPECT_EQ(growMasters(weak, samples, roots, {0}, options).size(0), 1u);
  const VectorField strong = test::uniformField(samples, Eigen::Vector3f(1.0f, 0.0f, 0.0f));
  options.maxNodes = 5;
  const StrandSet s = growMasters(strong, samples, roots, {0}, options);
  EXPECT_EQ(s.stop[0], StopReason::MaxNodes);
  EXPECT_EQ(s.size(0), 5u);
}

}  // namespace
}  // namespace hf
