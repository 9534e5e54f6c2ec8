// SPDX-License-Identifier: GPL-3.0-or-later
// The realised curl equals the sketched curl (issue 9, items 2 and 7).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "hf/io/document_io.h"
#include "hf/io/report.h"
#include "hf/pipeline.h"
#include "hf/strands/curl.h"
#include "hf/strands/edits.h"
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

/// Checks master `w` of `r`, curled with `params`: its realised A and P (measureCurl) within
/// 10 % of them, and no turn sharper than a segment's share of a wave
/// (2 pi / 8) beyond twice the grown master's own sharpest turn (the helix winds round the
/// outside of a bend). Returns whether the master was long enough to measure.
bool expectCurledAs(const PipelineResult& r, std::size_t w, const CurlParams& params, const std::string& what) {
  const auto master = pointsOf(*r.masters, w);
  const CurlMeasurement m = measureCurl(master, 1.0 / params.frequency);
  if (!m.measured) return false;  // too short for a whole period
  EXPECT_NEAR(m.amplitude, params.amplitude, 0.1 * params.amplitude) << what << " wisp " << w;
  EXPECT_NEAR(m.frequency, params.frequency, 0.1 * params.frequency) << what << " wisp " << w;
  const double bound = 2.0 * std::numbers::pi / kCurlSegmentsPerPeriod +
                       2.0 * sharpestTurn(pointsOf(*r.grownMasters, w)) + 0.1;
  EXPECT_LE(sharpestTurn(master), bound) << what << " wisp " << w;
  return true;
}

