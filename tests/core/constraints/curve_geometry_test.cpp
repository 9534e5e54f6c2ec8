// SPDX-License-Identifier: GPL-3.0-or-later
#include "hf/constraints/curve_geometry.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <numbers>

#include "hf/pipeline.h"
#include "support/builders.h"
#include "support/scalp_pixel.h"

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

// §2.1.1's plane through the root of a front-view stroke drawn down from the crown runs through
// the head: liftOffHead puts every sample but the root on the surface the user saw under it (the
// pixel's first hit) plus the clearance, so hair can follow it; a curve of points dipping into
// the head goes out along the normal of its nearest head point.
TEST(CurveGeometry, LiftOffHeadPutsStrokeSamplesOnTheSurfaceTheUserSaw) {
  const auto head = test::sphereHead();
  const Camera cam = frontCamera();
  Stroke stroke{cam, {}};
  const Eigen::Vector2d start = projectToPixel(cam, Eigen::Vector3d(0.0, 0.2995, 0.0));
  for (int i = 0; i < 20; ++i) stroke.points.push_back(start + Eigen::Vector2d(0.0, 8.0 * i));
  const auto onPlane = unprojectStroke(stroke, *head);
  ASSERT_TRUE(onPlane.has_value()) << onPlane.error().message;
  std::size_t inside = 0;
  for (const auto& p : *onPlane) inside += head->inside(p) ? 1 : 0;
  ASSERT_GT(inside, 10u) << "the plane through the crown cuts the sphere";
  const double clearance = 0.004;
  const auto lifted = liftOffHead(*onPlane, *head, clearance, &stroke);
  ASSERT_EQ(lifted.size(), onPlane->size());
  EXPECT_EQ(lifted.front(), onPlane->front());  // the root stays on the scalp
  for (std::size_t i = 1; i < lifted.size(); ++i) {
    const ClosestPoint near = head->closestHeadPoint(lifted[i]);
    EXPECT_FALSE(near.inside) << "sample " << i;
    EXPECT_NEAR(near.distance, clearance, 1e-4) << "sample " << i;
    if (!head->inside((*onPlane)[i])) continue;
    // On the front of the sphere, where the user saw it: in front of the plane, its foot on the
    // surface on the sample's pixel ray.
    EXPECT_GT(lifted[i].z(), 0.0) << "sample " << i;
    const Eigen::Vector3d foot = lifted[i] - clearance * near.normal;
    const auto [origin, dir] = pixelRay(cam, stroke.points[i]);
    EXPECT_LT((foot - origin).cross(dir).norm(), 1e-3) << "sample " << i;
  }
  // A curve of points through the head: out along the normal, the root kept.
  const std::vector<Eigen::Vector3d> through{{0.0, 0.3, 0.0}, {0.0, 0.2, 0.05}, {0.0, 0.1, 0.0}};
  const auto out = liftOffHead(through, *head, clearance);
  EXPECT_EQ(out.front(), through.front());
  EXPECT_NEAR((out[1] - Eigen::Vector3d(0.0, 0.2, 0.0)).norm(), 0.1 + clearance, 1e-3);
  EXPECT_NEAR(out[1].z(), 0.1 + clearance, 1e-3);
  EXPECT_EQ(liftOffHead(through, *head, 0.0), through);  // no clearance: unchanged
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
    wave.emplace_back(A * std::sin(2.0 * std::numbers::pi * t / period), 0.3 - t, 0.1);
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
    const double a = 2.0 * std::numbers::pi * i / 12.0;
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
      wavy.emplace_back(amplitude * std::sin(2.0 * std::numbers::pi * s / wavelength), -s, 0.0);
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

// === Issue 9, item 9: strokes are checked when they are drawn (checkStroke,
// checkCircleStroke); curves too short to shape the field are refused when read or run.

/// A stroke of `count` samples from the pixel of `start` (head space), `step` pixels apart.
Stroke strokeFrom(const Eigen::Vector3d& start, const Eigen::Vector2d& step, int count,
                  const Camera& camera = frontCamera()) {
  Stroke stroke{camera, {}};
  const Eigen::Vector2d px = projectToPixel(camera, start);
  for (int i = 0; i < count; ++i) stroke.points.push_back(px + static_cast<double>(i) * step);
  return stroke;
}

/// A circle stroke of 24 samples (and the first again) around the pixel of `centre`.
Stroke circleAround(const Eigen::Vector3d& centre, double radiusPx) {
  Stroke stroke{frontCamera(), {}};
  const Eigen::Vector2d c = projectToPixel(stroke.camera, centre);
  for (int i = 0; i <= 24; ++i) {
    const double a = 2.0 * std::numbers::pi * i / 24.0;
    stroke.points.push_back(c + radiusPx * Eigen::Vector2d(std::cos(a), std::sin(a)));
  }
  return stroke;
}

const Eigen::Vector3d kScalpPoint(0.03, 0.285, 0.05);  // on the sphere's scalp (y > 0.22)
const Eigen::Vector3d kNose(0.0, 0.19, 0.1);            // the front of the sphere: face

TEST(StrokeCheck, AStrokeOfAFewPixelsIsRefusedNamingItsType) {
  // Today a 4-pixel drag became a 2 mm curve that restyled the whole front.
  const auto head = test::sphereHead();
  const Stroke click = strokeFrom(kScalpPoint, {1.0, 1.0}, 2);  // 1.4 px
  const auto straight = checkStroke(click, CurveType::Straight, *head, GridSpec{});
  ASSERT_FALSE(straight.has_value());
  EXPECT_EQ(straight.error().code, ErrorCode::BadStroke);
  EXPECT_EQ(straight.error().message, "straight stroke: 1.4 px long, draw at least 8 px");
  const Stroke drag = strokeFrom(kScalpPoint, {0.0, 1.0}, 4);  // 3 px
  const auto curl = checkStroke(drag, CurveType::Curl, *head, GridSpec{});
  ASSERT_FALSE(curl.has_value());
  EXPECT_EQ(curl.error().message, "curl stroke: 3 px long, draw at least 8 px");
  const auto tail = checkStroke(drag, CurveType::Ponytail, *head, GridSpec{});
  ASSERT_FALSE(tail.has_value());
  EXPECT_EQ(tail.error().message, "ponytail tail: 3 px long, draw at least 8 px");
}

TEST(StrokeCheck, AStrokeShorterThanAGridCellOnTheHeadIsRefused) {
  // 10 px at about 0.7 m through a 30 degree, 600 px view is about 6 mm: under the 8 mm cell.
  const auto head = test::sphereHead();
  const Stroke stroke = strokeFrom(kScalpPoint, {0.0, 1.0}, 11);
  const auto refused = checkStroke(stroke, CurveType::Straight, *head, GridSpec{});
  ASSERT_FALSE(refused.has_value());
  const std::string& message = refused.error().message;
  EXPECT_EQ(message.rfind("straight stroke: 6.", 0), 0u) << message;
  EXPECT_NE(message.find(" mm long on the head, shorter than a grid cell (8 mm); draw it longer"),
            std::string::npos)
      << message;
  // The same stroke is long enough for a 5 mm grid.
  GridSpec fine;
  fine.cell = 0.005;
  EXPECT_TRUE(checkStroke(stroke, CurveType::Straight, *head, fine).has_value());
}

TEST(StrokeCheck, AStrokeMissingTheScalpIsRefusedAtOnce) {
  const auto head = test::sphereHead();
  Stroke offHead{frontCamera(), {{5, 5}, {20, 40}}};
  const auto missed = checkStroke(offHead, CurveType::Straight, *head, GridSpec{});
  ASSERT_FALSE(missed.has_value());
  EXPECT_EQ(missed.error().message, "straight stroke: the stroke's first point misses the head");
  const auto onFace = checkStroke(strokeFrom(kNose, {0.0, 4.0}, 20), CurveType::Curl, *head, GridSpec{});
  ASSERT_FALSE(onFace.has_value());
  EXPECT_EQ(onFace.error().message, "curl stroke: the stroke starts on the head but not on the scalp");
}

TEST(StrokeCheck, AStrokeOnTheScalpOfSomeLengthIsAccepted) {
  const auto head = test::sphereHead();
  const auto ok = checkStroke(strokeFrom(kScalpPoint, {4.0, 10.0}, 20), CurveType::Straight, *head, GridSpec{});
  EXPECT_TRUE(ok.has_value()) << ok.error().message;
}

TEST(StrokeCheck, APonytailCircleOnTheFaceIsRefusedNamingTheCircle) {
  const auto head = test::sphereHead();
  const auto nose = checkCircleStroke(circleAround(kNose, 15.0), *head);
  ASSERT_FALSE(nose.has_value());
  EXPECT_EQ(nose.error().code, ErrorCode::BadStroke);
  EXPECT_EQ(nose.error().message,
            "ponytail circle: only 0 of 25 samples are on the scalp (25 on the face, 0 miss the head); "
            "draw the circle on the scalp");
  // Mostly beside the head: a third of it on the scalp is not enough.
  const auto beside = checkCircleStroke(circleAround(Eigen::Vector3d(0.1, 0.27, 0.0), 60.0), *head);
  ASSERT_FALSE(beside.has_value());
  EXPECT_NE(beside.error().message.find("miss the head"), std::string::npos) << beside.error().message;
  const auto scalp = checkCircleStroke(circleAround(Eigen::Vector3d(0.0, 0.27, 0.07), 10.0), *head);
  EXPECT_TRUE(scalp.has_value()) << scalp.error().message;
  const auto dot = checkCircleStroke(circleAround(Eigen::Vector3d(0.0, 0.27, 0.07), 0.2), *head);
  ASSERT_FALSE(dot.has_value());
  EXPECT_EQ(dot.error().message, "ponytail circle: 1.3 px long, draw at least 8 px");
}

TEST(StrokeCheck, BuildCurveGeometryRefusesACircleOnTheFaceAndCurvesUnderMinLength) {
  const auto head = test::sphereHead();
  HairCurve ponytail;
  ponytail.type = CurveType::Ponytail;
  ponytail.circleStroke = circleAround(kNose, 15.0);
  ponytail.stroke = strokeFrom(kScalpPoint, {0.0, 10.0}, 20);
  const auto g = buildCurveGeometry(ponytail, 2, *head, FieldSpec{});
  ASSERT_FALSE(g.has_value());
  EXPECT_EQ(g.error().message.rfind("curves[2].circle_stroke: ponytail circle: only 0 of 25", 0), 0u)
      << g.error().message;

  HairCurve shortCurve;
  shortCurve.points = {{0.0, 0.3, 0.0}, {0.0, 0.3, 0.005}};
  CurveOptions options;
  options.minLength = 0.008;
  const auto tooShort = buildCurveGeometry(shortCurve, 1, *head, FieldSpec{}, options);
  ASSERT_FALSE(tooShort.has_value());
  EXPECT_EQ(tooShort.error().message,
            "curves[1]: 5 mm long on the head, shorter than a grid cell (8 mm); draw it longer");
  EXPECT_TRUE(buildCurveGeometry(shortCurve, 1, *head, FieldSpec{}).has_value());  // no minimum
}

TEST(StrokeCheck, ValidateDocumentRefusesStrokesOfAFewPixelsAndCurvesUnderACell) {
  HairstyleDocument doc;
  HairCurve curve;
  curve.points = {{0.0, 0.3, 0.0}, {0.0, 0.3, 0.005}};
  doc.curves = {test::fallingCurve(*test::mannequinHeadModel(), 0), curve};
  const auto points = validateDocument(doc);
  ASSERT_FALSE(points.has_value());
  EXPECT_EQ(points.error().message, "curves[1].points: 5 mm long, shorter than a grid cell (grid.cell = 8 mm)");
  doc.grid.cell = 0.004;
  EXPECT_TRUE(validateDocument(doc).has_value());

  curve.stroke = strokeFrom(kScalpPoint, {0.0, 1.0}, 4);
  doc.curves[1] = curve;
  const auto stroke = validateDocument(doc);
  ASSERT_FALSE(stroke.has_value());
  EXPECT_EQ(stroke.error().message, "curves[1].stroke: 3 px long, draw at least 8 px");
  curve.stroke.reset();
  curve.points = {{0.0, 0.3, 0.0}, {0.0, 0.3, 0.05}};
  curve.type = CurveType::Ponytail;
  curve.circleStroke = circleAround(kNose, 0.2);
  doc.curves[1] = curve;
  const auto circle = validateDocument(doc);
  ASSERT_FALSE(circle.has_value());
  EXPECT_EQ(circle.error().message, "curves[1].circle_stroke: 1.3 px long, draw at least 8 px");
}

TEST(StrokeCheck, ARunRefusesAStrokeCurveShorterThanAGridCellNamingIt) {
  // A stroke of 12 px drawn zoomed in (a 4 degree view) is about 1.5 mm on the head.
  const auto head = test::mannequinHeadModel();
  Camera zoomed;
  zoomed.position = Eigen::Vector3d(0.0, 0.3, 1.2);
  zoomed.focalPoint = Eigen::Vector3d(0.0, 0.25, 0.0);
  zoomed.viewAngle = 4.0;
  const auto px = test::scalpPixelNear(*head, zoomed, head->scalpCentroid() + Eigen::Vector3d(0, 0, 0.1));
  ASSERT_TRUE(px.has_value());
  HairCurve curve;
  curve.stroke = Stroke{zoomed, {px->cast<double>(), px->cast<double>() + Eigen::Vector2d(0.0, 12.0)}};
  ASSERT_TRUE(checkStroke(*curve.stroke, CurveType::Straight, *head, GridSpec{}).has_value() == false);
  HairstyleDocument doc = test::documentWith({test::fallingCurve(*head, 0), curve}, 10, 2);
  Pipeline pipeline;
  const auto run = pipeline.run(doc, ".");
  ASSERT_FALSE(run.has_value());
  EXPECT_EQ(run.error().message.rfind("curves[1].stroke: 1.", 0), 0u) << run.error().message;
  EXPECT_NE(run.error().message.find("mm long on the head, shorter than a grid cell (8 mm)"), std::string::npos)
      << run.error().message;
}

}  // namespace
}  // namespace hf
