// SPDX-License-Identifier: GPL-3.0-or-later
#include "hf/strands/ponytail.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "hf/constraints/curves.h"
#include "hf/io/document_io.h"
#include "hf/pipeline.h"
#include "support/builders.h"

namespace hf {
namespace {

/// Strands parallel to +z, one through each point (x, y) of `offsets`, from z = -1 to z = 1.
StrandSet parallelStrands(const std::vector<Eigen::Vector2d>& offsets) {
  StrandSet set;
  for (std::size_t i = 0; i < offsets.size(); ++i) {
    std::vector<Eigen::Vector3d> pts;
    for (int k = -10; k <= 10; ++k) pts.emplace_back(offsets[i].x(), offsets[i].y(), 0.1 * k);
    set.add(pts, static_cast<std::int32_t>(i), true, StopReason::WeakField);
  }
  return set;
}

TEST(Ponytail, TailSectionMeasuresWidthAndDepthAlongPrincipalAxes) {
  // A 4 cm by 1 cm grid of crossings, its long side along (1, 1) / sqrt 2.
  std::vector<Eigen::Vector2d> offsets;
  const Eigen::Vector2d u = Eigen::Vector2d(1, 1).normalized(), v(-u.y(), u.x());
  for (int i = 0; i <= 40; ++i) {
    for (int j = 0; j <= 10; ++j) offsets.push_back((i - 20) * 0.001 * u + (j - 5) * 0.001 * v);
  }
  const StrandSet set = parallelStrands(offsets);
  const std::vector<Eigen::Vector3d> tail{{0, 0, -0.5}, {0, 0, 0.5}};
  const TailSection s = measureTailSection(set, tail, 0.55, 0.1);
  EXPECT_EQ(s.crossings, offsets.size());
  EXPECT_NEAR(s.distance, 0.55, 1e-12);
  EXPECT_NEAR(s.centreOffset, 0.0, 1e-9);
  // A uniform grid of 41 values 1 mm apart: stddev sqrt((41^2 - 1) / 12) mm.
  EXPECT_NEAR(s.width, 2.0 * 0.001 * std::sqrt((41.0 * 41.0 - 1.0) / 12.0), 1e-9);
  EXPECT_NEAR(s.depth, 2.0 * 0.001 * std::sqrt((11.0 * 11.0 - 1.0) / 12.0), 1e-9);
  EXPECT_NEAR(s.width90, 0.9 * 0.04, 1e-9);
  EXPECT_NEAR(s.depth90, 0.01, 1e-9);  // 11 values, each 41 times: the 5 % and 95 % fall on the end ones
  // Crossings farther than the radius, or against the tail's direction, do not count.
  EXPECT_LT(measureTailSection(set, tail, 0.5, 0.01).crossings, offsets.size());
  const std::vector<Eigen::Vector3d> reversed{{0, 0, 0.5}, {0, 0, -0.5}};
  EXPECT_EQ(measureTailSection(set, reversed, 0.5, 0.1).crossings, 0u);
}

TEST(Ponytail, ShareThroughTieCountsCrossingsWithinTheRadius) {
  const StrandSet set = parallelStrands({{0, 0}, {0.01, 0}, {0, 0.02}, {0.05, 0}});
  CurveGeometry tail;
  tail.type = CurveType::Ponytail;
  tail.points = {{0, 0, 0}, {0, 0, 0.1}};
  EXPECT_DOUBLE_EQ(shareThroughTie(set, tail, 0.015), 0.5);
  EXPECT_DOUBLE_EQ(shareThroughTie(set, tail, 0.03), 0.75);
  EXPECT_DOUBLE_EQ(shareThroughTie(StrandSet{}, tail), 0.0);
  tail.type = CurveType::Straight;
  EXPECT_DOUBLE_EQ(shareThroughTie(set, tail), 0.0);
}

/// Every tail of `r` past its tie is a round bundle of about the tie's radius, which the hair
/// passes, without entering the head or stretching a segment; `ponytails` tails.
void expectRoundBundles(const PipelineResult& r, double step, std::size_t ponytails, const std::string& name) {
  std::vector<const CurveGeometry*> tails;
  for (const CurveGeometry& g : *r.curves) {
    if (g.type == CurveType::Ponytail) tails.push_back(&g);
  }
  ASSERT_EQ(tails.size(), ponytails);
  const StrandSet all = r.allStrands();
  double share = 0.0;
  for (const CurveGeometry* tail : tails) {
    const double own = shareThroughTie(*r.masters, *tail);
    share += own;
    // The bundle's radius at this tie: a full head's, scaled by the root of its share.
    const double radius = PonytailOptions{}.fullHeadRadius * std::sqrt(own);
    for (const double distance : {0.02, 0.05, 0.10}) {
      for (const StrandSet* set : {r.masters.get(), &all}) {
        const TailSection s = measureTailSection(*set, tail->points, distance);
        const char* which = set == &all ? "all strands" : "masters";
        std::printf("%s %s at %.2f m: %zu crossings, width %.4f depth %.4f (2 sd), %.4f x %.4f (90%%)\n",
                    name.c_str(), which, distance, s.crossings, s.width, s.depth, s.width90, s.depth90);
        EXPECT_GE(static_cast<double>(s.crossings), 0.9 * own * static_cast<double>(set->strandCount()))
            << which << " at " << distance;
        EXPECT_GT(s.depth, 0.5 * s.width) << which << " at " << distance << ": a flat ribbon";
        EXPECT_GT(s.depth90, 0.5 * s.width90) << which << " at " << distance << ": a flat ribbon";
        // Within the bundle: a uniform disc of radius R has 2 sd = sqrt 2 R across.
        EXPECT_LT(s.width, 1.6 * radius) << which << " at " << distance;
        EXPECT_LT(s.width90, 2.0 * radius) << which << " at " << distance;
        EXPECT_LT(s.centreOffset, 0.3 * radius) << which << " at " << distance;
      }
    }
  }
  EXPECT_GT(share, 0.9) << "most masters pass a tie";
  // Roots on the scalp, no node inside the head, no segment longer than 2 l.
  std::size_t inside = 0, stretched = 0, lifted = 0;
  for (std::size_t s = 0; s < all.strandCount(); ++s) {
    const Eigen::Vector3d* p = all.begin(s);
    lifted += r.head->closestScalpPoint(p[0]).distance > 1e-6 ? 1 : 0;
    for (std::size_t k = 1; k < all.size(s); ++k) {
      if (s % 7 == 0 || s < r.masters->strandCount()) inside += r.head->inside(p[k]) ? 1 : 0;
      stretched += (p[k] - p[k - 1]).norm() > 2.0 * step ? 1 : 0;
    }
  }
  EXPECT_EQ(inside, 0u);
  EXPECT_EQ(stretched, 0u);
  EXPECT_EQ(lifted, 0u);
}

struct Example {
  const char* name;
  std::size_t ponytails;
};

/// The Fig. 11 and Fig. 15 examples on the built-in head.
class PonytailExample : public ::testing::TestWithParam<Example> {};

TEST_P(PonytailExample, TailIsARoundBundleThroughTheTie) {
  auto document = readDocument(test::dataPath(std::string("styles/") + GetParam().name + ".json"));
  ASSERT_TRUE(document.has_value()) << document.error().message;
  Pipeline pipeline;
  const auto result = pipeline.run(*document, test::dataPath("styles"));
  ASSERT_TRUE(result.has_value()) << result.error().message;
  expectRoundBundles(*result, document->growth.step, GetParam().ponytails, GetParam().name);
}

TEST(Ponytail, RealHeadTailIsARoundBundleThroughTheTie) {
  HF_REQUIRE_SHARED_HEADS();
  const auto head = test::sharedHeadModel("ponytail_head.obj");
  // A ponytail at the back of the head: a 1.7 cm circle on the scalp, the tail falling 18 cm.
  HairCurve tail = test::fallingCurve(*head, 0, 45, 0.18);
  tail.type = CurveType::Ponytail;
  const ClosestPoint centre = head->closestScalpPoint(tail.points.front());
  const Eigen::Vector3d e1 = centre.normal.unitOrthogonal(), e2 = centre.normal.cross(e1);
  for (int i = 0; i < 16; ++i) {
    const double a = 2.0 * std::numbers::pi * i / 16.0;
    tail.circle.push_back(head->closestScalpPoint(centre.point + 0.017 * (std::cos(a) * e1 + std::sin(a) * e2)).point);
  }
  HairstyleDocument doc = test::documentWith({tail}, 100, 20);
  doc.head.mesh = test::sharedHead("ponytail_head.obj").string();
  Pipeline pipeline;
  const auto result = pipeline.run(doc, ".");
  ASSERT_TRUE(result.has_value()) << result.error().message;
  expectRoundBundles(*result, doc.growth.step, 1, "ponytail_head");
}

INSTANTIATE_TEST_SUITE_P(Styles, PonytailExample,
                         ::testing::Values(Example{"fig11_ponytail", 1}, Example{"fig15_two_ponytails", 2}),
                         [](const auto& param) { return std::string(param.param.name); });

TEST(Ponytail, GatheringLeavesADocumentWithoutPonytailAlone) {
  auto document = readDocument(test::dataPath("styles/fig10_straight.json"));
  ASSERT_TRUE(document.has_value()) << document.error().message;
  Pipeline pipeline;
  const auto result = pipeline.run(*document, test::dataPath("styles"));
  ASSERT_TRUE(result.has_value()) << result.error().message;
  const StrandSet gathered = gatherPonytailMasters(*result->masters, *result->curves, *result->samples);
  EXPECT_EQ(gathered.points, result->masters->points);
  const StrandSet members =
      gatherPonytailMembers(*result->members, *result->masters, *result->curves, *result->samples);
  EXPECT_EQ(members.points, result->members->points);
}

}  // namespace
}  // namespace hf

