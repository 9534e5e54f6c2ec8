// SPDX-License-Identifier: GPL-3.0-or-later
#include "hf/constraints/curve_geometry.h"

#include <gtest/gtest.h>

#include "support/builders.h"

namespace hf {
namespace {

constexpr double kPixelTol = 1e-6;

Camera frontCamera() {
  Camera c;
  c.position = Eigen::Vector3d(0.0, 0.25, 0.8);
  c.focalPoint = Eigen::Vector3d(0.0, 0.25, 0.0);
  c.viewUp = Eigen::Vector3d::UnitY();
  c.viewAngle = 30.0;
  c.width = 800;
  c.height = 600;
  return c;
}

TEST(CurveGeometry, PixelRayAndProjectionAreInverse) {
  const Camera cam = frontCamera();
  for (const Eigen::Vector2d& px : {Eigen::Vector2d(400, 300), Eigen::Vector2d(10, 590), Eigen::Vector2d(777, 3)}) {
    const auto [o, d] = pixelRay(cam, px);
    EXPECT_NEAR(d.norm(), 1.0, 1e-12);
    const Eigen::Vector2d back = projectToPixel(cam, o + 0.7 * d);
    EXPECT_NEAR(back.x(), px.x(), kPixelTol);
    EXPECT_NEAR(back.y(), px.y(), kPixelTol);
  }
  // The centre pixel looks along the view direction; v grows downward.
  EXPECT_NEAR(pixelRay(cam, {400, 300}).second.z(), -1.0, 1e-12);
  EXPECT_GT(pixelRay(cam, {400, 100}).second.y(), 0.0);
}

TEST(CurveGeometry, StrokeStartsOnScalpAndKeepsItsDepth) {
  const auto head = test::sphereHead();
  const Camera cam = frontCamera();
  Stroke stroke{cam, {}};
  // Start on the top of the sphere (y ~ 0.28 seen from the front), draw down the side.
  const Eigen::Vector2d start = projectToPixel(cam, Eigen::Vector3d(0.03, 0.285, 0.05));
  for (int i = 0; i < 20; ++i) stroke.points.push_back(start + Eigen::Vector2d(4.0 * i, 10.0 * i));
  const auto points = unprojectStroke(stroke, *head);
  ASSERT_TRUE(points.has_value()) << points.error().message;
  EXPECT_LT(head->closestScalpPoint(points->front()).distance, 1e-6);
  const double depth = (points->front() - cam.position).dot(Eigen::Vector3d(0, 0, -1));
  for (const auto& p : *points) EXPECT_NEAR((p - cam.position).dot(Eigen::Vector3d(0, 0, -1)), depth, 1e-9);
}

TEST(CurveGeometry, StrokeMissingTheHeadIsAnError) {
  const auto head = test::sphereHead();
  Stroke stroke{frontCamera(), {{5, 5}, {20, 40}}};
  const auto points = unprojectStroke(stroke, *head);
  ASSERT_FALSE(points.has_value());
  EXPECT_NE(points.error().message.find("misses the head"), std::string::npos);
  Stroke onFace{frontCamera(), {projectToPixel(frontCamera(), {0, 0.2, 0.1}), {400, 500}}};
  const auto face = unprojectStroke(onFace, *head);
  ASSERT_FALSE(face.has_value());
  EXPECT_NE(face.error().message.find("not on the scalp"), std::string::npos);
}

TEST(CurveGeometry, ResampleGivesEvenSpacing) {
  const std::vector<Eigen::Vector3d> line{{0, 0, 0}, {0.1, 0, 0}, {0.1, 0.05, 0}};
  const auto out = resampleCurve(line, 0.01, 0);
  ASSERT_EQ(out.size(), 16u);
  for (std::size_t i = 1; i < out.size(); ++i) EXPECT_NEAR((out[i] - out[i - 1]).norm(), 0.01, 1e-9);
  EXPECT_NEAR((out.back() - line.back()).norm(), 0.0, 1e-12);
}

TEST(CurveGeometry, CurlFitRecoversAmplitudeAndPeriod) {
  // A sine wave hanging down: amplitude 8 mm, period 40 mm, over 3.5 periods.
  constexpr double A = 0.008, period = 0.04;
  std::vector<Eigen::Vector3d> wave;
  for (int i = 0; i <= 700; ++i) {
    const double t = 0.14 * i / 700.0;
    wave.emplace_back(A * std::sin(2.0 * M_PI * t / period), 0.3 - t, 0.1);
  }
  const auto fit = fitCurl(resampleCurve(wave, 0.001, 1), 0.004);
  ASSERT_TRUE(fit.has_value()) << fit.error().message;
  EXPECT_NEAR(fit->curl.amplitude, A, 0.1 * A);
  EXPECT_NEAR(1.0 / fit->curl.frequency, period, 0.05 * period);
  EXPECT_GE(fit->curl.inflexions.size(), 6u);
  // The centre curve runs down the middle of the wave.
  for (const auto& p : fit->points) EXPECT_LT(std::abs(p.x()), 0.3 * A);
}

TEST(CurveGeometry, CurlWithoutWavesIsAnError) {
  std::vector<Eigen::Vector3d> line;
  for (int i = 0; i < 50; ++i) line.emplace_back(0.0, 0.3 - 0.002 * i, 0.1);
  const auto fit = fitCurl(line, 0.004);
  ASSERT_FALSE(fit.has_value());
  EXPECT_NE(fit.error().message.find("inflexion"), std::string::npos);
}

TEST(CurveGeometry, PonytailTiePointSitsAboveTheCircle) {
  const auto head = test::sphereHead();
  HairCurve curve;
  curve.type = CurveType::Ponytail;
  for (int i = 0; i < 12; ++i) {
    const double a = 2.0 * M_PI * i / 12.0;
    curve.circle.push_back(Eigen::Vector3d(0.0, 0.2, 0.0) + 0.1 * Eigen::Vector3d(0.2 * std::cos(a), 0.9, -0.4 + 0.2 * std::sin(a)).normalized());
  }
  curve.points = {{0.0, 0.3, -0.05}, {0.0, 0.2, -0.15}, {0.0, 0.1, -0.15}};
  FieldSpec field;
  const auto g = buildCurveGeometry(curve, 0, *head, field);
  ASSERT_TRUE(g.has_value()) << g.error().message;
  EXPECT_NEAR(head->signedDistance(g->tiePoint), field.tieOffset, 2e-3);
  EXPECT_NEAR((g->points.front() - g->tiePoint).norm(), 0.0, 1e-12);
}

// === Issue 8, section 6

TEST(CurveGeometry, HangVeryLongStraightCurveIsRefusedNamingIt) {
  // Resampled every 4 mm, a 10 km curve was 2.5 million points (slow, then out of memory).
  const auto head = test::sphereHead();
  HairCurve curve;
  curve.points = {{0.0, 0.31, 0.0}, {0.0, 0.31, 10000.0}};
  const auto g = buildCurveGeometry(curve, 3, *head, FieldSpec{});
  ASSERT_FALSE(g.has_value());
  EXPECT_EQ(g.error().message, "curves[3]: is 1e+04 m long; resampled every 0.004 m a curve may be at most 400 m");
  curve.type = CurveType::Curl;
  const auto curl = buildCurveGeometry(curve, 0, *head, FieldSpec{});
  ASSERT_FALSE(curl.has_value());
  EXPECT_NE(curl.error().message.find("resampled every 0.002 m"), std::string::npos) << curl.error().message;
  curve.type = CurveType::Straight;
  curve.points = {{0.0, 0.31, 0.0}, {0.0, 0.31, 300.0}};
  EXPECT_TRUE(buildCurveGeometry(curve, 0, *head, FieldSpec{}).has_value());
}

TEST(CurveGeometry, UndefinedBehaviourResamplingHugeOrNonFiniteLengthsIsBounded) {
  // ceil(total / spacing) of 1e300 or inf cast to size_t was undefined behaviour.
  const auto huge = resampleCurve({{0.0, 0.0, 0.0}, {1e300, 0.0, 0.0}}, 0.004, 0);
  EXPECT_LE(huge.size(), kMaxCurveSamples + 1);
  for (const auto& p : huge) EXPECT_TRUE(p.allFinite());
  const auto infinite = resampleCurve({{-1e300, 0.0, 0.0}, {1e300, 1e300, 0.0}}, 0.004, 0);
  EXPECT_EQ(infinite.size(), 1u);
  EXPECT_TRUE(checkCurveLength({{0.0, 0.0, 0.0}, {1.0, 0.0, 0.0}}, 0.004).has_value());
  EXPECT_FALSE(checkCurveLength({{0.0, 0.0, 0.0}, {1e300, 0.0, 0.0}}, 0.004).has_value());
}

TEST(CurveGeometry, HangCurlFitOfManyWavesMatchesTheFewWaveFit) {
  // The amplitude used to measure every sample against the whole centre curve for every half
  // wave (samples x waves); now each half wave looks at its own part: the fit is unchanged.
  auto wave = [](int waves) {
    std::vector<Eigen::Vector3d> wavy;
    const double wavelength = 0.02, amplitude = 0.004;
    for (int i = 0; i <= waves * 200; ++i) {
      const double s = wavelength * i / 200.0;
      wavy.emplace_back(amplitude * std::sin(2.0 * M_PI * s / wavelength), -s, 0.0);
    }
    return wavy;
  };
  const auto few = fitCurl(wave(4), 0.004);
  const auto many = fitCurl(wave(2000), 0.004);
  ASSERT_TRUE(few.has_value());
  ASSERT_TRUE(many.has_value());
  constexpr double kRelative = 1e-3;
  EXPECT_NEAR(many->curl.amplitude, few->curl.amplitude, kRelative * few->curl.amplitude);
  EXPECT_NEAR(many->curl.frequency, few->curl.frequency, kRelative * few->curl.frequency);
  EXPECT_NEAR(few->curl.amplitude, 0.004, 0.05 * 0.004);
}

}  // namespace
}  // namespace hf
