// SPDX-License-Identifier: GPL-3.0-or-later
// The realised curl equals the sketched curl (issue 9, items 2 and 7).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <string>

#include "hf/io/document_io.h"
#include "hf/pipeline.h"
#include "hf/strands/curl.h"
#include "support/builders.h"

namespace hf {
namespace {

std::vector<Eigen::Vector3d> pointsOf(const StrandSet& set, std::size_t s) {
  return {set.begin(s), set.begin(s) + set.size(s)};
}

}  // namespace
}  // namespace hf

namespace hf {
namespace {

/// The sharpest turn (radians) between consecutive segments of a strand.
double sharpestTurn(const std::vector<Eigen::Vector3d>& p) {
  double worst = 0.0;
  for (std::size_t k = 1; k + 1 < p.size(); ++k) {
    const Eigen::Vector3d a = p[k] - p[k - 1], b = p[k + 1] - p[k];
    if (a.norm() < 1e-9 || b.norm() < 1e-9) continue;
    worst = std::max(worst, std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0)));
  }
  return worst;
}

/// Checks every master a curl curve curls: its realised A and P (measureCurl) within 10 % of
/// the curve's fitted ones, and no turn sharper than a segment's share of a wave (2 pi / 8)
/// beyond the grown master's own sharpest turn. Returns the number of masters measured.
int expectRealisedAsFitted(const PipelineResult& r, const std::string& what, double amplitudeTolerance = 0.1) {
  int measured = 0;
  for (std::size_t w = 0; w < r.masters->strandCount(); ++w) {
    const std::int32_t c = (*r.curlOwner)[w];
    if (c < 0) continue;
    const CurlFit& fit = (*r.curves)[static_cast<std::size_t>(c)].curl;
    const auto master = pointsOf(*r.masters, w);
    const CurlMeasurement m = measureCurl(master, 1.0 / fit.frequency);
    if (!m.measured) continue;  // too short for a whole period
    ++measured;
    EXPECT_NEAR(m.amplitude, fit.amplitude, amplitudeTolerance * fit.amplitude) << what << " wisp " << w;
    EXPECT_NEAR(m.frequency, fit.frequency, 0.1 * fit.frequency) << what << " wisp " << w;
    // A wave of 8 segments turns by at most 2 pi / 8 a node; the grown path's own bends come on
    // top, amplified where the helix winds round the outside of a bend.
    const double bound = 2.0 * M_PI / kCurlSegmentsPerPeriod + 2.0 * sharpestTurn(pointsOf(*r.grownMasters, w)) + 0.1;
    EXPECT_LE(sharpestTurn(master), bound) << what << " wisp " << w;
  }
  return measured;
}

TEST(CurlRealised, ExampleStylesRealiseTheirCurlCurves) {
  auto doc = readDocument(test::dataPath("styles/fig12_curly.json"));
  ASSERT_TRUE(doc.has_value()) << doc.error().message;
  Pipeline pipeline;
  const auto r = pipeline.run(*doc, test::dataPath("styles"));
  ASSERT_TRUE(r.has_value()) << r.error().message;
  EXPECT_GE(expectRealisedAsFitted(*r, "fig12"), 20);
}

TEST(CurlRealised, TightCurlIsResampledIntoSmoothWavesOfTheSketchedPeriod) {
  // Period 20 mm at growth.step 5 mm: four segments a wave, which curled into zig-zags with
  // the wrong period before.
  const auto head = test::mannequinHeadModel();
  HairstyleDocument doc = test::documentWith({test::wavyCurve(test::fallingCurve(*head, 0, 30, 0.16), 0.004, 0.02)}, 100, 2);
  Pipeline pipeline;
  const auto r = pipeline.run(doc, ".");
  ASSERT_TRUE(r.has_value()) << r.error().message;
  // A at 15 %: where the grown path bends sharply (as it leaves the scalp) a helix of radius A
  // around it stretches on the outside of the bend (see the report: not done).
  EXPECT_GE(expectRealisedAsFitted(*r, "tight curl", 0.15), 1);
  for (std::size_t w = 0; w < r->masters->strandCount(); ++w) {
    if ((*r->curlOwner)[w] < 0) continue;
    const double P = r->curves->front().curl.frequency, A = r->curves->front().curl.amplitude;
    const double helix = std::hypot(1.0, 2.0 * M_PI * P * A);  // a helix' length per length of axis
    const auto master = pointsOf(*r->masters, w);
    for (std::size_t k = 1; k < master.size(); ++k) {
      // Resampled before curling: the axis' step is at most 1/(8P), the helix' segment a bit more.
      EXPECT_LT((master[k] - master[k - 1]).norm(), helix * 2.0 / (kCurlSegmentsPerPeriod * P)) << "wisp " << w << " node " << k;
    }
  }
}

TEST(CurlRealised, RealHeadsRealiseACurlDrawnAtTheBack) {
  HF_REQUIRE_SHARED_HEADS();
  for (const char* name : {"lps_head.obj", "ponytail_head.obj"}) {
    SCOPED_TRACE(name);
    const auto head = test::sharedHeadModel(name);
    HairstyleDocument doc = test::documentWith({test::wavyCurve(test::fallingCurve(*head, 60, 30, 0.16), 0.006, 0.036),
                                                test::fallingCurve(*head, 120), test::fallingCurve(*head, -90)},
                                               100, 2);
    doc.head.mesh = test::sharedHead(name).string();
    Pipeline pipeline;
    const auto r = pipeline.run(doc, ".");
    ASSERT_TRUE(r.has_value()) << r.error().message;
    EXPECT_GE(expectRealisedAsFitted(*r, name), 1);
  }
}
}  // namespace
}  // namespace hf
