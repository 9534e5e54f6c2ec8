// SPDX-License-Identifier: GPL-3.0-or-later
#include "hf/strands/curl.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

namespace hf {
namespace {

TEST(Curl, OffsetsHaveTheStrokesPeriodAndAmplitude) {
  std::vector<Eigen::Vector3d> strand;
  for (int k = 0; k < 200; ++k) strand.emplace_back(0.1, 0.3 - 0.002 * k, 0.0);  // hanging down
  const CurlParams params{0.006, 25.0};  // A = 6 mm, period 40 mm
  const Eigen::Vector3d up(0.0, 0.25, 0.0);
  const auto curled = curlStrand(strand, params, up);
  ASSERT_EQ(curled.size(), strand.size());
  EXPECT_EQ(curled[0], strand[0]);
  // Displacement along the node frame's x axis is A sin(2 pi P t).
  std::vector<double> along;
  double maxAbs = 0.0;
  for (std::size_t k = 1; k + 1 < strand.size(); ++k) {
    const Eigen::Vector3d z = (strand[k + 1] - strand[k]).normalized();
    const Eigen::Vector3d x = (up - strand[k]).cross(z).normalized();
    const double d = (curled[k] - strand[k]).dot(x);
    along.push_back(d);
    maxAbs = std::max(maxAbs, std::abs(d));
  }
  EXPECT_NEAR(maxAbs, params.amplitude, 0.02 * params.amplitude);
  // Zero crossings are half a period (1 / 2P) apart.
  std::vector<double> crossings;
  for (std::size_t i = 1; i < along.size(); ++i) {
    if ((along[i - 1] < 0.0) != (along[i] < 0.0)) {
      crossings.push_back(0.002 * (static_cast<double>(i) + along[i - 1] / (along[i - 1] - along[i])));
    }
  }
  ASSERT_GE(crossings.size(), 4u);
  const double half = (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
  EXPECT_NEAR(half, 0.5 / params.frequency, 0.01 / params.frequency);
  // Lateral distance stays within the helix of radius A around an axis offset by A.
  for (std::size_t k = 0; k < strand.size(); ++k) EXPECT_LE((curled[k] - strand[k]).norm(), 2.0 * params.amplitude + 1e-9);
}

TEST(Curl, ZeroAmplitudeLeavesTheStrand) {
  const std::vector<Eigen::Vector3d> strand{{0, 0, 0}, {0, -0.01, 0}, {0, -0.02, 0}};
  EXPECT_EQ(curlStrand(strand, CurlParams{0.0, 10.0}, Eigen::Vector3d(0, 1, 0)), strand);
}

TEST(Curl, NonFiniteZeroLengthSegmentsKeepTheStrandFinite) {
  // A tiny growth.step made nodes coincide: the frame's z of a zero segment was NaN.
  const std::vector<Eigen::Vector3d> strand{{0, 0, 0}, {0, 0, 0}, {0, 0, 0}, {0, -0.01, 0}, {0, -0.01, 0}, {0, -0.02, 0}};
  const auto curled = curlStrand(strand, CurlParams{0.005, 20.0}, Eigen::Vector3d(0.0, 0.25, 0.0));
  ASSERT_EQ(curled.size(), strand.size());
  for (const auto& p : curled) EXPECT_TRUE(p.allFinite());
  EXPECT_EQ(curled[1], strand[1]) << "nothing to curl about before the first segment";
  const std::vector<Eigen::Vector3d> still(5, Eigen::Vector3d(0.1, 0.2, 0.3));
  EXPECT_EQ(curlStrand(still, CurlParams{0.005, 20.0}, Eigen::Vector3d::Zero()), still);
}

}  // namespace
}  // namespace hf
