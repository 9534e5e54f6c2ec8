// SPDX-License-Identifier: GPL-3.0-or-later
#include "hf/strands/curl.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <string>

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


/// A helix of radius A and pitch `period` (or, `planar`, a sine of amplitude A) around an axis
/// that is straight, or bent along an arc of radius `bend` (0: straight), sampled every `step`.
std::vector<Eigen::Vector3d> waveAround(double A, double period, double length, double step, bool planar,
                                        double bend = 0.0) {
  std::vector<Eigen::Vector3d> out;
  for (double s = 0.0; s <= length + 1e-12; s += step) {
    Eigen::Vector3d c(0.0, -s, 0.0), t(0.0, -1.0, 0.0), n(1.0, 0.0, 0.0);
    if (bend > 0.0) {
      const double a = s / bend;
      c = Eigen::Vector3d(bend * (1.0 - std::cos(a)), -bend * std::sin(a), 0.0);
      t = Eigen::Vector3d(std::sin(a), -std::cos(a), 0.0);
      n = Eigen::Vector3d(std::cos(a), std::sin(a), 0.0);
    }
    const Eigen::Vector3d b = t.cross(n);
    const double phase = 2.0 * std::numbers::pi * s / period;
    out.push_back(c + A * std::sin(phase) * n + (planar ? 0.0 : A * std::cos(phase)) * b);
  }
  return out;
}

TEST(Curl, MeasureFindsAmplitudeAndPeriodOfHelicesAndPlanarWaves) {
  for (const bool planar : {false, true}) {
    for (const double bend : {0.0, 0.08}) {
      SCOPED_TRACE(std::string(planar ? "planar" : "helix") + (bend > 0.0 ? ", bent" : ", straight"));
      const auto wave = waveAround(0.006, 0.04, 0.2, 0.004, planar, bend);
      const CurlMeasurement m = measureCurl(wave, 0.04);
      ASSERT_TRUE(m.measured);
      EXPECT_NEAR(m.amplitude, 0.006, 0.03 * 0.006);
      EXPECT_NEAR(m.frequency, 25.0, 0.03 * 25.0);
      EXPECT_GE(m.halfPeriods, 4);
    }
  }
}

// A helix much longer than its axis (2 pi P A = 1.4: 1.74 times): the window of strand arc
// length that covers one turn is found only after several rounds, and three rounds left part of
// the helix in the axis (doubled by twicing), so a perfect helix measured 11 % short at any
// sampling, and every realised curl of that shape seemed short.
TEST(Curl, MeasureIsExactOnAHelixMuchLongerThanItsAxis) {
  const double A = 0.0086, P = 26.3;
  for (const double perPeriod : {8.0, 10.0, 32.0, 100.0}) {
    SCOPED_TRACE(testing::Message() << perPeriod << " nodes a period");
    const double step = 1.0 / (P * perPeriod);
    std::vector<Eigen::Vector3d> line;
    for (int k = 0; k * step <= 0.3; ++k) line.emplace_back(0.0, -step * k, 0.0);
    const CurlMeasurement m = measureCurl(curlStrand(line, CurlParams{A, P}, Eigen::Vector3d(0.0, 1.0, 1.0)), 1.0 / P);
    ASSERT_TRUE(m.measured);
    EXPECT_NEAR(m.amplitude, A, 0.005 * A);
    EXPECT_NEAR(m.frequency, P, 0.005 * P);
  }
}

TEST(Curl, MeasureRefusesStraightAndShortStrands) {
  std::vector<Eigen::Vector3d> line;
  for (int k = 0; k < 50; ++k) line.emplace_back(0.0, -0.004 * k, 0.0);
  EXPECT_FALSE(measureCurl(line, 0.04).measured) << "a straight strand has no waves";
  EXPECT_FALSE(measureCurl(waveAround(0.006, 0.04, 0.05, 0.004, false), 0.04).measured) << "shorter than two periods";
  EXPECT_FALSE(measureCurl(line, 0.0).measured);
}

TEST(Curl, CurledStrandMeasuresItsParameters) {
  // curlStrand's helix, measured: A and P as given.
  std::vector<Eigen::Vector3d> strand;
  for (int k = 0; k < 100; ++k) strand.emplace_back(0.1, 0.3 - 0.002 * k, 0.0);
  const CurlParams params{0.006, 25.0};
  const CurlMeasurement m = measureCurl(curlStrand(strand, params, Eigen::Vector3d(0.0, 0.25, 0.0)), 0.04);
  ASSERT_TRUE(m.measured);
  EXPECT_NEAR(m.amplitude, params.amplitude, 0.02 * params.amplitude);
  EXPECT_NEAR(m.frequency, params.frequency, 0.02 * params.frequency);
}

TEST(Curl, ResampleForCurlGivesEveryPeriodEightSegments) {
  std::vector<Eigen::Vector3d> strand;
  for (int k = 0; k < 21; ++k) strand.emplace_back(0.0, -0.005 * k, 0.0);  // 10 cm at 5 mm
  EXPECT_EQ(resampleForCurl(strand, 20.0), strand) << "a 50 mm period already has 10 segments";
  const auto fine = resampleForCurl(strand, 66.7);  // a 15 mm period: 3 segments before
  ASSERT_GT(fine.size(), strand.size());
  EXPECT_EQ(fine.front(), strand.front());
  EXPECT_NEAR((fine.back() - strand.back()).norm(), 0.0, 1e-12);
  for (std::size_t k = 1; k < fine.size(); ++k) EXPECT_LE((fine[k] - fine[k - 1]).norm(), 1.0 / (8.0 * 66.7) + 1e-9);
  EXPECT_LE(resampleForCurl(strand, 1e6, 100).size(), 100u) << "at most maxNodes";
}

}  // namespace
}  // namespace hf
