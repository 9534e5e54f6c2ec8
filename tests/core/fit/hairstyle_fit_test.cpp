// SPDX-License-Identifier: GPL-3.0-or-later
#include "hf/fit/hairstyle_fit.h"

#include <gtest/gtest.h>

#include "hf/io/document_io.h"
#include "hf/pipeline.h"
#include "support/builders.h"

namespace hf {
namespace {

StrandSet strandsOf(const std::vector<HairCurve>& curves) {
  StrandSet set;
  for (std::size_t i = 0; i < curves.size(); ++i) set.add(curves[i].points, -1, false, StopReason::WeakField);
  return set;
}

/// Grows `doc` on the built-in head, or fails the test.
PipelineResult grow(const HairstyleDocument& doc) {
  Pipeline pipeline;
  auto r = pipeline.run(doc, test::dataPath("styles"));
  EXPECT_TRUE(r.has_value()) << (r ? "" : r.error().message);
  return r ? *r : PipelineResult{};
}

TEST(StrandDistance, ZeroToItselfAndTheOffsetBetweenParallelLines) {
  StrandSet a, b;
  for (int s = 0; s < 3; ++s) {
    std::vector<Eigen::Vector3d> line, shifted;
    for (int i = 0; i <= 20; ++i) {
      line.emplace_back(0.05 * s, -0.01 * i, 0.0);
      shifted.emplace_back(0.05 * s + 0.01, -0.01 * i - 0.005, 0.0);  // off by 1 cm, nodes between
    }
    a.add(line, 0, true, StopReason::WeakField);
    b.add(shifted, 0, true, StopReason::WeakField);
  }
  const DistanceSummary self = distancesToStrands(a, a);
  EXPECT_EQ(self.points, a.points.size());
  EXPECT_EQ(self.max, 0.0);
  // Measured to segments, not nodes: exactly 1 cm except near the ends, never the 1.1 cm to a node.
  const DistanceSummary offset = distancesToStrands(a, b);
  EXPECT_NEAR(offset.p90, 0.01, 1e-9);
  EXPECT_LE(offset.max, std::hypot(0.01, 0.005) + 1e-9);
  EXPECT_GE(offset.mean, 0.01 - 1e-9);
  EXPECT_EQ(distancesToStrands(StrandSet{}, a).points, 0u);
}

TEST(HairstyleFit, RoundTripOnOwnOutputRegrowsWithinACentimetre) {
  for (const char* name : {"fig14_five_straight", "fig12_curly"}) {
    SCOPED_TRACE(name);
    auto doc = readDocument(test::dataPath(std::string("styles/") + name + ".json"));
    ASSERT_TRUE(doc.has_value()) << doc.error().message;
    doc->wisps.count = 40;
    doc->wisps.strands = 10;
    const PipelineResult original = grow(*doc);
    ASSERT_TRUE(original.masters);
    const StrandSet input = original.allStrands();
    HairstyleDocument base = *doc;
    base.curves.clear();
    FitOptions options;
    options.guides = 40;
    const auto fit = fitHairstyle(input, *original.head, base, options);
    ASSERT_TRUE(fit.has_value()) << fit.error().message;
    EXPECT_EQ(fit->document.curves.size(), 40u);
    EXPECT_EQ(fit->document.wisps.count, 40);
    EXPECT_EQ(fit->guides.size(), 40u);
    const PipelineResult regrown = grow(fit->document);
    ASSERT_TRUE(regrown.masters);
    const FitDistances d = fitDistances(input, regrown.allStrands());
    EXPECT_LT(d.inputToGrown.mean, 0.01);
    EXPECT_LT(d.grownToInput.mean, 0.01);
    std::printf("%s: input->grown mean %.1f mm p90 %.1f mm; grown->input mean %.1f mm p90 %.1f mm\n", name,
                1e3 * d.inputToGrown.mean, 1e3 * d.inputToGrown.p90, 1e3 * d.grownToInput.mean,
                1e3 * d.grownToInput.p90);
  }
}

TEST(HairstyleFit, HandWrittenStrandsBecomeStraightAndCurlCurves) {
  const auto head = test::mannequinHeadModel();
  std::vector<HairCurve> curves;
  for (int a = -150; a <= 150; a += 20) curves.push_back(test::fallingCurve(*head, a, 20, 0.12));
  const std::size_t straight = curves.size();
  for (int a = -150; a <= 150; a += 20) {
    curves.push_back(test::wavyCurve(test::fallingCurve(*head, a, 45, 0.12), 0.005, 0.03));
  }
  const StrandSet input = strandsOf(curves);
  FitOptions options;
  options.guides = static_cast<int>(curves.size());
  const auto fit = fitHairstyle(input, *head, test::documentWith({}), options);
  ASSERT_TRUE(fit.has_value()) << fit.error().message;
  ASSERT_EQ(fit->guides.size(), curves.size());
  for (std::size_t k = 0; k < fit->guides.size(); ++k) {
    const FitGuide& g = fit->guides[k];
    EXPECT_EQ(g.members, 1u);  // every strand its own guide
    EXPECT_EQ(g.curl, g.strand >= straight) << "strand " << g.strand;
    EXPECT_EQ(fit->document.curves[k].type, g.curl ? CurveType::Curl : CurveType::Straight);
    if (g.curl) {
      EXPECT_NEAR(g.amplitude, 0.005, 0.0015) << "strand " << g.strand;
      EXPECT_NEAR(1.0 / g.frequency, 0.03, 0.006) << "strand " << g.strand;
    }
  }
  // The straight guides keep their strands' shape: every input point within 1.5 mm of its curve
  // (5 mm chords cut the corner where a fallingCurve leaves the scalp by about 1 mm).
  for (std::size_t k = 0; k < fit->guides.size(); ++k) {
    if (fit->guides[k].curl) continue;
    for (const auto& p : curves[fit->guides[k].strand].points) {
      EXPECT_LT(distanceToPolyline(p, fit->document.curves[k].points), 0.0015);
    }
  }
}

TEST(HairstyleFit, FewerGuidesClusterTheRoots) {
  const auto head = test::mannequinHeadModel();
  std::vector<HairCurve> curves;
  for (int a = -160; a <= 160; a += 10) curves.push_back(test::fallingCurve(*head, a, 25, 0.10));
  FitOptions options;
  options.guides = 5;
  const auto fit = fitHairstyle(strandsOf(curves), *head, test::documentWith({}), options);
  ASSERT_TRUE(fit.has_value()) << fit.error().message;
  std::size_t members = 0;
  for (const FitGuide& g : fit->guides) members += g.members;
  EXPECT_EQ(members, curves.size());
  EXPECT_EQ(fit->used, curves.size());
  EXPECT_EQ(fit->document.wisps.count, 5);
  EXPECT_EQ(fit->document.wisps.strands, static_cast<int>((curves.size() + 2) / 5));
}

TEST(HairstyleFit, BadInputsAreOneLineErrors) {
  const auto head = test::mannequinHeadModel();
  const HairstyleDocument base = test::documentWith({});
  std::vector<HairCurve> curves{test::fallingCurve(*head, 0), test::fallingCurve(*head, 90)};
  const StrandSet two = strandsOf(curves);
  auto message = [&](const StrandSet& s, FitOptions o) {
    const auto fit = fitHairstyle(s, *head, base, o);
    return fit ? std::string("no error") : fit.error().message;
  };
  FitOptions options;
  options.guides = 3;
  EXPECT_EQ(message(two, options), "fit: --guides 3 exceeds the 2 strands that can be guides");
  options.guides = 0;
  EXPECT_EQ(message(two, options), "fit: --guides must be at least 1");
  options.guides = 1;
  options.scale = -1.0;
  EXPECT_EQ(message(two, options), "fit: --scale must be a positive number");
  options.scale = 1.0;
  EXPECT_EQ(message(StrandSet{}, options), "fit: the strand file holds no strand");
  // The same strands in centimetres, read as metres: 100 times too far out.
  EXPECT_EQ(message(scaledStrands(two, 100.0), options).rfind("fit: no strand root lies within 2.0 cm of the scalp (nearest ", 0), 0u);
  StrandSet bad = two;
  bad.points[3].x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(message(bad, options), "strands[0]: not a finite point");
}

}  // namespace
}  // namespace hf