/// expectCurledAs for every master a curl curve curls, with that curve's fitted A and P.
/// Returns the number of masters measured.
int expectRealisedAsFitted(const PipelineResult& r, const std::string& what) {
  int measured = 0;
  for (std::size_t w = 0; w < r.masters->strandCount(); ++w) {
    const std::int32_t c = (*r.curlOwner)[w];
    if (c < 0) continue;
    const CurlFit& fit = (*r.curves)[static_cast<std::size_t>(c)].curl;
    measured += expectCurledAs(r, w, CurlParams{fit.amplitude, fit.frequency}, what) ? 1 : 0;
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
  // A and P within 10 % (A was allowed 15 % while measureCurl read every wide helix 11 % short).
  EXPECT_GE(expectRealisedAsFitted(*r, "tight curl"), 1);
  for (std::size_t w = 0; w < r->masters->strandCount(); ++w) {
    if ((*r->curlOwner)[w] < 0) continue;
    const double P = r->curves->front().curl.frequency, A = r->curves->front().curl.amplitude;
    const double helix =
        std::hypot(1.0, 2.0 * std::numbers::pi * P * A);  // a helix' length per length of axis
    const auto master = pointsOf(*r->masters, w);
    for (std::size_t k = 1; k < master.size(); ++k) {
      // Resampled before curling: the axis' step is at most 1/(8P), the helix' segment a bit more.
      EXPECT_LT((master[k] - master[k - 1]).norm(), helix * 2.0 / (kCurlSegmentsPerPeriod * P)) << "wisp " << w << " node " << k;
    }
  }
}

TEST(CurlRealised, RealHeadsRealiseACurlDrawnAtTheBack) {
  HF_REQUIRE_SHARED_HEADS();
  for (const char* name : {"lps_head.obj", "ponytail_head.obj"}) for (const double azimuth : {0.0, 60.0}) {
    SCOPED_TRACE(testing::Message() << name << " at azimuth " << azimuth);
    const auto head = test::sharedHeadModel(name);
    HairstyleDocument doc = test::documentWith({test::wavyCurve(test::fallingCurve(*head, azimuth, 30, 0.16), 0.006, 0.036),
                                                test::fallingCurve(*head, 120), test::fallingCurve(*head, -90)},
                                               100, 2);
    doc.head.mesh = test::sharedHead(name).string();
    Pipeline pipeline;
    const auto r = pipeline.run(doc, ".");
    ASSERT_TRUE(r.has_value()) << r.error().message;
    // Within 10 % on both heads at both azimuths (A was allowed 15 % straight down the back
    // while measureCurl read every wide helix 11 % short).
    EXPECT_GE(expectRealisedAsFitted(*r, name), 1);
  }
}

TEST(CurlRealised, ReportGivesFittedAndRealisedCurlOfEveryCurlCurve) {
  auto doc = readDocument(test::dataPath("styles/fig12_curly.json"));
  ASSERT_TRUE(doc.has_value()) << doc.error().message;
  Pipeline pipeline;
  const auto r = pipeline.run(*doc, test::dataPath("styles"));
  ASSERT_TRUE(r.has_value()) << r.error().message;
  const auto report = nlohmann::json::parse(formatReport(*r, *doc));
  ASSERT_TRUE(report.contains("curls"));
  const auto& curls = report["curls"];
  ASSERT_EQ(curls.size(), 5u) << "fig12 has five curl curves";
  ASSERT_EQ(r->curls->size(), 5u);
  for (std::size_t i = 0; i < curls.size(); ++i) {
    const auto& entry = curls[i];
    const auto curve = entry["curve"].get<std::size_t>();
    EXPECT_EQ(curve, i) << "fig12's curl curves come first";
    const CurlFit& fit = r->curves->at(curve).curl;
    EXPECT_DOUBLE_EQ(entry["fitted"]["amplitude"].get<double>(), fit.amplitude);
    EXPECT_DOUBLE_EQ(entry["fitted"]["frequency"].get<double>(), fit.frequency);
    std::size_t owned = 0;
    for (const auto owner : *r->curlOwner) owned += owner == static_cast<std::int32_t>(curve) ? 1 : 0;
    EXPECT_EQ(entry["wisps"].get<std::size_t>(), owned);
    ASSERT_GT(entry["measured"].get<std::size_t>(), 0u);
    EXPECT_NEAR(entry["realised"]["amplitude"].get<double>(), fit.amplitude, 0.1 * fit.amplitude);
    EXPECT_NEAR(entry["realised"]["frequency"].get<double>(), fit.frequency, 0.1 * fit.frequency);
    EXPECT_EQ(r->curls->at(i).summary.measured, entry["measured"].get<std::size_t>());
  }
}

TEST(CurlRealised, CurlEditReportsItsFiguresAndItsWispsMatchTheStroke) {
  // fig13_curl's curl edit: its report said only "applied".
  auto doc = readDocument(test::dataPath("styles/fig13_curl.json"));
  ASSERT_TRUE(doc.has_value()) << doc.error().message;
  Pipeline pipeline;
  const auto r = pipeline.run(*doc, test::dataPath("styles"));
  ASSERT_TRUE(r.has_value()) << r.error().message;
  const EditReport& edit = r->editReports->at(0);
  ASSERT_TRUE(edit.applied) << edit.message;
  ASSERT_TRUE(edit.curl.has_value());
  const CurlSummary& s = *edit.curl;
  EXPECT_EQ(s.wisps, doc->edits[0].wisps.size());
  ASSERT_GT(s.measured, 0u);
  EXPECT_NEAR(s.realisedAmplitude, s.fittedAmplitude, 0.1 * s.fittedAmplitude);
  EXPECT_NEAR(s.realisedFrequency, s.fittedFrequency, 0.1 * s.fittedFrequency);
  EXPECT_EQ(edit.message, describeCurl(s));
  EXPECT_EQ(edit.message.rfind("curl A ", 0), 0u) << edit.message;
  EXPECT_NE(edit.message.find(" now A "), std::string::npos) << edit.message;
  // The edit names its hair by roots (item 6): the hair in front of the stroke when it was
  // drawn, before the curves' roots seeded wisps of their own (item 3) moved every region; the
  // indices it gives are the wisps there now.
  ASSERT_EQ(doc->edits[0].roots.size(), doc->edits[0].wisps.size());
  const ResolvedWisps resolved = resolveEditWisps(doc->edits[0], *r->regions, *r->head);
  EXPECT_TRUE(resolved.stale.empty()) << resolved.stale;
  std::vector<std::int32_t> named = doc->edits[0].wisps;
  std::sort(named.begin(), named.end());
  EXPECT_EQ(resolved.wisps, named);
  for (std::size_t i = 0; i < doc->edits[0].roots.size(); ++i) {
    const auto w = static_cast<std::size_t>(doc->edits[0].wisps[i]);
    EXPECT_LT((r->masters->begin(w)[0] - doc->edits[0].roots[i]).norm(), 0.015) << "root " << i << ", wisp " << w;
  }
  // Every curled wisp, measured on its own: within 10 % too, and smooth.
  std::size_t measured = 0;
  for (const auto id : resolved.wisps) {
    measured += expectCurledAs(*r, static_cast<std::size_t>(id), CurlParams{s.fittedAmplitude, s.fittedFrequency},
                               "fig13 curl edit") ? 1 : 0;
  }
  EXPECT_EQ(measured, s.measured);
  const auto report = nlohmann::json::parse(formatReport(*r, *doc));
  ASSERT_EQ(report["curls"].size(), 1u);
  EXPECT_EQ(report["curls"][0]["edit"].get<int>(), 0);
  EXPECT_DOUBLE_EQ(report["curls"][0]["realised"]["amplitude"].get<double>(), s.realisedAmplitude);
}

TEST(CurlRealised, DescribeCurlSaysWhatWasSketchedAndWhatTheHairHas) {
  CurlSummary s;
  s.fittedAmplitude = 0.006;
  s.fittedFrequency = 40.0;
  s.wisps = 3;
  s.measured = 3;
  s.realisedAmplitude = 0.0058;
  s.realisedFrequency = 41.0;
  EXPECT_EQ(describeCurl(s), "curl A 6.0 mm, P 40 /m; 3 wisps now A 5.8 mm, P 41 /m");
  s.measured = 2;
  EXPECT_EQ(describeCurl(s), "curl A 6.0 mm, P 40 /m; 3 wisps now A 5.8 mm, P 41 /m (2 long enough to measure)");
  s.measured = 0;
  s.wisps = 1;
  EXPECT_EQ(describeCurl(s), "curl A 6.0 mm, P 40 /m; 1 wisp, too short to measure");
}

}  // namespace
}  // namespace hf