namespace hf {
namespace {

// §2.2.4 with a ponytail curve: the regenerated wisps tie up as a document's ponytail does. Their
// masters and members are gathered into a round bundle at the edit's tie (the regrown masters
// were left as they grew, and the members were gathered only at the document's ties).
TEST(Ponytail, RegeneratedWispsGatherAtTheEditsTie) {
  const auto head = test::mannequinHeadModel();
  HairstyleDocument doc = test::documentWith(
      {test::fallingCurve(*head, 0), test::fallingCurve(*head, 90), test::fallingCurve(*head, -90)}, 40, 10);
  WispEdit regrow;
  regrow.type = EditType::Regenerate;
  for (std::int32_t w = 0; w < 40; ++w) regrow.wisps.push_back(w);
  regrow.curves = {test::backPonytail(*head)};
  doc.edits = {regrow};
  Pipeline pipeline;
  const auto r = pipeline.run(doc, ".");
  ASSERT_TRUE(r.has_value()) << r.error().message;
  ASSERT_TRUE(r->editReports->at(0).applied) << r->editReports->at(0).message;
  CurveOptions options;
  options.headClearance = 0.5 * doc.grid.cell;  // as the edit builds its curves
  const auto curves = buildCurves(regrow.curves, *r->head, doc.field, options);
  ASSERT_TRUE(curves.has_value()) << curves.error().message;
  const CurveGeometry& tail = curves->front();
  const double share = shareThroughTie(*r->masters, tail);
  EXPECT_GT(share, 0.9);
  const double radius = PonytailOptions{}.fullHeadRadius * std::sqrt(share);
  const StrandSet all = r->allStrands();
  for (const double distance : {0.02, 0.05}) {
    for (const StrandSet* set : {r->masters.get(), &all}) {
      const TailSection s = measureTailSection(*set, tail.points, distance);
      const char* which = set == &all ? "all strands" : "masters";
      EXPECT_GE(static_cast<double>(s.crossings), 0.9 * share * static_cast<double>(set->strandCount()))
          << which << " at " << distance;
      EXPECT_GT(s.depth90, 0.5 * s.width90) << which << " at " << distance << ": a flat ribbon";
      EXPECT_LT(s.width90, 2.0 * radius) << which << " at " << distance;
    }
  }
}

}  // namespace
}  // namespace hf
